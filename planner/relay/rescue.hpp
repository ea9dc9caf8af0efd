#pragma once
// Chains for the packages a plan leaves out (docs/relay.md, "Rescue chains"): robots with range
// to spare carry each such package in legs from the depot to its goal, after their planned work.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::relay {

/// The plan with chains appended for as many of its unserved packages as robots with range to
/// spare can carry, nearest goal first: each leg is one robot driving from where it ended to the
/// package, then straight towards the goal as far as its range allows, handing it on there to
/// the next robot (at most `max_legs` legs). Without zones only (with zones it returns the plan
/// unchanged). The result is re-timed; its status and reason are left for the caller to judge
/// (it may be late), its unserved list holds what is still left out.
Plan rescue_unserved(const Scenario& scenario, const Plan& plan, int max_legs = 8);

}  // namespace relayfleet::relay
