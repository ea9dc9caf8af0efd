#pragma once
// The pdp method (docs/pdp.md): pickup-and-delivery routing without transfers. Each robot drives
// from its start through a sequence of pickups at the packages' origins and deliveries at their
// goals to its end, if it has one, keeping sizes within its capacity at every moment, within its
// zone, its range and the deadline; the routes are found by adaptive ruin and recreate over
// requests with local search.

#include <cstdint>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::pdp {

/// Default ruin and recreate iterations (docs/pdp.md).
inline constexpr long long kDefaultIterations = 50000;

struct PdpParams {
  std::uint64_t seed = 1;                     // of the search
  long long iterations = kDefaultIterations;  // ruin and recreate iterations in all
  int neighbours = 30;                        // nearest requests kept per request (candidates)
};

/// Plans the scenario. Packages that no robot can serve within its zone, capacity, range and the
/// deadline, and any the search could not place, are left out: the plan is then kInfeasible with
/// a reason (baselines::report_unserved). The clock bounds the search and hears its progress.
/// Transfer points are ignored: the plan makes no handoff. Deterministic for a seed when the
/// clock has no limit.
Plan plan_pdp(const Scenario& scenario, const PdpParams& params, SearchClock& clock);

struct Problem;
struct Solution;

/// The plan of a solution of `problem` (made from `scenario`): each route as timed actions,
/// a request carried in two legs deposited at its hub and picked up there (the hubs used are
/// the plan's relays, in hub order), the requests left out reported as unserved.
Plan plan_of(const Scenario& scenario, const Problem& problem, const Solution& solution);

}  // namespace relayfleet::pdp
