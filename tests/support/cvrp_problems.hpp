#pragma once
// CVRP problems for the route-solver tests: uniform random instances and solution checks.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::testing {

/// `n` uniform customers in [0, 1000]^2 around a central depot, demands 1..max_demand; rounded
/// Euclidean distances as CVRPLIB's X set, or exact ones with `exact`.
cvrp::CvrpProblem random_cvrp_problem(std::uint64_t seed, int n, int max_demand, int capacity,
                                      bool exact = false);

/// Violations of `routes` as a solution of `problem` (coverage, capacity); empty when valid.
std::vector<std::string> cvrp_route_problems(const cvrp::CvrpProblem& problem,
                                             const std::vector<std::vector<int>>& routes);

/// The total length of `routes` under the problem's distances.
double cvrp_routes_cost(const cvrp::CvrpProblem& problem, const std::vector<std::vector<int>>& routes);

}  // namespace relayfleet::testing
