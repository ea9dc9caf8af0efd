#pragma once
// The CVRP baseline (docs/design.md §4): capacitated trips from the depot by the route solver, then
// trips assigned to robots that start at their own positions.

#include <cstdint>
#include <string>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::baselines {

enum class CvrpFleet {
  kMinDistance,  // fleet=min: use the robots that minimise total distance
  kAll,          // fleet=all: give every robot a trip (while trips last), for a shorter makespan
};

/// The route solver's default stopping criterion: iterations without improvement. cvrp and relay
/// share it, so that relay's cvrp candidate at its defaults is cvrp at its own (docs/relay.md).
inline constexpr long long kDefaultCvrpIterations = 5000;

struct CvrpMethodParams {
  bool return_to_depot = false;        // every robot's last trip returns to the depot too
  CvrpFleet fleet = CvrpFleet::kMinDistance;
  double max_makespan = 0.0;           // s, 0 = none; more robots are used until it is met
  std::uint64_t seed = 1;              // route solver seed
  // The route solver's max_iterations_without_improvement, and the genetic search's
  // restart_after (cvrp::CvrpParams); without a time limit the plan is deterministic.
  long long iterations = kDefaultCvrpIterations;
  // s of route-solver wall time for this call (plan_cvrp: all its solves together; solve_routes:
  // the one solve); 0 = what the clock has left, none without a clock or a limit on it.
  double time_limit = 0.0;
  // The method's budget (docs/budgets.md): no solve outlasts it, each hears of the
  // best cost as it goes and notes on it when the time stopped it. Null = no clock.
  SearchClock* clock = nullptr;
};

/// True when the scenario uses a feature of the general form that changes a cvrp plan: any but
/// transfer points (it makes no handoffs).
bool uses_general_form(const Scenario& scenario);

/// Why plan_cvrp does not plan a scenario whose features it otherwise takes, "" when it does
/// (docs/cvrp.md, "Mixed fleets and ends"): packages waiting at more than one point, and the
/// general form under operating limits. The cvrp method's refusal, and the relay method's test of
/// whether to start from cvrp.
std::string cvrp_refusal(const Scenario& scenario);

/// Multi-trip capacitated routing from the depot, or from the one point every package waits at
/// (docs/cvrp.md, "Mixed fleets and ends": sizes, robot capacities, speeds and ends, without
/// operating limits; the method refuses several origins, and the general form under limits,
/// through methods::MethodInfo::refuses). Status is kInfeasible when max_makespan cannot
/// be met even with every robot (the plan is still the one with the most robots tried), or when
/// some packages cannot be served within zones, range and deadline (docs/cvrp.md, "Operating
/// limits"): they are in Plan::unserved, the reason names the first.
Plan plan_cvrp(const Scenario& scenario, const CvrpMethodParams& params);

}  // namespace relayfleet::baselines
