#include "planner/cvrp/genetic.hpp"

#include <algorithm>
#include <numeric>

#include "planner/cvrp/construction.hpp"
#include "planner/cvrp/local_search.hpp"
#include "planner/cvrp/population.hpp"

namespace relayfleet::cvrp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kRepairFactor = 10.0;  // repair runs the local search at 10x the penalty (HGS)
constexpr double kImprovement = 1e-6;   // m; a smaller gain is not a new overall best

Individual build_savings(const Instance& instance) {
  Individual individual;
  individual.routes = build_savings_routes(instance);
  for (const auto& route : individual.routes) {
    individual.giant_tour.insert(individual.giant_tour.end(), route.begin(), route.end());
  }
  evaluate(instance, 0.0, &individual);
  return individual;
}

// The distance a good solution spends per unit of demand delivered: about what one unit of
// excess load saves, so offspring start near the wanted mix of feasible and infeasible. (HGS
// starts from max distance / max demand, often ten times higher, and spends hundreds of
// iterations lowering it, which matters on large instances under a time limit.)
double initial_penalty(const Instance& instance, const Individual& savings) {
  return savings.distance / static_cast<double>(std::max(1LL, instance.total_demand));
}

class Search {
 public:
  Search(const Instance& instance, const CvrpParams& params, Clock::time_point start)
      : instance_(instance),
        params_(params),
        start_(start),
        rng_(params.seed),
        savings_(build_savings(instance)),
        local_search_(instance, params),
        population_(params, initial_penalty(instance, savings_)) {}

  GeneticOutcome run();

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool out_of_time() const {
    return params_.time_limit_seconds > 0.0 && elapsed() >= params_.time_limit_seconds;
  }
  bool should_stop() const;
  void build_initial_population();
  bool educate(Individual* individual);
  void iterate();
  void record_best(const Individual& individual);
  void report() const;

  const Instance& instance_;
  const CvrpParams& params_;
  Clock::time_point start_;
  Rng rng_;
  Individual savings_;  // Clarke-Wright start, evaluated without penalty (it is feasible)
  LocalSearch local_search_;
  Population population_;
  GeneticOutcome outcome_;
  long long stale_ = 0;          // iterations since the overall best improved
  long long stale_restart_ = 0;  // iterations since this restart's best improved
  Individual offspring_;
};

bool Search::should_stop() const {
  if (params_.max_iterations > 0 && outcome_.iterations >= params_.max_iterations) return true;
  if (params_.max_iterations_without_improvement > 0 &&
      stale_ >= params_.max_iterations_without_improvement) {
    return true;
  }
  return out_of_time();
}

void Search::record_best(const Individual& individual) {
  if (!individual.feasible()) return;
  if (outcome_.found && individual.distance >= outcome_.best.distance - kImprovement) return;
  outcome_.found = true;
  outcome_.best = individual;
  stale_ = 0;
  report();
}

void Search::report() const {
  if (!params_.on_progress) return;
  CvrpProgress progress;
  progress.iteration = outcome_.iterations;
  progress.iterations_without_improvement = stale_;
  progress.best_cost = outcome_.found ? outcome_.best.distance : 0.0;
  progress.elapsed_seconds = elapsed();
  params_.on_progress(progress);
}

// Local search, insertion, and (sometimes) a repair of an infeasible result. True when the
// restart's best feasible cost improved.
bool Search::educate(Individual* individual) {
  const double penalty = population_.penalty();
  local_search_.run(individual, penalty, penalty, rng_);
  bool improved = population_.add(*individual, true);
  record_best(*individual);
  if (!individual->feasible() && rng_.unit() < params_.repair_probability) {
    local_search_.run(individual, kRepairFactor * penalty, penalty, rng_);
    if (individual->feasible()) {
      improved = population_.add(*individual, false) || improved;
      record_best(*individual);
    }
  }
  return improved;
}

void Search::build_initial_population() {
  // One savings solution gives a good feasible start; the rest are random giant tours (HGS).
  // It is the first best, so that a time limit reached during its education (the penalised
  // local search may leave it infeasible) still returns a feasible solution.
  record_best(savings_);
  Individual individual = savings_;
  educate(&individual);
  const int count = params_.initial_population_factor * params_.population_size;
  std::vector<int> tour(instance_.n);
  for (int k = 1; k < count && !out_of_time(); ++k) {
    std::iota(tour.begin(), tour.end(), 1);
    rng_.shuffle(tour);
    individual.giant_tour = tour;
    split(instance_, population_.penalty(), params_.split_load_factor, &individual);
    educate(&individual);
  }
}

void Search::iterate() {
  ++outcome_.iterations;
  const Individual& a = population_.select_parent(rng_);
  const Individual& b = population_.select_parent(rng_);
  ordered_crossover(a.giant_tour, b.giant_tour, rng_, &offspring_.giant_tour);
  split(instance_, population_.penalty(), params_.split_load_factor, &offspring_);
  ++stale_;
  const bool improved = educate(&offspring_);
  stale_restart_ = improved ? 0 : stale_restart_ + 1;
  if (params_.progress_interval > 0 && outcome_.iterations % params_.progress_interval == 0) {
    report();
  }
  if (params_.restart_after > 0 && stale_restart_ >= params_.restart_after && !should_stop()) {
    population_.clear();
    stale_restart_ = 0;
    build_initial_population();
  }
}

GeneticOutcome Search::run() {
  build_initial_population();
  while (!should_stop()) iterate();
  outcome_.timed_out =
      out_of_time() &&
      !(params_.max_iterations > 0 && outcome_.iterations >= params_.max_iterations) &&
      !(params_.max_iterations_without_improvement > 0 &&
        stale_ >= params_.max_iterations_without_improvement);
  return outcome_;
}

}  // namespace

void ordered_crossover(const std::vector<int>& a, const std::vector<int>& b, Rng& rng,
                       std::vector<int>* child) {
  const int n = static_cast<int>(a.size());
  child->assign(n, 0);
  std::vector<char> used(n + 1, 0);
  const int start = rng.below(n);
  int end = rng.below(n);
  while (end == start) end = rng.below(n);
  for (int i = start;; i = (i + 1) % n) {
    (*child)[i] = a[i];
    used[a[i]] = 1;
    if (i == end) break;
  }
  int write = (end + 1) % n;
  for (int k = 1; k <= n; ++k) {
    const int c = b[(end + k) % n];
    if (used[c]) continue;
    (*child)[write] = c;
    write = (write + 1) % n;
  }
}

GeneticOutcome run_genetic(const Instance& instance, const CvrpParams& params,
                           Clock::time_point start) {
  Search search(instance, params, start);
  return search.run();
}

}  // namespace relayfleet::cvrp
