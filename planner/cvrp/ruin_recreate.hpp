#pragma once
// Internal to the CVRP solver: the large-instance search (docs/cvrp.md, "Large instances"), after
// the published descriptions of FILO (Accorsi & Vigo 2021) and SISR (Christiaens & Vanden Berghe
// 2020). A Clarke-Wright savings start on granular neighbour lists, a local search over every
// customer, then iterations of: remove a few strings of customers from routes near a random seed
// customer (SISR's string removal), reinsert them one by one at the cheapest feasible place next
// to one of their neighbours, skipping each candidate place with a small "blink" probability, run
// the local search (local_moves.hpp) on the customers this touched, and accept the result by
// simulated annealing (the temperature falls geometrically from a start to an end value over the
// time limit or the iteration horizon). Memory O(n * neighbours); no (n + 1)^2 matrix.

#include <chrono>
#include <vector>

#include "planner/cvrp/problem.hpp"
#include "planner/cvrp/solver.hpp"

namespace relayfleet::cvrp {

struct RuinRecreateOutcome {
  std::vector<std::vector<int>> routes;  // the best solution found
  long long iterations = 0;              // ruin-and-recreate iterations done
  bool timed_out = false;
};

/// The search above from `start` (the solve's start time) under `params` (stopping criteria as
/// documented on CvrpParams for large instances). Requires coordinates and every demand within
/// the capacity. Deterministic for a seed without a time limit.
RuinRecreateOutcome solve_ruin_recreate(const CvrpProblem& problem, const CvrpParams& params,
                                        std::chrono::steady_clock::time_point start);

}  // namespace relayfleet::cvrp
