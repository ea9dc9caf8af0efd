#pragma once
// Where a plan breaks the scenario's operating limits (docs/design.md §9): a leg or service
// outside the robot's zone, a robot planned past its range, a delivery after the deadline.
// The validator reports these as violations; methods use them to say honestly that a plan they
// made is infeasible.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::limits {

struct LimitBreach {
  std::string kind;     // "zone", "range" or "late"
  int robot = -1;
  int action = -1;      // index into the robot's timeline; for range, the travel during which
                        // the planned distance passes the range
  int package = -1;     // late: the package; zone, range: the lowest package moved or on board
                        // then; -1 = none
  double amount = 0.0;  // m beyond the zone or the range, s after the deadline
  std::string message;  // one sentence naming robot, action, package and amount
};

/// Every breach, robot by robot in action order (a robot's range breach after its others).
/// `tolerance` absorbs rounding: m beyond a zone, s after the deadline, and relative to the
/// range (times max(1, B_m)) for the distance.
std::vector<LimitBreach> find_limit_breaches(const Scenario& scenario, const Plan& plan,
                                             double tolerance = 1e-6);

/// A one-line reason for a plan's `reason` field: the first breach and how many more.
std::string breach_summary(const std::vector<LimitBreach>& breaches);
/// The reason kind of breach_summary: that of the first breach ("late" is kDeadline); kNone for
/// no breach.
ReasonKind breach_reason_kind(const std::vector<LimitBreach>& breaches);

/// Says honestly that a plan breaks a limit, leaving its actions as they are: an ok plan with a
/// breach becomes kInfeasible, and a plan with a breach and no reason gets breach_summary as its
/// reason (and breach_reason_kind as its kind). Returns whether it breaks a limit. Nothing is
/// checked without limits. (run_method then cuts such a plan to the limits: limits/trim.hpp.)
bool report_breaches(const Scenario& scenario, Plan* plan);

}  // namespace relayfleet::limits
