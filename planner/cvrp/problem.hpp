#pragma once
// Closed capacitated vehicle routing (docs/design.md §4, CVRP baseline): the problem and solution types
// the route solver reads and returns, and a checker that reports violations as data.

#include <functional>
#include <string>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::cvrp {

/// Node 0 is the depot, nodes 1..num_customers the customers. Every route starts and ends at the
/// depot; the number of routes is free (trips are assigned to robots later, docs/design.md §4).
/// Distances must be finite, non-negative and symmetric.
struct CvrpProblem {
  int num_customers = 0;    // n
  std::vector<int> demand;  // size n + 1, demand[0] = 0; packages (any unit shared with capacity)
  int capacity = 0;         // the most demand one route may carry, > 0
  // Dense (n + 1) x (n + 1) row-major distances (m); when empty, `distance_fn` is used instead.
  std::vector<double> distance_matrix;
  std::function<double(int, int)> distance_fn;  // distance (m) between two nodes, if no matrix
  // Optional node positions (size n + 1 or empty). Only used to order routes by polar angle
  // around the depot, which makes crossover and SWAP* faster; never needed for correctness.
  std::vector<Vec2> coordinates;

  /// Distance (m) from node i to node j, from the matrix if there is one.
  double distance(int i, int j) const {
    if (!distance_matrix.empty()) {
      return distance_matrix[static_cast<std::size_t>(i) * (num_customers + 1) + j];
    }
    return distance_fn(i, j);
  }
};

/// A set of routes; each lists customer ids in visiting order, the depot implicit at both ends.
struct CvrpSolution {
  std::vector<std::vector<int>> routes;
  double cost = 0.0;  // total distance (m)
};

/// Length (m) of depot -> route -> depot.
double route_cost(const CvrpProblem& problem, const std::vector<int>& route);

/// Sum of route_cost over all routes (m).
double solution_cost(const CvrpProblem& problem, const CvrpSolution& solution);

/// Every violation, one message each, empty when the solution is valid: customer ids in range,
/// every customer in exactly one route, no empty route, each route's demand within capacity,
/// and `cost` equal to the recomputed cost (relative tolerance 1e-9).
std::vector<std::string> validate_solution(const CvrpProblem& problem,
                                           const CvrpSolution& solution);

}  // namespace relayfleet::cvrp
