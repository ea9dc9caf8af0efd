#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "planner/cvrp/decompose.hpp"
#include "planner/cvrp/problem.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/io/cvrplib.hpp"
#include "tests/support/cvrp_problems.hpp"

using relayfleet::Vec2;
using relayfleet::cvrp::CvrpParams;
using relayfleet::cvrp::CvrpProblem;
using relayfleet::cvrp::CvrpResult;
using relayfleet::cvrp::CvrpSolution;
using relayfleet::cvrp::CvrpStatus;
using relayfleet::cvrp::Routes;
using relayfleet::cvrp::validate_solution;

namespace {

using relayfleet::testing::cvrp_route_problems;
using relayfleet::testing::cvrp_routes_cost;
using relayfleet::testing::random_cvrp_problem;

std::string cvrplib_file(const std::string& name) {
  const std::string path = RELAYFLEET_SOURCE_DIR "/tests/data/cvrplib/" + name;
  INFO("CVRPLIB data file missing: " << path << " (see tests/data/cvrplib/README.md)");
  REQUIRE(std::filesystem::exists(path));
  return path;
}

}  // namespace

TEST_CASE("cvrp decomposition: the sweep start is feasible and covers every customer once",
          "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(3, 900, 30, 200);
  const Routes routes = relayfleet::cvrp::sweep_routes(problem);
  CHECK(cvrp_route_problems(problem, routes).empty());
  CHECK(routes.size() >= 900 * 15 / 200);  // at least the demand bound (mean demand 15.5)
}

TEST_CASE("cvrp decomposition: regions hold every route exactly once, for every offset", "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(5, 800, 30, 200);
  const Routes routes = relayfleet::cvrp::sweep_routes(problem);
  for (int offset : {0, 1, 3, 7, 100}) {
    INFO("offset " << offset);
    const auto regions = relayfleet::cvrp::group_routes(problem, routes, 120, offset);
    std::vector<int> seen(routes.size(), 0);
    for (const auto& region : regions) {
      CHECK(!region.empty());
      for (int r : region) ++seen.at(r);
    }
    CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
    CHECK(regions.size() >= 2);
  }
  // A different offset moves the region borders.
  CHECK(relayfleet::cvrp::group_routes(problem, routes, 120, 0) !=
        relayfleet::cvrp::group_routes(problem, routes, 120, 2));
}

TEST_CASE("cvrp decomposition: improving a region never worsens it and keeps its customers",
          "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(9, 700, 30, 200);
  const Routes routes = relayfleet::cvrp::sweep_routes(problem);
  const auto regions = relayfleet::cvrp::group_routes(problem, routes, 100, 0);
  REQUIRE(regions.size() >= 3);
  CvrpParams params;
  params.seed = 4;
  params.max_iterations = 60;
  params.max_iterations_without_improvement = 0;
  bool some_better = false;
  for (std::size_t g = 0; g < 3; ++g) {
    Routes region;
    std::vector<int> customers;
    for (int r : regions[g]) {
      region.push_back(routes[r]);
      customers.insert(customers.end(), routes[r].begin(), routes[r].end());
    }
    long long iterations = 0;
    const Routes improved = relayfleet::cvrp::improve_region(
        problem, region, params, std::chrono::steady_clock::now(), &iterations);
    CHECK(iterations == 60);
    CHECK(cvrp_routes_cost(problem, improved) <= cvrp_routes_cost(problem, region));
    some_better = some_better || cvrp_routes_cost(problem, improved) < cvrp_routes_cost(problem, region);
    std::vector<int> after;
    for (const auto& route : improved) {
      CHECK(!route.empty());
      long long load = 0;
      for (int c : route) load += problem.demand[c];
      CHECK(load <= problem.capacity);
      after.insert(after.end(), route.begin(), route.end());
    }
    std::sort(customers.begin(), customers.end());
    std::sort(after.begin(), after.end());
    CHECK(after == customers);
  }
  CHECK(some_better);  // a sweep start is far from optimal
  // Already improved routes come back no worse (the seed is the search's first best).
  Routes region;
  for (int r : regions[0]) region.push_back(routes[r]);
  long long iterations = 0;
  const Routes once = relayfleet::cvrp::improve_region(
      problem, region, params, std::chrono::steady_clock::now(), &iterations);
  params.seed = 5;
  const Routes twice = relayfleet::cvrp::improve_region(
      problem, once, params, std::chrono::steady_clock::now(), &iterations);
  CHECK(cvrp_routes_cost(problem, twice) <= cvrp_routes_cost(problem, once));
}

TEST_CASE("cvrp decomposition: large instances give valid, deterministic merged solutions",
          "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(17, 650, 30, 200);
  CvrpParams params;
  params.seed = 2;
  params.max_iterations = 400;  // region iterations in total
  params.region_iterations = 50;
  params.large_method = relayfleet::cvrp::LargeMethod::kRegions;
  REQUIRE(relayfleet::cvrp::use_decomposition(problem, params));
  const CvrpResult a = relayfleet::cvrp::solve_cvrp(problem, params);
  const CvrpResult b = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(a.status == CvrpStatus::kOk);
  CHECK(validate_solution(problem, a.solution).empty());
  CHECK(a.solution.routes == b.solution.routes);
  CHECK(a.iterations >= 400);
  CHECK(a.restarts >= 2);  // rounds: region borders moved at least once
  CHECK(a.solution.cost < cvrp_routes_cost(problem, relayfleet::cvrp::sweep_routes(problem)));
  // Without a time limit or total it stops after rounds without improvement.
  params.max_iterations = 0;
  params.max_iterations_without_improvement = 1;  // only region solves' own budgets apply
  params.region_iterations = 5;
  params.decomposition_stale_rounds = 1;
  const CvrpResult c = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(c.status == CvrpStatus::kOk);
  CHECK(validate_solution(problem, c.solution).empty());
  CHECK(c.solution.cost < cvrp_routes_cost(problem, relayfleet::cvrp::sweep_routes(problem)));
}

TEST_CASE("cvrp decomposition: a whole-instance start under a time limit stays valid", "[cvrp]") {
  const CvrpProblem problem = random_cvrp_problem(23, 620, 30, 200);
  CvrpParams params;
  params.seed = 3;
  params.time_limit_seconds = 1.0;
  params.global_share = 0.3;
  params.large_method = relayfleet::cvrp::LargeMethod::kRegions;
  params.region_iterations = 30;
  const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, params);
  CHECK(result.status == CvrpStatus::kTimeLimit);
  CHECK(validate_solution(problem, result.solution).empty());
}

TEST_CASE("cvrp decomposition: only large instances with coordinates take it", "[cvrp]") {
  CvrpParams params;
  CvrpProblem problem = random_cvrp_problem(1, params.decomposition_threshold, 30, 200);
  CHECK_FALSE(relayfleet::cvrp::use_decomposition(problem, params));
  problem = random_cvrp_problem(1, params.decomposition_threshold + 1, 30, 200);
  CHECK(relayfleet::cvrp::use_decomposition(problem, params));
  problem.coordinates.clear();
  CHECK_FALSE(relayfleet::cvrp::use_decomposition(problem, params));
  params.decomposition_threshold = 0;
  problem = random_cvrp_problem(1, 5000, 30, 200);
  CHECK_FALSE(relayfleet::cvrp::use_decomposition(problem, params));
}

// The small X instances at the `cvrp` method's budget of 100 iterations without improvement
// (as `relayfleet bench cvrp --iterations 100 --quick`): the costs and iteration counts the
// search gave before decomposition existed (docs/cvrp.md gaps 4.882, 1.074, 0.628, 0.398 %).
TEST_CASE("cvrp decomposition: the small-instance path is unchanged", "[cvrp][golden]") {
  const std::vector<std::tuple<std::string, double, long long>> cases = {
      {"X-n101-k25", 28938.0, 114},
      {"X-n106-k14", 26645.0, 175},
      {"X-n157-k13", 16982.0, 128},
  };
  for (const auto& [name, cost, iterations] : cases) {
    INFO(name);
    const auto instance = relayfleet::io::read_cvrplib_instance(cvrplib_file(name + ".vrp"));
    CvrpParams params;
    params.seed = 1;
    params.max_iterations_without_improvement = 100;
    params.restart_after = 100;
    REQUIRE_FALSE(relayfleet::cvrp::use_decomposition(instance.problem, params));
    const CvrpResult result = relayfleet::cvrp::solve_cvrp(instance.problem, params);
    CHECK(result.solution.cost == cost);
    CHECK(result.iterations == iterations);
  }
}

TEST_CASE("cvrp solver: a time limit too short for any search still returns a valid solution",
          "[cvrp]") {
  // The genetic search (300 customers), the ruin and recreate path and the regions path with a
  // whole-instance start (700 customers): each returns its feasible start at the least.
  for (const int n : {300, 700}) {
    for (const auto method : {relayfleet::cvrp::LargeMethod::kRuinRecreate,
                              relayfleet::cvrp::LargeMethod::kRegions}) {
      INFO(n << " customers, large method " << static_cast<int>(method));
      const CvrpProblem problem = random_cvrp_problem(29, n, 30, 200);
      CvrpParams params;
      params.time_limit_seconds = 1e-9;
      params.large_method = method;
      params.global_share = 0.5;
      const CvrpResult result = relayfleet::cvrp::solve_cvrp(problem, params);
      CHECK(result.status == CvrpStatus::kTimeLimit);
      CHECK(validate_solution(problem, result.solution).empty());
    }
  }
}
