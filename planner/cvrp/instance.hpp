#pragma once
// Internal to the CVRP solver: the problem as the search reads it — a dense distance matrix,
// granular neighbour lists and polar angles, computed once per solve.

#include <vector>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::cvrp {

/// Polar angles are integers in [0, kAngleSteps): exact, so sector tests never depend on
/// rounding.
inline constexpr int kAngleSteps = 65536;

struct Instance {
  int n = 0;                 // customers; nodes 0..n, 0 = depot
  int capacity = 0;          // same unit as demand
  std::vector<int> demand;   // size n + 1
  std::vector<double> dist;  // (n + 1)^2 row-major, symmetric (m)
  // neighbours[c]: customers whose moves with c are tried, nearest first; symmetric relation.
  std::vector<std::vector<int>> neighbours;
  bool has_coordinates = false;
  std::vector<Vec2> coordinates;  // size n + 1 when has_coordinates
  std::vector<int> polar_angle;   // per node in [0, kAngleSteps), all 0 without coordinates
  int max_demand = 0;
  long long total_demand = 0;

  double d(int i, int j) const { return dist[static_cast<std::size_t>(i) * (n + 1) + j]; }
};

/// Builds the matrix and neighbour lists (each customer's `granular_size` nearest, then made
/// symmetric). Throws std::invalid_argument on a malformed problem (see solve_cvrp).
Instance build_instance(const CvrpProblem& problem, int granular_size);

/// The checks of build_instance that need no distance matrix: sizes, demands, capacity. Throws
/// std::invalid_argument like build_instance.
void check_problem_sizes(const CvrpProblem& problem);

}  // namespace relayfleet::cvrp
