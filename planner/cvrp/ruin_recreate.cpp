#include "planner/cvrp/ruin_recreate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "planner/cvrp/large_start.hpp"
#include "planner/cvrp/local_moves.hpp"
#include "planner/cvrp/random.hpp"
#include "planner/cvrp/route_set.hpp"

namespace relayfleet::cvrp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kImprovement = 1e-6;      // m; a smaller gain does not count as improving
constexpr double kProgressSeconds = 0.25;  // s between on_progress calls
constexpr int kRouteLengthRefresh = 1000;  // iterations between average route length updates

// One iteration's ruin and recreate, with its scratch space kept between iterations.
class RuinRecreate {
 public:
  RuinRecreate(const CvrpParams& params, const std::vector<std::vector<int>>& neighbours)
      : params_(params), neighbours_(neighbours) {}

  // Removes strings of customers around `seed`, then reinserts them; every customer touched is
  // activated in `moves`.
  void apply(RouteSet& s, int seed, double average_route, Rng& rng, LocalMoves& moves) {
    removed_.clear();
    around_.clear();
    ruin(s, seed, average_route, rng);
    order(s, rng);
    for (int c : removed_) insert(s, c, rng);
    for (int c : removed_) moves.activate(c);
    for (int c : around_) {
      if (s.route_of(c) >= 0) moves.activate(c);
    }
    for (int c : removed_) {
      moves.activate(s.prev(c));
      moves.activate(s.next(c));
    }
  }

 private:
  // SISR's string removal: about `ruin_customers` customers in strings of at most
  // `ruin_string_length`, one string per route, from the routes of the seed's nearest customers.
  void ruin(RouteSet& s, int seed, double average_route, Rng& rng) {
    if (static_cast<int>(ruined_.size()) < s.route_count()) ruined_.resize(s.route_count(), 0);
    ++stamp_;
    const double max_string = std::min<double>(params_.ruin_string_length, average_route);
    const double max_strings = 4.0 * params_.ruin_customers / (1.0 + max_string) - 1.0;
    const int strings = 1 + static_cast<int>(rng.unit() * std::max(1.0, max_strings));
    int done = 0;
    const std::vector<int>& near = neighbours_[seed];
    for (int k = -1; k < static_cast<int>(near.size()) && done < strings; ++k) {
      const int c = k < 0 ? seed : near[k];
      const int r = s.route_of(c);
      if (r < 0 || ruined_[r] == stamp_) continue;
      ruined_[r] = stamp_;
      ++done;
      std::vector<int> route = s.route(r);
      const int size = static_cast<int>(route.size());
      const int most = std::max(1, std::min(size, static_cast<int>(max_string)));
      const int length = 1 + static_cast<int>(rng.unit() * most);
      const int pos = s.pos_of(c);
      const int lo = std::max(0, pos - length + 1), hi = std::min(pos, size - length);
      const int first = lo + rng.below(hi - lo + 1);
      if (first > 0) around_.push_back(route[first - 1]);
      if (first + length < size) around_.push_back(route[first + length]);
      removed_.insert(removed_.end(), route.begin() + first, route.begin() + first + length);
      route.erase(route.begin() + first, route.begin() + first + length);
      s.set_route(r, std::move(route));
    }
  }

  // SISR's insertion orders: random (weight 4), largest demand first (4), farthest from the
  // depot first (2), nearest first (1).
  void order(const RouteSet& s, Rng& rng) {
    rng.shuffle(removed_);
    const int pick = rng.below(11);
    if (pick < 4) return;
    const auto key = [&](int c) {
      return pick < 8 ? -static_cast<double>(s.demand(c)) : (pick < 10 ? -1.0 : 1.0) * s.d(0, c);
    };
    std::stable_sort(removed_.begin(), removed_.end(),
                     [&](int a, int b) { return key(a) < key(b); });
  }

  // The cheapest feasible place next to one of c's neighbours (each place skipped with the blink
  // probability), or a new route when that is cheaper or there is none.
  void insert(RouteSet& s, int c, Rng& rng) {
    double best = s.d(0, c) + s.d(c, 0);
    int best_route = -1, best_at = 0;
    const int q = s.demand(c);
    for (int w : neighbours_[c]) {
      const int r = s.route_of(w);
      if (r < 0 || s.load(r) + q > s.capacity()) continue;
      const int pw = s.prev(w), nw = s.next(w);
      for (int side = 0; side < 2; ++side) {
        if (rng.unit() < params_.blink_rate) continue;
        const int a = side == 0 ? pw : w, b = side == 0 ? w : nw;
        const double delta = s.d(a, c) + s.d(c, b) - s.d(a, b);
        if (delta < best) {
          best = delta;
          best_route = r;
          best_at = s.pos_of(w) + side;
        }
      }
    }
    if (best_route < 0) {
      s.set_route(s.empty_route(), {c});
      return;
    }
    std::vector<int> route = s.route(best_route);
    route.insert(route.begin() + best_at, c);
    s.set_route(best_route, std::move(route));
  }

  const CvrpParams& params_;
  const std::vector<std::vector<int>>& neighbours_;
  std::vector<int> removed_, around_;
  std::vector<int> ruined_;  // per route: stamp_ when ruined in this iteration
  int stamp_ = 0;
};

double average_route_length(const RouteSet& s) {
  int used = 0, customers = 0;
  for (int r = 0; r < s.route_count(); ++r) {
    if (!s.route(r).empty()) {
      ++used;
      customers += static_cast<int>(s.route(r).size());
    }
  }
  return used == 0 ? 1.0 : static_cast<double>(customers) / used;
}

// The annealing schedule: the share of the budget spent, and the temperature at a share.
struct Schedule {
  double t_start = 0.0, t_end = 0.0;  // m
  long long horizon = 1;              // iterations, without a time limit or with max_iterations
  bool timed = false, counted = false;
  double time_limit = 0.0;  // s

  Schedule(const CvrpParams& params, int n, double mean_edge)
      : t_start(params.temperature_start * mean_edge),
        t_end(std::min(t_start, params.temperature_end * mean_edge)),
        horizon(params.max_iterations > 0
                    ? params.max_iterations
                    : std::max<long long>(1, params.anneal_iterations_per_customer * n)),
        timed(params.time_limit_seconds > 0.0),
        counted(!timed || params.max_iterations > 0),
        time_limit(params.time_limit_seconds) {}

  double fraction(long long iteration, double elapsed) const {
    const double by_time = timed ? elapsed / time_limit : 0.0;
    return counted ? std::max(by_time, static_cast<double>(iteration) / static_cast<double>(horizon)) : by_time;
  }
  double temperature(double fraction) const {
    return t_start > 0.0 ? t_start * std::pow(t_end / t_start, std::min(1.0, fraction)) : 0.0;
  }
};

void report(const CvrpParams& params, long long iterations, long long stale, double best,
            double elapsed) {
  CvrpProgress progress;
  progress.iteration = iterations;
  progress.iterations_without_improvement = stale;
  progress.best_cost = best;
  progress.elapsed_seconds = elapsed;
  params.on_progress(progress);
}

}  // namespace

RuinRecreateOutcome solve_ruin_recreate(const CvrpProblem& problem, const CvrpParams& params,
                                        Clock::time_point start) {
  RuinRecreateOutcome outcome;
  const int n = problem.num_customers;
  const bool timed = params.time_limit_seconds > 0.0;
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(params.time_limit_seconds));
  // The start: savings on the neighbour lists, then the local search on every customer.
  const std::vector<std::vector<int>> neighbours =
      nearest_customers(problem, params.large_neighbours);
  RouteSet s(problem, savings_routes(problem, neighbours));
  std::vector<std::vector<double>> distances(n + 1);
  for (int c = 1; c <= n; ++c) {
    for (int o : neighbours[c]) distances[c].push_back(problem.distance(c, o));
  }
  LocalMoves moves(neighbours, distances, params.large_granular);
  for (int c = 1; c <= n; ++c) moves.activate(c);
  moves.run(s, timed, deadline);
  s.commit();
  s.save_best();

  Rng rng(params.seed);
  RuinRecreate step(params, neighbours);
  const Schedule schedule(params, n, s.cost() / std::max(1.0, n + average_route_length(s)));
  double current = s.cost();
  double average_route = average_route_length(s);
  long long stale = 0;  // iterations without improvement since the schedule ended
  Clock::time_point last_progress = start;
  for (long long it = 0;; ++it) {
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (timed && now >= deadline) {
      outcome.timed_out = true;
      break;
    }
    if (params.max_iterations > 0 && it >= params.max_iterations) break;
    const double fraction = schedule.fraction(it, elapsed);
    // Iterations without improvement only end the search once the temperature is at its end
    // value: while it is high the current solution is meant to wander above the best.
    if (params.max_iterations_without_improvement > 0 && fraction >= 1.0 &&
        stale >= params.max_iterations_without_improvement) {
      break;
    }
    const double temperature = schedule.temperature(fraction);
    if (it % kRouteLengthRefresh == 0) average_route = average_route_length(s);
    step.apply(s, 1 + rng.below(n), average_route, rng, moves);
    moves.run(s, timed, deadline);
    const double candidate = s.cost();
    // Accept when the candidate beats the current cost by more than the temperature times an
    // exponential draw: always when it is better, the worse the less likely.
    const double threshold = current - temperature * std::log(1.0 - rng.unit());
    if (fraction >= 1.0) ++stale;
    if (candidate < threshold) {
      s.commit();
      current = candidate;
      if (candidate < s.best_cost() - kImprovement) {
        s.save_best();
        stale = 0;
      }
    } else {
      s.revert();
    }
    outcome.iterations = it + 1;
    if (params.on_progress &&
        std::chrono::duration<double>(now - last_progress).count() >= kProgressSeconds) {
      last_progress = now;
      report(params, outcome.iterations, stale, s.best_cost(), elapsed);
    }
  }
  outcome.routes = s.best_routes();
  if (params.on_progress) {
    report(params, outcome.iterations, stale, s.best_cost(),
           std::chrono::duration<double>(Clock::now() - start).count());
  }
  return outcome;
}

}  // namespace relayfleet::cvrp
