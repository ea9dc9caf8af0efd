#pragma once
// The CVRP route solver (docs/design.md §4, CVRP baseline): a hybrid genetic search in the style of
// Vidal's HGS-CVRP — giant-tour chromosomes decoded by Split, ordered crossover, granular local
// search (relocate, swap, 2-opt, 2-opt*, Or-opt) with SWAP*, penalised capacity infeasibility
// with an adaptive penalty, and a population managed for cost and diversity, with restarts.
// Large instances with coordinates take a ruin-and-recreate search instead (ruin_recreate.hpp,
// docs/cvrp.md "Large instances").

#include <cstdint>
#include <functional>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::cvrp {

/// A snapshot of the search, handed to CvrpParams::on_progress by whichever search runs (the
/// genetic search, or ruin and recreate when use_ruin_recreate holds).
struct CvrpProgress {
  long long iteration = 0;  // iterations done, in the unit max_iterations counts for this search
  // Iterations in a row that have not improved the best feasible cost: what
  // max_iterations_without_improvement is compared with (ruin and recreate counts them only
  // once its temperature has reached its end value).
  long long iterations_without_improvement = 0;
  double best_cost = 0.0;        // best feasible cost so far (m), 0 if none yet
  double elapsed_seconds = 0.0;  // wall clock since the start of solve_cvrp (s)
};

/// Search settings. Defaults follow HGS-CVRP's published ones except where noted. With a time
/// limit of 0 the result depends only on the problem and these values (bit-identical runs).
struct CvrpParams {
  std::uint64_t seed = 1;  // seeds the one std::mt19937_64 the search draws from

  // Stopping: the search ends at the first criterion reached; at least one must be set.
  long long max_iterations = 0;  // iterations of the search that runs, in total; 0 = no limit
  // In a row without improving the overall best (ruin and recreate: counted only once its
  // temperature has reached its end value, see below); 0 = no limit.
  long long max_iterations_without_improvement = 20000;
  double time_limit_seconds = 0.0;  // wall clock (s), 0 = no limit; makes results speed-dependent

  // The genetic search, from here to split_load_factor (ruin and recreate has its own below).
  // Restart: after this many iterations without improving the current population's best, the
  // population is rebuilt from scratch (the overall best is kept). 0 = never restart. Only
  // useful when a stopping criterion larger than it is set.
  long long restart_after = 20000;

  // Granular neighbourhood: moves only join a customer to one of its `granular_size` nearest
  // customers (made symmetric), which keeps a local-search pass near O(n * granular_size).
  int granular_size = 20;
  bool use_swap_star = true;  // SWAP* between neighbouring routes (overlapping polar sectors)
  bool use_or_opt3 = true;    // also relocate chains of three customers (both orientations)

  // Population (HGS: mu, lambda, nbElite, nbClose). Smaller than HGS's 25 / 40 / 4 x mu:
  // planning budgets here are seconds, and on CVRPLIB X instances (n = 100..1000, 10-60 s) a
  // smaller population converged to better solutions (n = 1000, 60 s: gap 2.6% vs 3.0%);
  // restarts supply diversity on long runs.
  int population_size = 15;  // mu: individuals kept per subpopulation after survivor selection
  int generation_size = 25;  // lambda: offspring added before survivors are selected again
  int elite_count = 4;       // best individuals protected from the diversity term of fitness
  int close_count = 5;       // neighbours averaged for an individual's diversity contribution
  int initial_population_factor = 2;  // the initial population: factor * mu individuals

  // Penalty management: the capacity penalty adapts to reach this share of feasible offspring.
  double target_feasible = 0.2;       // wanted share of capacity-feasible local-search outputs
  int penalty_update_interval = 100;  // local-search outputs between penalty updates
  double penalty_increase = 1.2;      // factor when too few offspring are feasible
  double penalty_decrease = 0.85;     // factor when too many are
  double repair_probability = 0.5;    // chance an infeasible offspring is repaired (10x penalty)

  // Split decodes routes up to this multiple of the capacity (excess is penalised, not barred).
  double split_load_factor = 1.5;

  // Large instances: with more than `ruin_recreate_threshold` customers and known coordinates
  // (0 = never), solve_cvrp runs the ruin-and-recreate search below instead of the genetic
  // search above (use_ruin_recreate).
  int ruin_recreate_threshold = 600;

  // Ruin and recreate (planner/cvrp/ruin_recreate.hpp). One iteration = one ruin, recreate,
  // local search on the touched customers and acceptance test; max_iterations counts these.
  // The temperature falls geometrically from `temperature_start` to `temperature_end` (both
  // times the start's mean edge length) over the time limit, or over max_iterations, or without
  // either over `anneal_iterations_per_customer` * n iterations, and then stays at the end value
  // until max_iterations_without_improvement iterations in a row, counted from then on, have not
  // improved the best (so that criterion only acts without a time limit and max_iterations).
  int large_neighbours = 30;       // neighbour list length: ruin, recreate, savings start
  int large_granular = 20;         // neighbours each local-search move is tried with
  double ruin_customers = 10.0;    // customers removed per iteration, on average (SISR's c)
  int ruin_string_length = 10;     // longest string removed from one route (SISR's L_max)
  double blink_rate = 0.01;        // chance each insertion place is skipped (SISR's beta)
  double temperature_start = 1.0;  // times the start's mean edge length (m)
  double temperature_end = 0.01;   // times the start's mean edge length (m)
  // The schedule's length without a time limit or max_iterations, per customer.
  long long anneal_iterations_per_customer = 20;

  // Progress reporting (never printed by the solver). Must not throw. The genetic search calls it
  // on every improvement of the best feasible solution and every `progress_interval` iterations;
  // ruin and recreate every 0.25 s of wall clock and once at the end.
  std::function<void(const CvrpProgress&)> on_progress;
  long long progress_interval = 1000;
};

/// Why the search ended.
enum class CvrpStatus {
  kOk,          // stopped by an iteration criterion, or nothing to search (under 2 customers)
  kTimeLimit,   // stopped by the time limit; the best solution found is returned
  kInfeasible,  // a customer's demand exceeds the capacity; no solution
};

struct CvrpResult {
  CvrpStatus status = CvrpStatus::kOk;
  CvrpSolution solution;  // best feasible solution found (empty when infeasible)
  // Iterations of the search that ran, in the unit max_iterations counts: ruin-and-recreate
  // iterations when use_ruin_recreate(problem, params), else genetic iterations; 0 when no
  // search ran (infeasible, or under 2 customers).
  long long iterations = 0;
  double seconds = 0.0;  // wall clock (s); informative only
};

/// True when solve_cvrp runs the ruin-and-recreate search on this problem rather than the
/// genetic search: more than params.ruin_recreate_threshold (> 0) customers, with coordinates.
bool use_ruin_recreate(const CvrpProblem& problem, const CvrpParams& params);

/// Solves the closed CVRP with an unlimited fleet. Throws std::invalid_argument on a malformed
/// problem (sizes, negative or non-finite or asymmetric distances, negative demand, capacity
/// <= 0) or parameters (no stopping criterion, sizes < 1).
CvrpResult solve_cvrp(const CvrpProblem& problem, const CvrpParams& params);

}  // namespace relayfleet::cvrp
