#pragma once
// Direct-delivery baselines on optimal assignment rounds (docs/design.md §4).

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::baselines {

struct HungarianParams {
  bool return_to_depot = false;  // after its last delivery a robot without an end drives back to
                                 // the depot (when there is one)
};

// Both plan the general form without handoffs (docs/baselines.md, "The general form"): a trip
// starts at its packages' origin (the depot unless they have one), a robot carries at most its
// capacity in size units, drives at its own speed, and every robot with an end finishes there
// (one that serves nothing drives start -> end); the drive counts.
//
// Under zones, range or deadline both plan within them (docs/baselines.md, "Operating limits"):
// packages no robot can take within its limits are left out, and the plan is then kInfeasible
// with a reason and the packages in Plan::unserved.

/// Rounds of optimal assignment of every robot to a remaining package on cost
/// |position - o_k| + |o_k - g_k|; each trip carries one package straight from its origin to its
/// goal and the robot starts its next trip where it stopped.
Plan plan_hungarian(const Scenario& scenario, const HungarianParams& params);

/// The same rounds, but a robot loads up to its capacity per round by successive assignments:
/// the first on |position - o_k| + |o_k - g_k|, each later one on the distance from the goal it
/// took in the previous assignment, among the packages waiting at the same point as the first
/// (a batch shares one pickup) that still fit on board. It delivers them in that order.
Plan plan_hungarian_batched(const Scenario& scenario, const HungarianParams& params);

}  // namespace relayfleet::baselines
