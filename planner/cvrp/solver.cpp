#include "planner/cvrp/solver.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/cvrp/decompose.hpp"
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
  require(params.decomposition_threshold >= 0 && params.region_size >= 2 &&
              params.region_iterations >= 1 && params.decomposition_stale_rounds >= 1,
          "decomposition_threshold must be >= 0, region_size >= 2, region_iterations and "
          "decomposition_stale_rounds >= 1");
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
                  long long iterations, int restarts, bool timed_out,
                  std::chrono::steady_clock::time_point start) {
  CvrpResult result;
  result.solution.routes = std::move(routes);
  result.iterations = iterations;
  result.restarts = restarts;
  if (timed_out) result.status = CvrpStatus::kTimeLimit;
  result.solution.cost = solution_cost(problem, result.solution);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Above this many customers the whole-instance start is skipped: its (n + 1)^2 matrix would be
// over 70 MB and a generation takes seconds.
constexpr int kGlobalStartLimit = 3000;

// Large instances: no (n + 1)^2 matrix; ruin and recreate, or a sweep start improved region by
// region.
CvrpResult solve_large(const CvrpProblem& problem, const CvrpParams& params,
                       std::chrono::steady_clock::time_point start) {
  check_problem_sizes(problem);
  CvrpResult result;
  for (int c = 1; c <= problem.num_customers; ++c) {
    if (problem.demand[c] > problem.capacity) {
      result.status = CvrpStatus::kInfeasible;
      return result;
    }
  }
  if (params.large_method == LargeMethod::kRuinRecreate) {
    RuinRecreateOutcome outcome = solve_ruin_recreate(problem, params, start);
    return finish(problem, std::move(outcome.routes), outcome.iterations, 0, outcome.timed_out,
                  start);
  }
  Routes initial;
  long long global_iterations = 0;
  if (params.time_limit_seconds > 0.0 && params.global_share > 0.0 &&
      problem.num_customers <= kGlobalStartLimit) {
    // The whole-instance search for a share of the time gives the regions a better start.
    CvrpParams global = params;
    global.time_limit_seconds = params.global_share * params.time_limit_seconds;
    global.on_progress = nullptr;
    const Instance instance = build_instance(problem, params.granular_size);
    const GeneticOutcome outcome = run_genetic(instance, global, start);
    initial = outcome.best.routes;
    global_iterations = outcome.iterations;
  } else {
    initial = sweep_routes(problem);
  }
  DecompositionOutcome outcome = solve_by_regions(problem, std::move(initial), params, start);
  return finish(problem, std::move(outcome.routes), outcome.iterations + global_iterations,
                outcome.rounds, outcome.timed_out, start);
}

}  // namespace

CvrpResult solve_cvrp(const CvrpProblem& problem, const CvrpParams& params) {
  const auto start = std::chrono::steady_clock::now();
  check_params(params);
  if (use_decomposition(problem, params)) return solve_large(problem, params, start);
  const Instance instance = build_instance(problem, params.granular_size);
  if (instance.max_demand > instance.capacity) {
    CvrpResult result;
    result.status = CvrpStatus::kInfeasible;
    return result;
  }
  if (instance.n < 2) {
    return finish(problem, instance.n == 1 ? Routes{{1}} : Routes{}, 0, 0, false, start);
  }
  const GeneticOutcome outcome = run_genetic(instance, params, start);
  return finish(problem, outcome.best.routes, outcome.iterations, outcome.restarts,
                outcome.timed_out, start);
}

}  // namespace relayfleet::cvrp
