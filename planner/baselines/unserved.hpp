#pragma once
// A direct-delivery plan that cannot serve every package within the operating limits
// (docs/design.md §9, docs/baselines.md "Operating limits"): its status, reason and unserved
// list. Which robot can deliver a package alone is the direct-reach test (planner/limits/reach).

#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/limits/reach.hpp"

namespace relayfleet::baselines {

/// Marks a plan that leaves `unserved` undelivered: status kInfeasible, `unserved` sorted, and a
/// reason that names the first package (its direct-reach reason when no robot can deliver it
/// alone, else why the robots that may serve it have no range or time left at the end of the
/// plan) and how many more there are. `reach` is limits::direct_reach with the same
/// `return_to_depot`. Nothing changes when `unserved` is empty. The plan's predictions must be
/// up to date.
void report_unserved(const Scenario& scenario, std::vector<int> unserved,
                     const std::vector<limits::PackageReach>& reach, bool return_to_depot,
                     Plan* plan);

}  // namespace relayfleet::baselines
