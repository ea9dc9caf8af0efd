#pragma once
// Direct-delivery baselines on optimal assignment rounds (docs/design.md §4).

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::baselines {

struct HungarianParams {
  bool return_to_depot = false;  // after its last delivery a robot drives back to the depot
};

// Under zones, range or deadline both plan within them (docs/baselines.md, "Operating limits"):
// packages no robot can take within its limits are left out, and the plan is then kInfeasible
// with a reason and the packages in Plan::unserved.

/// Rounds of optimal assignment of every robot to a remaining package on cost
/// |position - S| + |S - g|; each trip carries one package straight from S to its goal and
/// the robot starts its next trip where it stopped.
Plan plan_hungarian(const Scenario& scenario, const HungarianParams& params);

/// The same rounds, but a robot loads up to C goals per round, chosen by C successive
/// assignments: the first on |position - S| + |S - g|, each later one on the distance from
/// the goal it took in the previous assignment. It delivers them in that order.
Plan plan_hungarian_batched(const Scenario& scenario, const HungarianParams& params);

}  // namespace relayfleet::baselines
