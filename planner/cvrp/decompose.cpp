#include "planner/cvrp/decompose.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "planner/cvrp/genetic.hpp"
#include "planner/cvrp/instance.hpp"

namespace relayfleet::cvrp {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kImprovement = 1e-6;  // m; as in genetic.cpp

double angle_of(const CvrpProblem& problem, Vec2 point) {
  const Vec2 r = point - problem.coordinates[0];
  return std::atan2(r.y, r.x);
}

double routes_cost(const CvrpProblem& problem, const Routes& routes) {
  double cost = 0.0;
  for (const std::vector<int>& route : routes) cost += route_cost(problem, route);
  return cost;
}

bool out_of_time(const CvrpParams& params, Clock::time_point start) {
  return params.time_limit_seconds > 0.0 &&
         std::chrono::duration<double>(Clock::now() - start).count() >= params.time_limit_seconds;
}

}  // namespace

bool use_decomposition(const CvrpProblem& problem, const CvrpParams& params) {
  return params.decomposition_threshold > 0 &&
         problem.num_customers > params.decomposition_threshold && !problem.coordinates.empty();
}

Routes sweep_routes(const CvrpProblem& problem) {
  const int n = problem.num_customers;
  std::vector<std::pair<double, int>> order;
  order.reserve(n);
  for (int c = 1; c <= n; ++c) order.emplace_back(angle_of(problem, problem.coordinates[c]), c);
  std::sort(order.begin(), order.end());
  // best[j]: cheapest routing of the first j customers of the order; from[j]: its last start.
  std::vector<double> best(n + 1, 1e300);
  std::vector<int> from(n + 1, 0);
  best[0] = 0.0;
  for (int i = 0; i < n; ++i) {
    long long load = 0;
    double length = 0.0;
    for (int j = i; j < n; ++j) {
      const int c = order[j].second;
      load += problem.demand[c];
      if (load > problem.capacity) break;
      length += problem.distance(j == i ? 0 : order[j - 1].second, c);
      const double cost = best[i] + length + problem.distance(c, 0);
      if (cost < best[j + 1]) {
        best[j + 1] = cost;
        from[j + 1] = i;
      }
    }
  }
  Routes routes;
  for (int end = n; end > 0; end = from[end]) {
    std::vector<int>& route = routes.emplace_back();
    for (int k = from[end]; k < end; ++k) route.push_back(order[k].second);
  }
  std::reverse(routes.begin(), routes.end());
  return routes;
}

std::vector<std::vector<int>> group_routes(const CvrpProblem& problem, const Routes& routes,
                                           int region_size, int offset) {
  const int count = static_cast<int>(routes.size());
  std::vector<std::pair<double, int>> order;
  for (int r = 0; r < count; ++r) {
    Vec2 sum;
    for (int c : routes[r]) sum = sum + problem.coordinates[c];
    const Vec2 centre =
        (1.0 / static_cast<double>(std::max<std::size_t>(1, routes[r].size()))) * sum;
    order.emplace_back(angle_of(problem, centre), r);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::vector<int>> regions;
  if (count == 0) return regions;
  const int first = ((offset % count) + count) % count;
  int customers = region_size;  // starts "full" so the first route opens a region
  for (int k = 0; k < count; ++k) {
    const int r = order[(first + k) % count].second;
    if (customers >= region_size) {
      regions.emplace_back();
      customers = 0;
    }
    regions.back().push_back(r);
    customers += static_cast<int>(routes[r].size());
  }
  // A small last region joins the one before, so no region is solved on a handful of customers.
  if (regions.size() >= 2 && customers < region_size / 2) {
    std::vector<int> last = std::move(regions.back());
    regions.pop_back();
    regions.back().insert(regions.back().end(), last.begin(), last.end());
  }
  return regions;
}

Routes improve_region(const CvrpProblem& problem, const Routes& region, const CvrpParams& params,
                      Clock::time_point start, long long* iterations) {
  *iterations = 0;
  // ids[k]: the whole problem's id of sub-problem node k (0 = depot).
  std::vector<int> ids = {0};
  for (const std::vector<int>& route : region) ids.insert(ids.end(), route.begin(), route.end());
  const int m = static_cast<int>(ids.size()) - 1;
  if (m < 2) return region;
  CvrpProblem sub;
  sub.num_customers = m;
  sub.capacity = problem.capacity;
  sub.demand.resize(m + 1);
  sub.coordinates.resize(m + 1);
  for (int k = 0; k <= m; ++k) {
    sub.demand[k] = problem.demand[ids[k]];
    sub.coordinates[k] = problem.coordinates[ids[k]];
  }
  sub.distance_fn = [&problem, &ids](int i, int j) { return problem.distance(ids[i], ids[j]); };
  const Instance instance = build_instance(sub, params.granular_size);
  Routes seed;
  int next = 1;
  for (const std::vector<int>& route : region) {
    std::vector<int>& local = seed.emplace_back();
    for (std::size_t k = 0; k < route.size(); ++k) local.push_back(next++);
  }
  const GeneticOutcome outcome = run_genetic(instance, params, start, &seed);
  *iterations = outcome.iterations;
  Routes result;
  for (const std::vector<int>& route : outcome.best.routes) {
    std::vector<int>& global = result.emplace_back();
    for (int c : route) global.push_back(ids[c]);
  }
  // The seed is the search's first best, so this holds; kept as a guard on the merge.
  if (!outcome.found ||
      routes_cost(problem, result) > routes_cost(problem, region) + kImprovement) {
    return region;
  }
  return result;
}

DecompositionOutcome solve_by_regions(const CvrpProblem& problem, Routes initial,
                                      const CvrpParams& params, Clock::time_point start) {
  DecompositionOutcome outcome;
  outcome.routes = std::move(initial);
  double cost = routes_cost(problem, outcome.routes);
  const int n = std::max(1, problem.num_customers);
  int stale = 0;
  CvrpParams region_params = params;
  region_params.on_progress = nullptr;
  region_params.max_iterations = params.region_iterations;
  region_params.max_iterations_without_improvement = 0;
  for (int round = 0;; ++round) {
    if (out_of_time(params, start)) {
      outcome.timed_out = true;
      break;
    }
    if (params.max_iterations > 0 && outcome.iterations >= params.max_iterations) break;
    if (params.time_limit_seconds <= 0.0 && stale >= params.decomposition_stale_rounds) break;
    // Routes per region, then a shift of a third of that per round: borders move each round and
    // come back every three rounds (with other random seeds).
    const int count = static_cast<int>(outcome.routes.size());
    const int per_region = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(params.region_size) * count / n)));
    const int offset = round * std::max(1, (per_region + 2) / 3);
    const std::vector<std::vector<int>> regions =
        group_routes(problem, outcome.routes, params.region_size, offset);
    Routes merged;
    for (std::size_t g = 0; g < regions.size(); ++g) {
      Routes region;
      for (int r : regions[g]) region.push_back(outcome.routes[r]);
      if (out_of_time(params, start) ||
          (params.max_iterations > 0 && outcome.iterations >= params.max_iterations)) {
        merged.insert(merged.end(), region.begin(), region.end());
        continue;
      }
      region_params.seed = params.seed + 7919ULL * static_cast<unsigned long long>(round) +
                           static_cast<unsigned long long>(g) + 1;
      // Under a time limit, a region gets at most an even share of what is left for the rest of
      // this round and one more round, so a round never ends with regions untouched.
      Clock::time_point region_start = start;
      if (params.time_limit_seconds > 0.0) {
        const double left =
            params.time_limit_seconds - std::chrono::duration<double>(Clock::now() - start).count();
        const std::size_t shares = 2 * regions.size() - g;
        region_start = Clock::now();
        region_params.time_limit_seconds = std::max(1e-3, left / static_cast<double>(shares));
      }
      long long spent = 0;
      Routes improved = improve_region(problem, region, region_params, region_start, &spent);
      outcome.iterations += spent;
      merged.insert(merged.end(), improved.begin(), improved.end());
    }
    outcome.routes = std::move(merged);
    ++outcome.rounds;
    const double new_cost = routes_cost(problem, outcome.routes);
    stale = new_cost < cost - kImprovement ? 0 : stale + 1;
    cost = std::min(cost, new_cost);
    if (params.on_progress) {
      CvrpProgress progress;
      progress.iteration = outcome.iterations;
      progress.iterations_without_improvement = stale;
      progress.restarts = outcome.rounds;
      progress.best_cost = cost;
      progress.elapsed_seconds = std::chrono::duration<double>(Clock::now() - start).count();
      params.on_progress(progress);
    }
  }
  return outcome;
}

}  // namespace relayfleet::cvrp
