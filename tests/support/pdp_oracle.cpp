#include "tests/support/pdp_oracle.hpp"

#include <cassert>
#include <cstdint>
#include <limits>

namespace relayfleet::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One robot's least distance for every set of packages it serves alone, and the last stop and
// predecessor state that reach it, from a dynamic program over (picked set, delivered set, last
// stop). Stop s < N is the pickup of package s, stop N + k the delivery of package k.
struct RobotTable {
  int n = 0;
  std::vector<double> cost;         // cost[state * 2N + last]: start -> ... -> last, m
  std::vector<int> parent;          // the previous (state * 2N + last), -1 from the start
  std::vector<double> subset_cost;  // subset_cost[mask]: serving exactly `mask`, end included
  std::vector<int> subset_last;     // the final cell of that route, -1 for the empty set
};

Vec2 stop_point(const Scenario& s, int stop) {
  const int n = s.packages();
  return stop < n ? s.origin_of(stop) : s.goals[stop - n];
}

RobotTable solve_robot(const Scenario& s, int m) {
  RobotTable t;
  const int n = t.n = s.packages();
  const int stops = 2 * n;
  const std::size_t states = std::size_t{1} << (2 * n);  // picked | delivered << n
  t.cost.assign(states * stops, kInf);
  t.parent.assign(states * stops, -1);
  const Vec2 start = s.robots[m];
  const std::optional<Vec2> end = s.end_of(m);
  const int capacity = s.capacity_of(m);
  for (int k = 0; k < n; ++k) {
    if (s.size_of(k) > capacity) continue;
    const std::size_t state = std::size_t{1} << k;
    t.cost[state * stops + k] = distance(start, s.origin_of(k));
  }
  // Every transition adds a package to `picked` or to `delivered`, so the states in increasing
  // order of (picked + delivered << n) are in an order of their predecessors.
  for (std::size_t state = 1; state < states; ++state) {
    const std::size_t picked = state & ((std::size_t{1} << n) - 1), delivered = state >> n;
    if ((delivered & ~picked) != 0) continue;
    int load = 0;
    for (int k = 0; k < n; ++k) {
      if ((picked >> k & 1) && !(delivered >> k & 1)) load += s.size_of(k);
    }
    for (int last = 0; last < stops; ++last) {
      const double c = t.cost[state * stops + last];
      if (c == kInf) continue;
      const Vec2 at = stop_point(s, last);
      for (int k = 0; k < n; ++k) {
        std::size_t next = state;
        int stop = -1;
        if (!(picked >> k & 1)) {
          if (load + s.size_of(k) > capacity) continue;
          next |= std::size_t{1} << k;
          stop = k;
        } else if (!(delivered >> k & 1)) {
          next |= std::size_t{1} << (n + k);
          stop = n + k;
        } else {
          continue;
        }
        const double d = c + distance(at, stop_point(s, stop));
        const std::size_t cell = next * stops + stop;
        if (d < t.cost[cell]) {
          t.cost[cell] = d;
          t.parent[cell] = static_cast<int>(state * stops + last);
        }
      }
    }
  }
  const std::size_t masks = std::size_t{1} << n;
  t.subset_cost.assign(masks, kInf);
  t.subset_last.assign(masks, -1);
  t.subset_cost[0] = end ? distance(start, *end) : 0.0;
  for (std::size_t mask = 1; mask < masks; ++mask) {
    const std::size_t state = mask | (mask << n);
    for (int k = 0; k < n; ++k) {
      if (!(mask >> k & 1)) continue;
      const std::size_t cell = state * stops + n + k;
      const double c = t.cost[cell] + (end ? distance(s.goals[k], *end) : 0.0);
      if (c < t.subset_cost[mask]) {
        t.subset_cost[mask] = c;
        t.subset_last[mask] = static_cast<int>(cell);
      }
    }
  }
  return t;
}

std::vector<OracleStop> route_of(const RobotTable& t, int cell) {
  std::vector<OracleStop> reversed;
  const int stops = 2 * t.n;
  for (; cell >= 0; cell = t.parent[cell]) {
    const int stop = cell % stops;
    reversed.push_back(stop < t.n ? OracleStop{stop, true} : OracleStop{stop - t.n, false});
  }
  return {reversed.rbegin(), reversed.rend()};
}

}  // namespace

PdpOptimum exact_no_transfer_optimum(const Scenario& s) {
  const int n = s.packages();
  assert(n <= kOracleMaxPackages);
  const int robots = s.fleet_size();
  std::vector<RobotTable> tables;
  for (int m = 0; m < robots; ++m) tables.push_back(solve_robot(s, m));
  // best[r][mask]: robots 0..r serving exactly `mask`; choice[r][mask]: robot r's share.
  const std::size_t masks = std::size_t{1} << n;
  std::vector<std::vector<double>> best(robots, std::vector<double>(masks, kInf));
  std::vector<std::vector<std::size_t>> choice(robots, std::vector<std::size_t>(masks, 0));
  best[0] = tables[0].subset_cost;
  for (std::size_t mask = 0; mask < masks; ++mask) choice[0][mask] = mask;
  for (int r = 1; r < robots; ++r) {
    for (std::size_t mask = 0; mask < masks; ++mask) {
      // Every subset `own` of `mask`, the empty one included.
      for (std::size_t own = mask;; own = (own - 1) & mask) {
        const double c = best[r - 1][mask & ~own] + tables[r].subset_cost[own];
        if (c < best[r][mask]) {
          best[r][mask] = c;
          choice[r][mask] = own;
        }
        if (own == 0) break;
      }
    }
  }
  PdpOptimum optimum;
  optimum.distance = best[robots - 1][masks - 1];
  optimum.feasible = optimum.distance < kInf;
  optimum.routes.assign(robots, {});
  if (!optimum.feasible) return optimum;
  std::size_t mask = masks - 1;
  for (int r = robots - 1; r >= 0; --r) {
    const std::size_t own = choice[r][mask];
    if (own != 0) optimum.routes[r] = route_of(tables[r], tables[r].subset_last[own]);
    mask &= ~own;
  }
  return optimum;
}

double routes_distance(const Scenario& s, const std::vector<std::vector<OracleStop>>& routes) {
  double total = 0.0;
  for (int m = 0; m < s.fleet_size(); ++m) {
    Vec2 at = s.robots[m];
    for (const OracleStop& stop : routes[m]) {
      const Vec2 next = stop.pickup ? s.origin_of(stop.package) : s.goals[stop.package];
      total += distance(at, next);
      at = next;
    }
    if (const std::optional<Vec2> end = s.end_of(m)) total += distance(at, *end);
  }
  return total;
}

}  // namespace relayfleet::testing
