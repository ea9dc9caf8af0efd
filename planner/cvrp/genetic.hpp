#pragma once
// Internal to the CVRP solver: the hybrid genetic search loop (HGS-CVRP): parents by binary
// tournament, ordered crossover of giant tours, Split, local search (education), repair of
// some infeasible offspring at ten times the penalty, penalty adaptation, and restarts.

#include <chrono>

#include "planner/cvrp/individual.hpp"
#include "planner/cvrp/random.hpp"
#include "planner/cvrp/solver.hpp"

namespace relayfleet::cvrp {

struct GeneticOutcome {
  bool found = false;  // a feasible individual exists (always, given demand <= capacity)
  Individual best;     // best feasible individual found
  long long iterations = 0;  // offspring made (crossover, Split, education)
  bool timed_out = false;    // stopped by the time limit
};

/// Runs the search on `instance` (n >= 2) until a stopping criterion of `params` holds; `start`
/// is when the time limit began (for the time limit and progress reports only).
GeneticOutcome run_genetic(const Instance& instance, const CvrpParams& params,
                           std::chrono::steady_clock::time_point start);

/// Ordered crossover (OX): child keeps a[start..end] (cyclic) in place and fills the other
/// positions with the remaining customers in b's order, starting after end.
void ordered_crossover(const std::vector<int>& a, const std::vector<int>& b, Rng& rng,
                       std::vector<int>* child);

}  // namespace relayfleet::cvrp
