#include "tests/support/path_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/polygon.hpp"

namespace relayfleet::testing {

// Strictly inside a convex ccw polygon by more than 1e-7 m (looser than the metric's 1e-9, so a
// path the metric lets graze an outline is not counted as entering).
bool oracle_inside(const std::vector<Vec2>& poly, Vec2 p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.size()];
    if (cross(b - a, p - a) / norm(b - a) <= 1e-7) return false;
  }
  return true;
}

// A segment enters a convex polygon's interior iff some sub-interval between the points where
// it crosses the polygon's edge lines has its midpoint inside.
bool oracle_blocked(const std::vector<geometry::GrownPiece>& pieces, Vec2 a, Vec2 b) {
  for (const auto& g : pieces) {
    std::vector<double> ts{0.0, 1.0};
    const std::vector<Vec2>& poly = g.polygon;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 p = poly[i];
      const Vec2 e = poly[(i + 1) % poly.size()] - p;
      const double fa = cross(e, a - p);
      const double fb = cross(e, b - p);
      if ((fa < 0) != (fb < 0) && fa != fb) ts.push_back(fa / (fa - fb));
    }
    std::sort(ts.begin(), ts.end());
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      if (ts[k + 1] - ts[k] < 1e-12) continue;
      if (oracle_inside(poly, lerp(a, b, 0.5 * (ts[k] + ts[k + 1])))) return true;
    }
  }
  return false;
}

Oracle::Oracle(const geometry::FreeSpace& space) : pieces(&space.pieces()), hull(space.hull()) {
  for (const auto& g : space.pieces()) {
    for (const Vec2& v : g.polygon) {
      bool inside_other = false;
      for (const auto& h : space.pieces())
        inside_other = inside_other || oracle_inside(h.polygon, v);
      if (!inside_other && geometry::convex_contains(hull, v, 1e-9)) nodes.push_back(v);
    }
  }
  const std::size_t n = nodes.size();
  d.assign(n * n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    d[i * n + i] = 0.0;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!oracle_blocked(*pieces, nodes[i], nodes[j])) {
        d[i * n + j] = d[j * n + i] = distance(nodes[i], nodes[j]);
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j)
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
    }
  }
}

double Oracle::shortest(Vec2 a, Vec2 b) const {
  if (!oracle_blocked(*pieces, a, b)) return distance(a, b);
  const std::size_t n = nodes.size();
  std::vector<double> from_a(n), to_b(n);
  for (std::size_t i = 0; i < n; ++i) {
    from_a[i] = oracle_blocked(*pieces, a, nodes[i]) ? INFINITY : distance(a, nodes[i]);
    to_b[i] = oracle_blocked(*pieces, nodes[i], b) ? INFINITY : distance(nodes[i], b);
  }
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(from_a[i])) continue;
    for (std::size_t j = 0; j < n; ++j) best = std::min(best, from_a[i] + d[i * n + j] + to_b[j]);
  }
  return best;
}

}  // namespace relayfleet::testing
