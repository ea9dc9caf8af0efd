#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/cvrp/large_start.hpp"
#include "planner/cvrp/local_moves.hpp"
#include "planner/cvrp/problem.hpp"
#include "planner/cvrp/route_set.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/io/cvrplib.hpp"
#include "tests/support/cvrp_problems.hpp"

using relayfleet::Vec2;
using relayfleet::cvrp::CvrpParams;
using relayfleet::cvrp::CvrpProblem;
using relayfleet::cvrp::CvrpProgress;
using relayfleet::cvrp::CvrpResult;
using relayfleet::cvrp::CvrpSolution;
using relayfleet::cvrp::CvrpStatus;
using relayfleet::cvrp::RouteSet;
using relayfleet::cvrp::validate_solution;
using Routes = std::vector<std::vector<int>>;

namespace {

using relayfleet::testing::cvrp_route_problems;
using relayfleet::testing::cvrp_routes_cost;
using relayfleet::testing::random_cvrp_problem;

CvrpParams iteration_params(long long iterations) {
  CvrpParams params;
  params.seed = 7;
  params.max_iterations = iterations;
  params.max_iterations_without_improvement = 0;
  return params;
}

}  // namespace

TEST_CASE("cvrp ruin and recreate: grid neighbour lists equal the brute-force nearest", "[cvrp]") {
  // Clustered and spread points, exact distances (ties by id on both sides).
  for (const int n : {2, 40, 700}) {
    INFO("n " << n);
    const CvrpProblem problem = random_cvrp_problem(11 + n, n, 10, 100, true);
    const int k = 12;
    const auto lists = relayfleet::cvrp::nearest_customers(problem, k);
    REQUIRE(lists.size() == static_cast<std::size_t>(n) + 1);
    for (int c = 1; c <= n; ++c) {
      std::vector<std::pair<double, int>> all;
      for (int o = 1; o <= n; ++o) {
        if (o != c) all.emplace_back(problem.distance(c, o), o);
      }
      std::sort(all.begin(), all.end());
      std::vector<int> expected;
      for (int i = 0; i < std::min<int>(k, n - 1); ++i) expected.push_back(all[i].second);
      CHECK(lists[c] == expected);
    }
  }
}

TEST_CASE("cvrp ruin and recreate: the savings start covers every customer once within capacity",
          "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(3, 900, 30, 200);
  const Routes routes =
      relayfleet::cvrp::savings_routes(problem, relayfleet::cvrp::nearest_customers(problem, 30));
  CHECK(cvrp_route_problems(problem, routes).empty());
  // Far better than one route per customer.
  double singles = 0.0;
  for (int c = 1; c <= problem.num_customers; ++c) singles += 2.0 * problem.distance(0, c);
  CHECK(cvrp_routes_cost(problem, routes) < 0.5 * singles);
}

TEST_CASE("cvrp ruin and recreate: a reverted iteration restores the routes exactly", "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(5, 50, 10, 60);
  const Routes start = {{1, 2, 3, 4}, {5, 6, 7}, {8, 9}};
  RouteSet s(problem, start);
  const double cost = s.cost();
  s.set_route(0, {1, 2});
  s.set_route(1, {5, 3, 6, 7, 4});
  s.set_route(s.empty_route(), {9});
  s.set_route(2, {8});
  CHECK(s.route_of(3) == 1);
  CHECK(s.pos_of(4) == 4);
  CHECK(s.load(1) == problem.demand[5] + problem.demand[3] + problem.demand[6] + problem.demand[7] +
                         problem.demand[4]);
  s.revert();
  for (int r = 0; r < 3; ++r) CHECK(s.route(r) == start[r]);
  CHECK(s.route(3).empty());
  CHECK(s.route_of(3) == 0);
  CHECK(s.pos_of(3) == 2);
  CHECK(s.cost() == cost);
  CHECK(s.prev(1) == 0);
  CHECK(s.next(4) == 0);
  CHECK(s.load_through(3) == problem.demand[1] + problem.demand[2] + problem.demand[3]);
  // Committed edits stay; the best is only what save_best saw.
  s.set_route(0, {4, 3, 2, 1});
  s.commit();
  CHECK(s.route(0) == std::vector<int>{4, 3, 2, 1});
  CHECK(s.best_routes() == start);
  s.save_best();
  CHECK(s.best_routes() == Routes{{4, 3, 2, 1}, {5, 6, 7}, {8, 9}});
  CHECK(s.best_cost() == Approx(cvrp_routes_cost(problem, s.best_routes())));
}

TEST_CASE("cvrp ruin and recreate: the local search only improves and keeps routes feasible",
          "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(9, 400, 30, 200);
  // One route per customer in id order is a poor, feasible start.
  Routes start;
  for (int c = 1; c <= problem.num_customers; ++c) start.push_back({c});
  const auto lists = relayfleet::cvrp::nearest_customers(problem, 20);
  std::vector<std::vector<double>> distances(lists.size());
  for (int c = 1; c <= problem.num_customers; ++c) {
    for (int o : lists[c]) distances[c].push_back(problem.distance(c, o));
  }
  RouteSet s(problem, start);
  relayfleet::cvrp::LocalMoves moves(lists, distances, 20);
  for (int c = 1; c <= problem.num_customers; ++c) moves.activate(c);
  const long long applied = moves.run(s, false, std::chrono::steady_clock::now());
  s.commit();
  s.save_best();
  const Routes after = s.best_routes();
  CHECK(applied > 0);
  CHECK(cvrp_route_problems(problem, after).empty());
  CHECK(s.cost() == Approx(cvrp_routes_cost(problem, after)));
  CHECK(cvrp_routes_cost(problem, after) < 0.5 * cvrp_routes_cost(problem, start));
}

TEST_CASE(
    "cvrp ruin and recreate: large instances are valid, deterministic, no worse than "
    "their start",
    "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(17, 800, 30, 200);
  const CvrpParams params = iteration_params(3000);
  REQUIRE(relayfleet::cvrp::use_ruin_recreate(problem, params));
  const CvrpResult a = relayfleet::cvrp::solve_cvrp(problem, params);
  const CvrpResult b = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(a.status == CvrpStatus::kOk);
  CHECK(validate_solution(problem, a.solution).empty());
  CHECK(a.iterations == 3000);
  CHECK(a.solution.routes == b.solution.routes);
  CHECK(a.solution.cost == b.solution.cost);
  const Routes start = relayfleet::cvrp::savings_routes(
      problem, relayfleet::cvrp::nearest_customers(problem, params.large_neighbours));
  CHECK(a.solution.cost < cvrp_routes_cost(problem, start));
  // Another seed searches differently.
  CvrpParams other = params;
  other.seed = 8;
  CHECK(relayfleet::cvrp::solve_cvrp(problem, other).solution.routes != a.solution.routes);
}

TEST_CASE("cvrp ruin and recreate: iterations without improvement stop the search", "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(21, 650, 30, 200);
  CvrpParams params;
  params.seed = 3;
  params.max_iterations_without_improvement = 200;
  params.anneal_iterations_per_customer = 2;
  std::vector<CvrpProgress> reports;
  params.on_progress = [&reports](const CvrpProgress& p) { reports.push_back(p); };
  const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(result.status == CvrpStatus::kOk);
  CHECK(validate_solution(problem, result.solution).empty());
  // The annealing horizon (2 per customer), then 200 in a row without improvement.
  CHECK(result.iterations >= 2 * 650 + 200);
  REQUIRE(!reports.empty());
  // The last report is the end: its best is the result and it saw the stale count run out.
  CHECK(reports.back().best_cost == Approx(result.solution.cost));
  CHECK(reports.back().iterations_without_improvement == 200);
  CHECK(reports.back().iteration == result.iterations);
  for (std::size_t k = 1; k < reports.size(); ++k) {
    CHECK(reports[k].best_cost <= reports[k - 1].best_cost);
  }
}

TEST_CASE("cvrp ruin and recreate: only large instances with coordinates take it", "[cvrp]") {
  CvrpParams params;
  CvrpProblem problem = random_cvrp_problem(1, params.ruin_recreate_threshold, 30, 200);
  CHECK_FALSE(relayfleet::cvrp::use_ruin_recreate(problem, params));
  problem = random_cvrp_problem(1, params.ruin_recreate_threshold + 1, 30, 200);
  CHECK(relayfleet::cvrp::use_ruin_recreate(problem, params));
  problem.coordinates.clear();
  CHECK_FALSE(relayfleet::cvrp::use_ruin_recreate(problem, params));
  params.ruin_recreate_threshold = 0;
  problem = random_cvrp_problem(1, 5000, 30, 200);
  CHECK_FALSE(relayfleet::cvrp::use_ruin_recreate(problem, params));
}

TEST_CASE("cvrp ruin and recreate: a time limit ends it with the time-limit status", "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(23, 700, 30, 200);
  CvrpParams params;
  params.seed = 4;
  params.time_limit_seconds = 0.05;
  params.max_iterations_without_improvement = 0;
  const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(result.status == CvrpStatus::kTimeLimit);
  CHECK(validate_solution(problem, result.solution).empty());
}

TEST_CASE("cvrp ruin and recreate: a demand over the capacity is infeasible", "[cvrp]") {
  CvrpProblem problem = random_cvrp_problem(29, 700, 30, 200);
  problem.demand[350] = 201;
  const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, iteration_params(10));
  CHECK(result.status == CvrpStatus::kInfeasible);
  CHECK(result.solution.routes.empty());
}

TEST_CASE("cvrp ruin and recreate: customers sharing a few positions are solved", "[cvrp]") {
  // 700 customers on 5 points (the depot's among them): zero distances and a degenerate grid.
  CvrpProblem problem = random_cvrp_problem(31, 700, 30, 200);
  const std::vector<Vec2> spots = {{500, 500}, {100, 100}, {900, 100}, {100, 900}, {900, 900}};
  for (int c = 1; c <= problem.num_customers; ++c) problem.coordinates[c] = spots[c % 5];
  problem.distance_fn = [points = problem.coordinates](int i, int j) {
    return relayfleet::io::cvrplib_euc_2d(points[i], points[j]);
  };
  const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, iteration_params(500));
  CHECK(result.status == CvrpStatus::kOk);
  CHECK(validate_solution(problem, result.solution).empty());
  const auto lists = relayfleet::cvrp::nearest_customers(problem, 10);
  for (int c : {1, 2, 699}) {
    REQUIRE(lists[c].size() == 10);
    for (int o : lists[c]) CHECK(problem.distance(c, o) == 0.0);  // its own spot holds 140
  }
}

TEST_CASE("cvrp solver: a time limit too short for any search still returns a valid solution",
          "[cvrp]") {
  // The genetic search (300 customers) and ruin and recreate (700): each returns its feasible
  // start at the least.
  for (const int n : {300, 700}) {
    INFO(n << " customers");
    const CvrpProblem problem = random_cvrp_problem(29, n, 30, 200);
    CvrpParams params;
    params.time_limit_seconds = 1e-9;
    REQUIRE(relayfleet::cvrp::use_ruin_recreate(problem, params) == (n == 700));
    const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, params);
    CHECK(result.status == CvrpStatus::kTimeLimit);
    CHECK(validate_solution(problem, result.solution).empty());
  }
}
