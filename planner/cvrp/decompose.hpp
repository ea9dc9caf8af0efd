#pragma once
// Internal to the CVRP solver: large instances improved one region at a time. The routes of the
// current solution are grouped into regions of consecutive routes by the polar angle of their
// barycentres around the depot; each region's customers form a sub-CVRP solved by the genetic
// search seeded with the region's routes (so a region never gets worse), and the improved
// routes replace the region's. Every round shifts where the first region starts, so region
// borders move from round to round.

#include <chrono>
#include <vector>

#include "planner/cvrp/problem.hpp"
#include "planner/cvrp/solver.hpp"

namespace relayfleet::cvrp {

using Routes = std::vector<std::vector<int>>;

/// True when solve_cvrp takes the decomposition path for this problem and these parameters.
bool use_decomposition(const CvrpProblem& problem, const CvrpParams& params);

/// Routes in sweep order: customers by polar angle around the depot (ties by id), cut into
/// capacity-feasible routes by an exact Split of that order. O(n * longest route).
Routes sweep_routes(const CvrpProblem& problem);

/// Route indices grouped into regions: routes sorted by the polar angle of their barycentre,
/// then, starting at sorted position `offset` (cyclic), consecutive routes join a region until
/// it holds at least `region_size` customers (the last region takes what is left). Every route
/// is in exactly one region.
std::vector<std::vector<int>> group_routes(const CvrpProblem& problem, const Routes& routes,
                                           int region_size, int offset);

/// Solves the sub-CVRP of the customers of `region` (routes of the whole problem) with the
/// genetic search under `params` (seeded with these routes) and returns the best routes found,
/// in the whole problem's customer ids: the same customers, each once, capacity-feasible, and
/// never longer in total than `region`. `iterations` gets the genetic iterations spent.
Routes improve_region(const CvrpProblem& problem, const Routes& region, const CvrpParams& params,
                      std::chrono::steady_clock::time_point start, long long* iterations);

struct DecompositionOutcome {
  Routes routes;
  long long iterations = 0;  // genetic iterations over all region solves
  int rounds = 0;            // rounds over all regions
  bool timed_out = false;
};

/// The whole decomposition search from `initial` (feasible routes covering every customer):
/// rounds of improve_region over group_routes until the time limit, max_iterations, or (without
/// a time limit) decomposition_stale_rounds rounds in a row without improvement.
DecompositionOutcome solve_by_regions(const CvrpProblem& problem, Routes initial,
                                      const CvrpParams& params,
                                      std::chrono::steady_clock::time_point start);

}  // namespace relayfleet::cvrp
