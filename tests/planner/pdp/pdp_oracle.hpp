#pragma once
// Test oracles for the pdp method: the exact shortest plan without transfers of a tiny scenario
// by enumeration, and a check of a plan's timelines against the general problem's rules.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// The least fleet distance (m) of any plan without transfers: every assignment of packages to
/// robots and every order of each robot's pickups and deliveries (pickup first, loads within its
/// capacity, range and deadline kept), the drive to each end included. kUnlimited when no plan
/// serves every package. For a handful of packages only (it enumerates).
double exact_no_transfer_optimum(const Scenario& scenario);

/// Every breach of the general rules in the plan's timelines, as text: a pickup away from the
/// package's origin or of a package picked up before, a delivery of a package not on board or
/// away from its goal, a load above the robot's capacity, a travel faster than its speed, a
/// robot that does not finish at its end, a served package not delivered exactly once, a robot
/// past its range or a delivery after the deadline. Empty when the plan keeps every rule.
std::vector<std::string> general_rule_breaches(const Scenario& scenario, const Plan& plan);

}  // namespace relayfleet::testing
