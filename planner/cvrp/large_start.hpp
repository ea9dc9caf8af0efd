#pragma once
// Internal to the CVRP solver: what the large-instance search (ruin_recreate.hpp) builds before
// it starts — neighbour lists from a grid over the coordinates (O(n * k) memory, about O(n * k)
// time for spread-out points; no (n + 1)^2 matrix) and a Clarke-Wright savings start restricted to
// those lists.

#include <vector>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::cvrp {

/// For each customer c (index 1..n; entry 0 empty), its `k` nearest other customers by the
/// problem's distance, nearest first (ties by id), found among the nearest by Euclidean distance
/// of `problem.coordinates` (required). k is capped at n - 1.
std::vector<std::vector<int>> nearest_customers(const CvrpProblem& problem, int k);

/// Clarke-Wright parallel savings on the pairs (c, neighbour of c): merges route ends in order of
/// decreasing saving d(0, i) + d(0, j) - d(i, j) while capacity allows. Every customer ends in
/// exactly one capacity-feasible route (customers whose demand exceeds the capacity excepted:
/// the caller rejects those first).
std::vector<std::vector<int>> savings_routes(const CvrpProblem& problem,
                                             const std::vector<std::vector<int>>& neighbours);

}  // namespace relayfleet::cvrp
