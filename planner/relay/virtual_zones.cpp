#include "planner/relay/virtual_zones.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/geometry/clip.hpp"
#include "planner/geometry/polygon.hpp"

namespace relayfleet::relay {

RobotGroups each_robot(const Scenario& s) {
  RobotGroups g;
  for (int r = 0; r < s.fleet_size(); ++r) {
    auto at = std::find(g.sites.begin(), g.sites.end(), s.robots[r]);
    if (at == g.sites.end()) {
      g.sites.push_back(s.robots[r]);
      g.robots.push_back({r});
    } else {
      g.robots[at - g.sites.begin()].push_back(r);
    }
  }
  return g;
}

RobotGroups group_robots(const Scenario& s, int k) {
  const int m = s.fleet_size();
  k = std::clamp(k, 1, m);
  std::vector<int> by_radius(m);
  std::iota(by_radius.begin(), by_radius.end(), 0);
  std::stable_sort(by_radius.begin(), by_radius.end(), [&](int a, int b) {
    return distance(s.robots[a], s.depot) < distance(s.robots[b], s.depot);
  });
  std::vector<Vec2> sites;
  for (int i = 0; i < k; ++i) sites.push_back(s.robots[by_radius[(2 * i + 1) * m / (2 * k)]]);
  std::vector<int> of(m, -1);
  for (int iter = 0; iter < 50; ++iter) {
    bool moved = false;
    for (int r = 0; r < m; ++r) {
      int best = 0;
      for (int c = 1; c < k; ++c) {
        if (distance(s.robots[r], sites[c]) < distance(s.robots[r], sites[best])) best = c;
      }
      if (best != of[r]) of[r] = best, moved = true;
    }
    if (!moved) break;
    for (int c = 0; c < k; ++c) {
      Vec2 sum{0.0, 0.0};
      int n = 0;
      for (int r = 0; r < m; ++r) {
        if (of[r] == c) sum = sum + s.robots[r], ++n;
      }
      if (n > 0) sites[c] = (1.0 / n) * sum;
    }
  }
  RobotGroups g;
  for (int c = 0; c < k; ++c) {
    std::vector<int> members;
    for (int r = 0; r < m; ++r) {
      if (of[r] == c) members.push_back(r);
    }
    // Two groups on one site would share a cell: merge them into the first.
    auto same = std::find(g.sites.begin(), g.sites.end(), sites[c]);
    if (members.empty()) continue;
    if (same != g.sites.end()) {
      auto& into = g.robots[same - g.sites.begin()];
      into.insert(into.end(), members.begin(), members.end());
      std::sort(into.begin(), into.end());
      continue;
    }
    g.sites.push_back(sites[c]);
    g.robots.push_back(std::move(members));
  }
  return g;
}

std::vector<Zone> power_zones(const Scenario& s, const RobotGroups& groups,
                              const std::vector<double>& w) {
  const auto ws = geometry::counter_clockwise(s.workspace);
  const std::size_t n = groups.sites.size();
  std::vector<Zone> zones;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 pi = groups.sites[i];
    std::vector<Vec2> cell = ws;
    for (std::size_t j = 0; j < n && !cell.empty(); ++j) {
      if (j == i) continue;
      const Vec2 pj = groups.sites[j];
      // Keep x with 2 (pj - pi) . x <= |pj|^2 - |pi|^2 - wj + wi; a vertex on that line stays.
      const geometry::HalfPlane nearer_i{2.0 * (pj - pi), {},
                                         dot(pj, pj) - dot(pi, pi) - w[j] + w[i]};
      cell = geometry::clip_half_plane(cell, nearer_i, {0.0, geometry::OnLine::kBoundary});
    }
    if (cell.size() < 3 || std::abs(geometry::signed_area2(cell)) <= 1e-12) continue;
    zones.push_back({cell, groups.robots[i]});
  }
  return zones;
}

}  // namespace relayfleet::relay
