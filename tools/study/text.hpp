#pragma once
// Text output of the command line: tables, violation lists, fixed-point numbers.

#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/core/plan.hpp"
#include "tools/study/results.hpp"

namespace relayfleet::study {

/// A fixed-width text table: first row is the header; numeric-looking cells align right.
std::string format_table(const std::vector<std::vector<std::string>>& rows);

/// One line per violation ("robot 2, action 5, package 3: over-capacity: ..."), at most `limit`.
std::string format_violations(const std::vector<check::Violation>& violations, std::size_t limit);

/// Why a plan is not ok, for the terminal: "LABEL: infeasible (range), 3 unserved: REASON" (the
/// reason kind in brackets) and, when packages are unserved, the list of them (at most `limit`).
/// "" for an ok plan.
std::string plan_problem_text(const std::string& label, const Plan& plan, std::size_t limit = 20);

/// How a batch's runs ended, for its last lines (docs/batch.md, "At the end"): the runs not ok
/// counted by reason kind, "12 of 60 runs not ok: 8 range, 4 makespan" (a row without a kind is
/// counted by its status), or "all 60 runs ok"; and, when some failed their check, "3 of 60 runs
/// failed their check: 2 with plan violations, 1 out of tolerance". Each line ends in '\n'.
std::string batch_outcome_text(const std::vector<ResultRow>& rows);

/// "3, 7 and 12" (at most `limit` of them, then "... and N more").
std::string package_list(const std::vector<int>& packages, std::size_t limit);

/// A number with `decimals` digits after the point.
std::string fixed(double value, int decimals);
/// The same without trailing zeros (and without the point when nothing follows it): "15.225",
/// "0.25", "5".
std::string trimmed(double value, int decimals);

}  // namespace relayfleet::study
