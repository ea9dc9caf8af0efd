#pragma once
// Text output of the command line: tables, violation lists, fixed-point numbers.

#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/core/plan.hpp"

namespace relayfleet::study {

/// A fixed-width text table: first row is the header; numeric-looking cells align right.
std::string format_table(const std::vector<std::vector<std::string>>& rows);

/// One line per violation ("robot 2, action 5, package 3: over-capacity: ..."), at most `limit`.
std::string format_violations(const std::vector<check::Violation>& violations, std::size_t limit);

/// Why a plan is not ok, for the terminal: "LABEL: infeasible, 3 unserved: REASON" and, when
/// packages are unserved, the list of them (at most `limit`). "" for an ok plan.
std::string plan_problem_text(const std::string& label, const Plan& plan, std::size_t limit = 20);

/// "3, 7 and 12" (at most `limit` of them, then "... and N more").
std::string package_list(const std::vector<int>& packages, std::size_t limit);

/// A number with `decimals` digits after the point.
std::string fixed(double value, int decimals);

}  // namespace relayfleet::study
