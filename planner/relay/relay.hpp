#pragma once
// The relay method (docs/design.md §10, docs/relay.md): fleet distance subject to capacity by
// size, service times, robot ends, zones, range and deadline, with handoffs wherever they help;
// makespan breaks ties. It starts from the plans of cvrp, pdp, hungarian-batched and vcst-rcp,
// searches over requests carried whole or in two legs through the transfer points from the best
// of them, and in the special case under limits adds its zone-tree plans; it keeps the best
// feasible plan, so it is never longer than the shortest feasible one of its candidates.

#include <cstdint>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::relay {

inline constexpr long long kPdpIterationsPer = 10;
inline constexpr long long kLegIterationsPer = 8;
inline constexpr long long kLegPatiencePer = 2;

struct RelayParams {
  std::uint64_t seed = 1;      // route solver and GMM seed, as cvrp's and vcst-rcp's `seed`
  // Route solver iterations without improvement in every routing solve; cvrp's default.
  long long iterations = baselines::kDefaultCvrpIterations;
  int balance_rounds = 8;      // range balancing rounds of the virtual zones (docs/relay.md)
  // The pdp candidate's iterations and the leg search's, per route solver iteration: at the
  // defaults pdp's own default and kDefaultLegIterations.
  long long pdp_iterations = kPdpIterationsPer * baselines::kDefaultCvrpIterations;
  long long leg_iterations = kLegIterationsPer * baselines::kDefaultCvrpIterations;  // 0 = none
  long long leg_patience = kLegPatiencePer * baselines::kDefaultCvrpIterations;  // without a new
                                                                                // best, it stops
};

/// Plans the scenario within the clock's time limit (docs/budgets.md). Precondition:
/// find_scenario_problems(scenario) is empty.
Plan plan_relay(const Scenario& scenario, const RelayParams& params, SearchClock& clock);

}  // namespace relayfleet::relay
