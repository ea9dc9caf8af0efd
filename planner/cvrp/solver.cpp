#include "planner/cvrp/solver.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/cvrp/genetic.hpp"
#include "planner/cvrp/instance.hpp"
#include "planner/cvrp/ruin_recreate.hpp"

namespace relayfleet::cvrp {
namespace {

void check_params(const CvrpParams& params) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("cvrp params: " + what);
  };
  require(params.max_iterations > 0 || params.max_iterations_without_improvement > 0 ||
              params.time_limit_seconds > 0.0,
          "set at least one of max_iterations, max_iterations_without_improvement, "
          "time_limit_seconds");
  require(params.max_iterations >= 0 && params.max_iterations_without_improvement >= 0 &&
              params.time_limit_seconds >= 0.0 && params.restart_after >= 0,
          "limits must be >= 0");
  require(params.granular_size >= 1, "granular_size must be >= 1");
  require(params.population_size >= 1 && params.generation_size >= 1,
          "population_size and generation_size must be >= 1");
  require(params.elite_count >= 0 && params.close_count >= 1,
          "elite_count must be >= 0 and close_count >= 1");
  require(params.initial_population_factor >= 1, "initial_population_factor must be >= 1");
  require(params.target_feasible >= 0.0 && params.target_feasible <= 1.0,
          "target_feasible must be in [0, 1]");
  require(params.penalty_increase >= 1.0 && params.penalty_decrease > 0.0 &&
              params.penalty_decrease <= 1.0,
          "penalty_increase must be >= 1 and penalty_decrease in (0, 1]");
  require(params.repair_probability >= 0.0 && params.repair_probability <= 1.0,
          "repair_probability must be in [0, 1]");
  require(params.split_load_factor >= 1.0, "split_load_factor must be >= 1");
  require(params.ruin_recreate_threshold >= 0, "ruin_recreate_threshold must be >= 0");
  require(params.large_neighbours >= 1 && params.large_granular >= 1 &&
              params.ruin_customers >= 1.0 && params.ruin_string_length >= 1 &&
              params.anneal_iterations_per_customer >= 1,
          "large_neighbours, large_granular, ruin_customers, ruin_string_length and "
          "anneal_iterations_per_customer must be >= 1");
  require(params.blink_rate >= 0.0 && params.blink_rate < 1.0, "blink_rate must be in [0, 1)");
  require(params.temperature_start >= 0.0 && params.temperature_end >= 0.0,
          "temperature_start and temperature_end must be >= 0");
}

// The result of a search that ended with `routes`: the cost recomputed from the problem's own
// distances, in route order, so it is exactly what validate_solution and any caller compute.
CvrpResult finish(const CvrpProblem& problem, std::vector<std::vector<int>> routes,
                  long long iterations, bool timed_out,
                  std::chrono::steady_clock::time_point start) {
  CvrpResult result;
  result.solution.routes = std::move(routes);
  result.iterations = iterations;
  if (timed_out) result.status = CvrpStatus::kTimeLimit;
  result.solution.cost = solution_cost(problem, result.solution);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Large instances: no (n + 1)^2 matrix, so the demands are checked here.
CvrpResult solve_large(const CvrpProblem& problem, const CvrpParams& params,
                       std::chrono::steady_clock::time_point start) {
  check_problem_sizes(problem);
  for (int c = 1; c <= problem.num_customers; ++c) {
    if (problem.demand[c] > problem.capacity) {
      CvrpResult result;
      result.status = CvrpStatus::kInfeasible;
      return result;
    }
  }
  RuinRecreateOutcome outcome = solve_ruin_recreate(problem, params, start);
  return finish(problem, std::move(outcome.routes), outcome.iterations, outcome.timed_out, start);
}

}  // namespace

bool use_ruin_recreate(const CvrpProblem& problem, const CvrpParams& params) {
  return params.ruin_recreate_threshold > 0 &&
         problem.num_customers > params.ruin_recreate_threshold && !problem.coordinates.empty();
}

CvrpResult solve_cvrp(const CvrpProblem& problem, const CvrpParams& params) {
  const auto start = std::chrono::steady_clock::now();
  check_params(params);
  if (use_ruin_recreate(problem, params)) return solve_large(problem, params, start);
  const Instance instance = build_instance(problem, params.granular_size);
  if (instance.max_demand > instance.capacity) {
    CvrpResult result;
    result.status = CvrpStatus::kInfeasible;
    return result;
  }
  if (instance.n < 2) {
    std::vector<std::vector<int>> routes;
    if (instance.n == 1) routes.push_back({1});
    return finish(problem, std::move(routes), 0, false, start);
  }
  const GeneticOutcome outcome = run_genetic(instance, params, start);
  return finish(problem, outcome.best.routes, outcome.iterations, outcome.timed_out, start);
}

}  // namespace relayfleet::cvrp
