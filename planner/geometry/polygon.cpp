#include "planner/geometry/polygon.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace relayfleet::geometry {

double signed_area2(const std::vector<Vec2>& polygon) {
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) a += cross(polygon[i], polygon[(i + 1) % n]);
  return a;
}

bool is_convex(const std::vector<Vec2>& polygon) { return convexity_problem(polygon).empty(); }

namespace {

std::string vertex_text(std::size_t i, Vec2 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "vertex %zu (%g, %g)", i, v.x, v.y);
  return buf;
}

}  // namespace

std::string convexity_problem(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "it has " + std::to_string(n) + " vertices, at least 3 are needed";
  for (std::size_t i = 0; i < n; ++i) {
    if (polygon[i] == polygon[(i + 1) % n]) {
      return vertex_text((i + 1) % n, polygon[(i + 1) % n]) + " repeats the one before it";
    }
  }
  const double area2 = signed_area2(polygon);
  if (!(std::abs(area2) > 0.0)) return "its area is zero (every vertex on one line)";
  const double sign = area2 > 0.0 ? 1.0 : -1.0;
  // Scale-aware tolerance for "collinear": relative to the edge lengths involved.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[(i + 1) % n];
    const Vec2 c = polygon[(i + 2) % n];
    const double turn = sign * cross(b - a, c - b);
    if (turn < -1e-12 * norm(b - a) * norm(c - b)) {
      return "it turns the other way at " + vertex_text((i + 1) % n, b) +
             " (a reflex corner: the polygon is not convex)";
    }
  }
  // Same-direction turns everywhere still admit a star that winds twice; total angle rules it out.
  double winding = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon[(i + 1) % n] - polygon[i];
    const Vec2 e2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    winding += std::atan2(cross(e1, e2), dot(e1, e2));
  }
  if (std::abs(std::abs(winding) - 2.0 * M_PI) >= 1e-6) {
    return "its edges wind around more than once (they cross each other)";
  }
  return "";
}

std::vector<Vec2> counter_clockwise(std::vector<Vec2> polygon) {
  if (signed_area2(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

bool convex_contains(const std::vector<Vec2>& ccw_polygon, Vec2 p, double tolerance) {
  const std::size_t n = ccw_polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ccw_polygon[i];
    const Vec2 b = ccw_polygon[(i + 1) % n];
    const double len = norm(b - a);
    if (len == 0.0) continue;
    // Signed distance of p to the left of edge a->b; negative means outside.
    if (cross(b - a, p - a) / len < -tolerance) return false;
  }
  return true;
}

Box bounding_box(const std::vector<Vec2>& points) {
  assert(!points.empty());
  Box box{points.front(), points.front()};
  for (const Vec2& p : points) {
    box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y)};
    box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y)};
  }
  return box;
}

}  // namespace relayfleet::geometry
