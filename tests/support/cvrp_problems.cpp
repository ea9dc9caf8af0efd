#include "tests/support/cvrp_problems.hpp"

#include <cmath>
#include <random>

#include "planner/io/cvrplib.hpp"

namespace relayfleet::testing {

cvrp::CvrpProblem random_cvrp_problem(std::uint64_t seed, int n, int max_demand, int capacity,
                                      bool exact) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> coordinate(0, 1000), demand(1, max_demand);
  cvrp::CvrpProblem p;
  p.num_customers = n;
  p.capacity = capacity;
  p.coordinates.push_back(Vec2{500.0, 500.0});
  p.demand.push_back(0);
  for (int c = 1; c <= n; ++c) {
    const double x = coordinate(rng), y = coordinate(rng);
    p.coordinates.push_back(Vec2{x, y});
    p.demand.push_back(demand(rng));
  }
  if (exact) {
    p.distance_fn = [points = p.coordinates](int i, int j) {
      return std::hypot(points[i].x - points[j].x, points[i].y - points[j].y);
    };
  } else {
    p.distance_fn = [points = p.coordinates](int i, int j) {
      return io::cvrplib_euc_2d(points[i], points[j]);
    };
  }
  return p;
}

std::vector<std::string> cvrp_route_problems(const cvrp::CvrpProblem& problem,
                                             const std::vector<std::vector<int>>& routes) {
  cvrp::CvrpSolution solution{routes, 0.0};
  solution.cost = cvrp::solution_cost(problem, solution);
  return cvrp::validate_solution(problem, solution);
}

double cvrp_routes_cost(const cvrp::CvrpProblem& problem,
                        const std::vector<std::vector<int>>& routes) {
  return cvrp::solution_cost(problem, cvrp::CvrpSolution{routes, 0.0});
}

}  // namespace relayfleet::testing
