#include "planner/cvrp/instance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace relayfleet::cvrp {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("cvrp problem: " + what);
}

void check_sizes(const CvrpProblem& problem) {
  const int n = problem.num_customers;
  if (n < 0) fail("num_customers < 0");
  if (problem.capacity <= 0) fail("capacity must be > 0");
  if (problem.demand.size() != static_cast<std::size_t>(n) + 1) {
    fail("demand must have num_customers + 1 entries");
  }
  if (problem.demand[0] != 0) fail("the depot's demand must be 0");
  for (int c = 1; c <= n; ++c) {
    if (problem.demand[c] < 0) fail("demand of customer " + std::to_string(c) + " is negative");
  }
  const std::size_t nodes = static_cast<std::size_t>(n) + 1;
  if (!problem.distance_matrix.empty() && problem.distance_matrix.size() != nodes * nodes) {
    fail("distance_matrix must have (num_customers + 1)^2 entries");
  }
  if (problem.distance_matrix.empty() && !problem.distance_fn) {
    fail("neither a distance_matrix nor a distance_fn is given");
  }
  if (!problem.coordinates.empty() && problem.coordinates.size() != nodes) {
    fail("coordinates must be empty or have num_customers + 1 entries");
  }
}

// Fills the dense matrix and checks that it is finite, non-negative and symmetric (the moves
// assume a reversed segment costs the same as the segment).
void fill_matrix(const CvrpProblem& problem, Instance* instance) {
  const int nodes = instance->n + 1;
  instance->dist.assign(static_cast<std::size_t>(nodes) * nodes, 0.0);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < nodes; ++j) {
      const double value = i == j ? 0.0 : problem.distance(i, j);
      if (!std::isfinite(value) || value < 0.0) {
        fail("distance(" + std::to_string(i) + ", " + std::to_string(j) +
             ") must be finite and >= 0");
      }
      instance->dist[static_cast<std::size_t>(i) * nodes + j] = value;
    }
  }
  for (int i = 0; i < nodes; ++i) {
    for (int j = i + 1; j < nodes; ++j) {
      const double a = instance->d(i, j), b = instance->d(j, i);
      if (std::abs(a - b) > 1e-9 * std::max(1.0, std::max(a, b))) {
        fail("distances must be symmetric: distance(" + std::to_string(i) + ", " +
             std::to_string(j) + ") != distance(" + std::to_string(j) + ", " + std::to_string(i) +
             ")");
      }
    }
  }
}

// The k nearest customers of each customer (ties by id, so the lists are deterministic), then
// the relation made symmetric: a move joining u and v is found from either end.
void fill_neighbours(int granular_size, Instance* instance) {
  const int n = instance->n;
  const int k = std::min(granular_size, n - 1);
  // linked[c]: c's k nearest and every customer that has c among its k nearest (O(n * k)
  // memory; a flag matrix would be (n + 1)^2).
  std::vector<std::vector<int>> linked(n + 1);
  std::vector<std::pair<double, int>> order;
  for (int c = 1; c <= n; ++c) {
    order.clear();
    for (int o = 1; o <= n; ++o) {
      if (o != c) order.emplace_back(instance->d(c, o), o);
    }
    std::partial_sort(order.begin(), order.begin() + k, order.end());
    for (int i = 0; i < k; ++i) {
      linked[c].push_back(order[i].second);
      linked[order[i].second].push_back(c);
    }
  }
  instance->neighbours.assign(n + 1, {});
  for (int c = 1; c <= n; ++c) {
    std::sort(linked[c].begin(), linked[c].end());
    linked[c].erase(std::unique(linked[c].begin(), linked[c].end()), linked[c].end());
    order.clear();
    for (int o : linked[c]) order.emplace_back(instance->d(c, o), o);
    std::sort(order.begin(), order.end());
    for (const auto& [unused, o] : order) instance->neighbours[c].push_back(o);
  }
}

void fill_polar_angles(const CvrpProblem& problem, Instance* instance) {
  instance->polar_angle.assign(instance->n + 1, 0);
  instance->has_coordinates = !problem.coordinates.empty();
  if (!instance->has_coordinates) return;
  instance->coordinates = problem.coordinates;
  const Vec2 depot = problem.coordinates[0];
  for (int c = 1; c <= instance->n; ++c) {
    const Vec2 r = problem.coordinates[c] - depot;
    const double turns = std::atan2(r.y, r.x) / (2.0 * std::numbers::pi);  // in [-1/2, 1/2]
    const int angle = static_cast<int>(std::floor(turns * kAngleSteps));
    instance->polar_angle[c] = ((angle % kAngleSteps) + kAngleSteps) % kAngleSteps;
  }
}

}  // namespace

void check_problem_sizes(const CvrpProblem& problem) { check_sizes(problem); }

Instance build_instance(const CvrpProblem& problem, int granular_size) {
  check_sizes(problem);
  Instance instance;
  instance.n = problem.num_customers;
  instance.capacity = problem.capacity;
  instance.demand = problem.demand;
  for (int c = 1; c <= instance.n; ++c) {
    instance.max_demand = std::max(instance.max_demand, instance.demand[c]);
    instance.total_demand += instance.demand[c];
  }
  fill_matrix(problem, &instance);
  fill_neighbours(granular_size, &instance);
  fill_polar_angles(problem, &instance);
  return instance;
}

}  // namespace relayfleet::cvrp
