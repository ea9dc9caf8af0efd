#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/cvrp/problem.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/io/cvrplib.hpp"

using relayfleet::InputError;
using relayfleet::Vec2;
using relayfleet::cvrp::CvrpParams;
using relayfleet::cvrp::CvrpProblem;
using relayfleet::cvrp::CvrpProgress;
using relayfleet::cvrp::CvrpResult;
using relayfleet::cvrp::CvrpSolution;
using relayfleet::cvrp::CvrpStatus;
using relayfleet::cvrp::solution_cost;
using relayfleet::cvrp::solve_cvrp;
using relayfleet::cvrp::validate_solution;
using relayfleet::io::parse_cvrplib_instance;
using relayfleet::io::parse_cvrplib_solution;
using relayfleet::io::read_cvrplib_instance;
using relayfleet::io::read_cvrplib_solution;

namespace {

// The CVRPLIB instances in the repository (tests/data/cvrplib/README.md says which test uses
// which file).
std::string cvrplib_dir() { return RELAYFLEET_SOURCE_DIR "/tests/data/cvrplib"; }

// A data file the test needs; a missing one fails the test, so a green run has checked it.
std::string cvrplib_file(const std::string& name) {
  const std::string path = cvrplib_dir() + "/" + name;
  INFO("CVRPLIB data file missing: " << path << " (see tests/data/cvrplib/README.md)");
  REQUIRE(std::filesystem::exists(path));
  return path;
}

// (instance name, best-known cost) from bks.csv.
std::vector<std::pair<std::string, double>> read_bks() {
  std::vector<std::pair<std::string, double>> rows;
  std::ifstream in(cvrplib_file("bks.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string name, n, capacity, bks;
    std::getline(fields, name, ',');
    std::getline(fields, n, ',');
    std::getline(fields, capacity, ',');
    std::getline(fields, bks, ',');
    if (!name.empty()) rows.emplace_back(name, std::stod(bks));
  }
  return rows;
}

// Uniform points in a 100 m square, demands 1..max_demand, Euclidean distances as a matrix.
CvrpProblem random_problem(std::mt19937_64& rng, int n, int max_demand, int capacity) {
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  std::uniform_int_distribution<int> demand(1, max_demand);
  CvrpProblem problem;
  problem.num_customers = n;
  problem.capacity = capacity;
  problem.demand.assign(n + 1, 0);
  for (int c = 1; c <= n; ++c) problem.demand[c] = demand(rng);
  for (int c = 0; c <= n; ++c) problem.coordinates.push_back({coordinate(rng), coordinate(rng)});
  problem.distance_matrix.resize(static_cast<std::size_t>(n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      problem.distance_matrix[i * (n + 1) + j] =
          relayfleet::distance(problem.coordinates[i], problem.coordinates[j]);
    }
  }
  return problem;
}

// Exact optimum: the shortest closed tour of every feasible customer subset (all orders), then
// the cheapest partition of all customers into such subsets.
double brute_force_optimum(const CvrpProblem& problem) {
  const int n = problem.num_customers;
  const int full = (1 << n) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> tour(full + 1, inf);
  for (int mask = 1; mask <= full; ++mask) {
    std::vector<int> members;
    int load = 0;
    for (int c = 1; c <= n; ++c) {
      if (mask & (1 << (c - 1))) {
        members.push_back(c);
        load += problem.demand[c];
      }
    }
    if (load > problem.capacity) continue;
    do {
      tour[mask] = std::min(tour[mask], relayfleet::cvrp::route_cost(problem, members));
    } while (std::next_permutation(members.begin(), members.end()));
  }
  std::vector<double> best(full + 1, inf);
  best[0] = 0.0;
  for (int mask = 1; mask <= full; ++mask) {
    const int lowest = mask & -mask;  // the route holding the lowest customer left
    for (int sub = mask; sub > 0; sub = (sub - 1) & mask) {
      if ((sub & lowest) && tour[sub] < inf)
        best[mask] = std::min(best[mask], tour[sub] + best[mask ^ sub]);
    }
  }
  return best[full];
}

CvrpParams iteration_params(std::uint64_t seed, long long without_improvement) {
  CvrpParams params;
  params.seed = seed;
  params.max_iterations_without_improvement = without_improvement;
  return params;
}

// The error a .vrp text raises, or a failed check when it raises none.
InputError vrp_error(const std::string& text) {
  try {
    parse_cvrplib_instance(text, "bad.vrp");
  } catch (const InputError& error) {
    return error;
  }
  FAIL("no InputError for:\n" << text);
  throw std::logic_error("unreachable");
}

const char* const kSmallVrp =
    "NAME : small\n"                   // 1
    "COMMENT : \"three customers\"\n"  // 2
    "TYPE : CVRP\n"                    // 3
    "DIMENSION : 4\n"                  // 4
    "EDGE_WEIGHT_TYPE : EUC_2D\n"      // 5
    "CAPACITY : 10\n"                  // 6
    "NODE_COORD_SECTION\n"             // 7
    "1 0 0\n"                          // 8
    "2 3 4\n"                          // 9
    "3 0 10\n"                         // 10
    "4 1 1\n"                          // 11
    "DEMAND_SECTION\n"                 // 12
    "1 0\n"                            // 13
    "2 5\n"                            // 14
    "3 5\n"                            // 15
    "4 4\n"                            // 16
    "DEPOT_SECTION\n"                  // 17
    " 1\n"                             // 18
    " -1\n"                            // 19
    "EOF\n";                           // 20

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::stringstream in(text);
  std::string out, current;
  for (int k = 1; std::getline(in, current); ++k) out += (k == line ? with : current) + "\n";
  return out;
}

}  // namespace

TEST_CASE("cvrp: the .sol files cost exactly the best-known costs of bks.csv", "[cvrp][io]") {
  const auto rows = read_bks();
  REQUIRE(rows.size() == 7);
  for (const auto& [name, bks] : rows) {
    INFO(name);
    const auto instance = read_cvrplib_instance(cvrplib_file(name + ".vrp"));
    const auto sol = read_cvrplib_solution(cvrplib_file(name + ".sol"));
    CHECK(instance.name == name);
    CvrpSolution solution{sol.routes, sol.cost};
    CHECK(sol.cost == bks);
    CHECK(solution_cost(instance.problem, solution) == bks);
    CHECK(validate_solution(instance.problem, solution).empty());
  }
}

TEST_CASE("cvrp: golden cost on X-n101-k25 with a pinned seed and iteration budget",
          "[cvrp][golden]") {
  const auto instance = read_cvrplib_instance(cvrplib_file("X-n101-k25.vrp"));
  CvrpParams params;
  params.seed = 7;
  params.max_iterations = 4000;
  params.max_iterations_without_improvement = 0;
  const CvrpResult result = solve_cvrp(instance.problem, params);
  CHECK(result.status == CvrpStatus::kOk);
  CHECK(result.iterations == 4000);
  CHECK(validate_solution(instance.problem, result.solution).empty());
  // A change here is a change of the search's behaviour: say why in the commit (BKS 27591).
  CHECK(result.solution.cost == 27591.0);
}

// The small X instances at the `cvrp` method's budget of 100 iterations without improvement
// (as `relayfleet bench cvrp --iterations 100 --quick`): the genetic search's costs and
// iteration counts (docs/cvrp.md gaps 4.882, 1.074, 0.628 %).
TEST_CASE("cvrp: golden costs on the small X instances at the cvrp method's budget",
          "[cvrp][golden]") {
  const std::vector<std::tuple<std::string, double, long long>> cases = {
      {"X-n101-k25", 28938.0, 114},
      {"X-n106-k14", 26645.0, 175},
      {"X-n157-k13", 16982.0, 128},
  };
  for (const auto& [name, cost, iterations] : cases) {
    INFO(name);
    const auto instance = read_cvrplib_instance(cvrplib_file(name + ".vrp"));
    CvrpParams params;
    params.seed = 1;
    params.max_iterations_without_improvement = 100;
    params.restart_after = 100;
    REQUIRE_FALSE(relayfleet::cvrp::use_ruin_recreate(instance.problem, params));
    const CvrpResult result = solve_cvrp(instance.problem, params);
    CHECK(result.solution.cost == cost);
    CHECK(result.iterations == iterations);
  }
}

TEST_CASE("cvrp: same seed and iterations give the same routes", "[cvrp]") {
  std::mt19937_64 rng(11);
  const CvrpProblem problem = random_problem(rng, 60, 9, 30);
  CvrpParams params = iteration_params(3, 0);
  params.max_iterations = 600;
  const CvrpResult a = solve_cvrp(problem, params);
  const CvrpResult b = solve_cvrp(problem, params);
  CHECK(a.solution.routes == b.solution.routes);
  CHECK(a.solution.cost == b.solution.cost);  // bit-identical, not merely close
  CHECK(a.iterations == b.iterations);
}

TEST_CASE("cvrp: progress counts iterations without improving the overall best", "[cvrp]") {
  std::mt19937_64 rng(5);
  const CvrpProblem problem = random_problem(rng, 40, 9, 30);
  CvrpParams params = iteration_params(2, 60);
  params.restart_after = 10;  // restarts reset their own count, not the one reported
  params.progress_interval = 1;
  std::vector<CvrpProgress> reports;
  params.on_progress = [&reports](const CvrpProgress& p) { reports.push_back(p); };
  const CvrpResult result = solve_cvrp(problem, params);
  REQUIRE(!reports.empty());
  CHECK(reports.back().iteration == result.iterations);
  CHECK(reports.back().iterations_without_improvement == 60);
  CHECK(reports.back().best_cost == Approx(result.solution.cost));
}

TEST_CASE("cvrp: random small instances give valid solutions", "[cvrp]") {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + trial % 39;
    const int max_demand = 1 + trial % 7;
    const int capacity = max_demand + static_cast<int>(rng() % 25);
    CvrpProblem problem = random_problem(rng, n, max_demand, capacity);
    // Exercise the callback path and the path without coordinates too.
    if (trial % 3 == 1) {
      const std::vector<double> matrix = problem.distance_matrix;
      problem.distance_matrix.clear();
      problem.distance_fn = [matrix, n](int i, int j) { return matrix[i * (n + 1) + j]; };
    }
    if (trial % 4 == 2) problem.coordinates.clear();
    INFO("trial " << trial << ", n " << n << ", capacity " << capacity);
    const CvrpResult result = solve_cvrp(problem, iteration_params(trial, 150));
    REQUIRE(result.status == CvrpStatus::kOk);
    const std::vector<std::string> errors = validate_solution(problem, result.solution);
    for (const std::string& e : errors) INFO(e);
    CHECK(errors.empty());
    // Never worse than one route per customer.
    double separate = 0.0;
    for (int c = 1; c <= n; ++c) separate += 2.0 * problem.distance(0, c);
    CHECK(result.solution.cost <= separate + 1e-9);
  }
}

TEST_CASE("cvrp: tiny instances are solved to optimality (brute force)", "[cvrp]") {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 5 + trial % 3;
    const CvrpProblem problem = random_problem(rng, n, 5, 5 + static_cast<int>(rng() % 11));
    INFO("trial " << trial);
    const CvrpResult result = solve_cvrp(problem, iteration_params(trial + 1, 100));
    CHECK(validate_solution(problem, result.solution).empty());
    CHECK(result.solution.cost == Approx(brute_force_optimum(problem)).epsilon(1e-9));
  }
}

TEST_CASE("cvrp: degenerate problems and misuse", "[cvrp]") {
  CvrpProblem none;
  none.capacity = 1;
  none.demand = {0};
  none.distance_matrix = {0.0};
  const CvrpResult empty = solve_cvrp(none, iteration_params(1, 10));
  CHECK(empty.status == CvrpStatus::kOk);
  CHECK(empty.solution.routes.empty());

  CvrpProblem one;
  one.num_customers = 1;
  one.capacity = 1;
  one.demand = {0, 1};
  one.distance_fn = [](int i, int j) { return i == j ? 0.0 : 2.5; };
  const CvrpResult single = solve_cvrp(one, iteration_params(1, 10));
  CHECK(single.solution.routes == std::vector<std::vector<int>>{{1}});
  CHECK(single.solution.cost == 5.0);

  one.demand = {0, 2};
  CHECK(solve_cvrp(one, iteration_params(1, 10)).status == CvrpStatus::kInfeasible);

  one.demand = {0, 1};
  CvrpParams no_stop;
  no_stop.max_iterations_without_improvement = 0;
  CHECK_THROWS_AS(solve_cvrp(one, no_stop), std::invalid_argument);
  one.distance_fn = [](int i, int j) { return i < j ? 1.0 : 2.0; };
  CHECK_THROWS_AS(solve_cvrp(one, iteration_params(1, 10)), std::invalid_argument);
  one.demand = {0};
  CHECK_THROWS_AS(solve_cvrp(one, iteration_params(1, 10)), std::invalid_argument);
}

TEST_CASE("cvrp: validate_solution reports each violation", "[cvrp]") {
  CvrpProblem problem;
  problem.num_customers = 3;
  problem.capacity = 5;
  problem.demand = {0, 3, 3, 2};
  problem.distance_fn = [](int i, int j) { return i == j ? 0.0 : 1.0; };
  CHECK(validate_solution(problem, {{{1, 3}, {2}}, 5.0}).empty());
  CHECK(validate_solution(problem, {{{1, 2}, {3}}, 5.0}).size() == 1);      // capacity
  CHECK(validate_solution(problem, {{{1, 3}}, 3.0}).size() == 1);           // 2 missing
  CHECK(validate_solution(problem, {{{1, 3}, {2, 2}}, 5.0}).size() == 2);   // twice, capacity
  CHECK(validate_solution(problem, {{{1, 3}, {2}}, 4.0}).size() == 1);      // cost
  CHECK(validate_solution(problem, {{{1, 3}, {2}, {}}, 5.0}).size() == 1);  // empty route
  CHECK(validate_solution(problem, {{{1, 3}, {2, 7}}, 5.0}).size() == 1);   // bad id
}

TEST_CASE("cvrp: a well-formed .vrp is read with rounded Euclidean distances", "[cvrp][io]") {
  const auto instance = parse_cvrplib_instance(kSmallVrp, "small.vrp");
  const CvrpProblem& p = instance.problem;
  CHECK(instance.name == "small");
  CHECK(p.num_customers == 3);
  CHECK(p.capacity == 10);
  CHECK(p.demand == std::vector<int>{0, 5, 5, 4});
  CHECK(p.distance(0, 1) == 5.0);  // 3-4-5
  CHECK(p.distance(1, 2) == 7.0);  // sqrt(9 + 36) = 6.71 -> 7
  CHECK(p.distance(0, 3) == 1.0);  // sqrt(2) = 1.41 -> 1
  CHECK(p.coordinates[2] == Vec2{0, 10});
  const CvrpResult result = solve_cvrp(p, iteration_params(1, 50));
  CHECK(validate_solution(p, result.solution).empty());
}

TEST_CASE("cvrp: malformed .vrp inputs name file, line and key", "[cvrp][io]") {
  const std::string good = kSmallVrp;
  struct Case {
    std::string text;
    int line;
    std::string key;
  };
  const std::vector<Case> cases = {
      {replace_line(good, 5, "EDGE_WEIGHT_TYPE : GEO"), 5, "EDGE_WEIGHT_TYPE"},
      {replace_line(good, 3, "TYPE : VRPTW"), 3, "TYPE"},
      {replace_line(good, 4, "DIMENSION : four"), 4, "DIMENSION"},
      {replace_line(good, 6, "CAPACITY : -3"), 6, "CAPACITY"},
      {replace_line(good, 9, "2 3 x"), 9, "NODE_COORD_SECTION"},
      {replace_line(good, 9, "2 3"), 9, "NODE_COORD_SECTION"},
      {replace_line(good, 10, "2 0 10"), 10, "NODE_COORD_SECTION"},          // node 2 twice
      {replace_line(good, 11, "DEMAND_SECTION"), 11, "NODE_COORD_SECTION"},  // 3 of 4 entries
      {replace_line(good, 15, "3 11"), 15, "DEMAND_SECTION"},                // above the capacity
      {replace_line(good, 15, "9 1"), 15, "DEMAND_SECTION"},                 // no node 9
      {replace_line(good, 18, " 2"), 18, "DEPOT_SECTION"},
      {replace_line(good, 19, ""), 20, "DEPOT_SECTION"},  // EOF read as a depot id
      {replace_line(good, 2, "VEHICLES : 3"), 2, "VEHICLES"},
      {replace_line(good, 2, "FOO : 3"), 2, "FOO"},
      {replace_line(good, 20, "DIMENSION : 9\nEOF"), 20, "DIMENSION"},  // repeated
      {replace_line(good, 2, "garbage"), 2, "garbage"},
      {replace_line(good, 6, ""), 20, "CAPACITY"},  // missing
      {good.substr(0, good.find("DEMAND_SECTION")), 11, "DEMAND_SECTION"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const InputError error = vrp_error(c.text);
    INFO(error.what());
    CHECK(error.where().file == "bad.vrp");
    CHECK(error.where().line == c.line);
    CHECK(error.where().key == c.key);
  }
  // Demands listed before CAPACITY are checked once it is known.
  std::string late = replace_line(good, 6, "");
  late = replace_line(late, 15, "3 11");
  late = replace_line(late, 20, "CAPACITY : 10\nEOF");
  const InputError error = vrp_error(late);
  CHECK(error.where().line == 15);
  CHECK(error.where().key == "DEMAND_SECTION");
}

TEST_CASE("cvrp: .sol files are read, malformed ones raise InputError", "[cvrp][io]") {
  const auto sol = parse_cvrplib_solution("Route #1: 1 3\nRoute #2: 2\nCost 42\n", "a.sol");
  CHECK(sol.routes == std::vector<std::vector<int>>{{1, 3}, {2}});
  CHECK(sol.cost == 42.0);
  const auto line_of = [](const std::string& text) {
    try {
      parse_cvrplib_solution(text, "a.sol");
    } catch (const InputError& e) {
      return e.where().line;
    }
    return -1;
  };
  CHECK(line_of("Route #1: 1 x\nCost 3\n") == 1);
  CHECK(line_of("Route #1: 1\nRoute #2:\nCost 3\n") == 2);
  CHECK(line_of("Route #1: 1\nCost three\n") == 2);
  CHECK(line_of("Route #1: 1\nHello\n") == 2);
  CHECK(line_of("Route #1: 1\n") == 1);  // no Cost line
  CHECK_THROWS_AS(read_cvrplib_instance("/nonexistent/x.vrp"), InputError);
}
