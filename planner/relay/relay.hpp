#pragma once
// The relay method (docs/design.md §10, docs/relay.md): fleet distance subject to capacity,
// service times, zones, range and deadline, with handoffs wherever they help; makespan breaks
// ties. It starts from the plans of cvrp and vcst-rcp and keeps the best feasible plan of those
// and of its own zone-tree plans, so it is never longer than the shorter feasible one of them.

#include <cstdint>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::relay {

struct RelayParams {
  std::uint64_t seed = 1;      // route solver and GMM seed, as cvrp's and vcst-rcp's `seed`
  // Route solver iterations without improvement in every routing solve; cvrp's default.
  long long iterations = baselines::kDefaultCvrpIterations;
  int balance_rounds = 8;      // range balancing rounds of the virtual zones (docs/relay.md)
};

/// Plans the scenario within the clock's time limit (docs/budgets.md). Precondition:
/// find_scenario_problems(scenario) is empty.
Plan plan_relay(const Scenario& scenario, const RelayParams& params, SearchClock& clock);

}  // namespace relayfleet::relay
