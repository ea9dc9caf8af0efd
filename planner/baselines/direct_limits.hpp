#pragma once
// The operating limits as the direct-delivery baselines meet them (docs/design.md §9,
// docs/baselines.md "Operating limits"): which robots may carry a package from the depot, what
// one robot can deliver alone, and the status, reason and unserved list of a plan that cannot
// serve every package.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::baselines {

/// Relative slack under which a range (m) or deadline (s) still counts as met: absorbs the
/// rounding of sums taken in different orders, far below the breach check's tolerance.
inline constexpr double kLimitSlack = 1e-9;

/// True when `used` (m or s) is within `limit` up to kLimitSlack; always true for kUnlimited.
bool within_limit(double used, double limit);

/// True when robot m may pick up at the depot and deliver at goal k: both lie in its zone
/// (always true without zones).
bool may_serve(const Scenario& scenario, int robot, int package);

/// True when robot m, straight from its start, can deliver package k alone within its zone, its
/// range (with the drive back to the depot when `return_to_depot`) and the deadline.
bool can_deliver_alone(const Scenario& scenario, int robot, int package, bool return_to_depot);

/// Per package, why no robot can deliver it alone, straight from its start, within the limits
/// ("" when one can): the direct-reach test (limits::direct_reach), the drive back to the depot
/// when `return_to_depot`, then the deadline. Each reason names the goal, robot and amount.
std::vector<std::string> lone_trip_problems(const Scenario& scenario, bool return_to_depot);

/// Marks a plan that leaves `unserved` undelivered: status kInfeasible, `unserved` sorted, and a
/// reason that names the first package (why[k] when not empty, else why the robots that may
/// serve it have no range or time left at the end of the plan) and how many more there are.
/// Nothing changes when `unserved` is empty. The plan's predictions must be up to date.
void report_unserved(const Scenario& scenario, std::vector<int> unserved,
                     const std::vector<std::string>& why, bool return_to_depot, Plan* plan);

}  // namespace relayfleet::baselines
