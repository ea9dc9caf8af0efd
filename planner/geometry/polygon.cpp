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

namespace {

std::string point_words(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
  return buf;
}

// Whether segments [a, b] and [c, d] share a point.
bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(c, d, a);
  const double d2 = cross(c, d, b);
  const double d3 = cross(a, b, c);
  const double d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](Vec2 p, Vec2 q, Vec2 r, double o) {  // r on segment [p, q], given collinear
    return o == 0.0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) &&
           std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

// The point where segments [a, b] and [c, d] meet (any one of them when they overlap).
Vec2 meeting_point(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double den = cross(b - a, d - c);
  if (den != 0.0) return lerp(a, b, std::clamp(cross(c - a, d - c) / den, 0.0, 1.0));
  for (Vec2 p : {c, d}) {
    if (segment_parameter(p, a, b) > 0.0 && segment_parameter(p, a, b) < 1.0) return p;
  }
  return a;
}

}  // namespace

std::string simplicity_problem(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "it has " + std::to_string(n) + " vertices, at least 3 are needed";
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(polygon[i].x) || !std::isfinite(polygon[i].y)) {
      return "vertex " + std::to_string(i) + " is not a finite point";
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) {
        return vertex_text(j, polygon[j]) + " repeats vertex " + std::to_string(i);
      }
    }
  }
  // Edge i runs from vertex i to vertex i + 1. Adjacent edges share one vertex and must not
  // fold back over each other; any other two edges must not meet at all.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[(i + 1) % n];
    const Vec2 c = polygon[(i + 2) % n];
    if (cross(a, b, c) == 0.0 && dot(b - a, c - b) < 0.0) {
      return "edges " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
             " fold back over each other at " + vertex_text((i + 1) % n, b);
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      const Vec2 c2 = polygon[j];
      const Vec2 d2 = polygon[(j + 1) % n];
      if (segments_touch(a, b, c2, d2)) {
        return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross at " +
               point_words(meeting_point(a, b, c2, d2)) + " (the outline must not cross itself)";
      }
    }
  }
  if (!(std::abs(signed_area2(polygon)) > 0.0))
    return "its area is zero (every vertex on one line)";
  return "";
}

bool polygon_contains(const std::vector<Vec2>& polygon, Vec2 p, double tolerance) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[j];
    const Vec2 b = polygon[i];
    if (distance(p, closest_on_segment(p, a, b)) <= tolerance) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

namespace {

// Twice the signed area of the polygon through the vertices `ring` of `p`.
double ring_area2(const std::vector<Vec2>& p, const std::vector<int>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    a += cross(p[ring[i]], p[ring[(i + 1) % ring.size()]]);
  }
  return a;
}

// True when q lies inside or on the counter-clockwise triangle a, b, c.
bool in_triangle(Vec2 q, Vec2 a, Vec2 b, Vec2 c, double eps) {
  return cross(a, b, q) >= -eps && cross(b, c, q) >= -eps && cross(c, a, q) >= -eps;
}

// Whether the corner at ring position i is an ear: convex, and no other vertex of the ring in
// its triangle (vertices at the corner's own positions do not count).
bool is_ear(const std::vector<Vec2>& p, const std::vector<int>& ring, std::size_t i, double eps) {
  const std::size_t n = ring.size();
  const Vec2 a = p[ring[(i + n - 1) % n]];
  const Vec2 b = p[ring[i]];
  const Vec2 c = p[ring[(i + 1) % n]];
  if (cross(a, b, c) <= eps) return false;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 q = p[ring[k]];
    if (q == a || q == b || q == c) continue;
    if (in_triangle(q, a, b, c, eps)) return false;
  }
  return true;
}

}  // namespace

std::vector<int> triangulate(const std::vector<Vec2>& polygon) {
  std::vector<int> ring;
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) {
    if (ring.empty() || !(polygon[i] == polygon[ring.back()])) ring.push_back(i);
  }
  while (ring.size() > 1 && polygon[ring.front()] == polygon[ring.back()]) ring.pop_back();
  std::vector<int> out;
  if (ring.size() < 3) return out;
  const double area2 = ring_area2(polygon, ring);
  if (area2 == 0.0) return out;
  if (area2 < 0.0) std::reverse(ring.begin(), ring.end());
  // Tolerances scale with the polygon's size: m^2 for areas, as cross products are.
  const double eps = 1e-12 * std::abs(area2);
  std::size_t i = 0;
  std::size_t misses = 0;  // corners tried since the last cut
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    i %= n;
    const Vec2 a = polygon[ring[(i + n - 1) % n]];
    const Vec2 b = polygon[ring[i]];
    const Vec2 c = polygon[ring[(i + 1) % n]];
    // A corner on a straight run goes without a triangle; an ear is cut off.
    const bool straight = std::abs(cross(a, b, c)) <= eps && dot(b - a, c - b) >= 0.0;
    if (straight || is_ear(polygon, ring, i, eps) || misses > n) {
      if (!straight) {
        for (const std::size_t k : {(i + n - 1) % n, i, (i + 1) % n}) out.push_back(ring[k]);
      }
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      misses = 0;
      if (i > 0) --i;  // the previous corner has changed: try it again
      continue;
    }
    ++i;
    ++misses;
  }
  if (cross(polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]) > 0.0) {
    out.insert(out.end(), ring.begin(), ring.end());
  }
  return out;
}

std::vector<std::vector<Vec2>> convex_pieces(const std::vector<Vec2>& ccw_polygon) {
  if (is_convex(ccw_polygon)) return {ccw_polygon};
  const std::vector<int> t = triangulate(ccw_polygon);
  std::vector<std::vector<Vec2>> out;
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    out.push_back({ccw_polygon[t[i]], ccw_polygon[t[i + 1]], ccw_polygon[t[i + 2]]});
  }
  return out;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    const Vec2 p = points[i];
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<std::vector<Vec2>> hull_pockets(const std::vector<Vec2>& ccw_polygon) {
  // Each hull edge that skips vertices of the outline closes a pocket: the skipped stretch,
  // which runs clockwise around the pocket, and the hull edge back.
  const std::vector<Vec2> hull = convex_hull(ccw_polygon);
  const std::size_t n = ccw_polygon.size();
  std::vector<std::size_t> at;  // per hull vertex, its index on the outline
  for (const Vec2& h : hull) {
    at.push_back(static_cast<std::size_t>(std::find(ccw_polygon.begin(), ccw_polygon.end(), h) -
                                          ccw_polygon.begin()));
  }
  std::vector<std::vector<Vec2>> pockets;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const std::size_t from = at[i];
    const std::size_t to = at[(i + 1) % at.size()];
    if ((from + 1) % n == to) continue;
    std::vector<Vec2> pocket;
    for (std::size_t k = from; k != to; k = (k + 1) % n) pocket.push_back(ccw_polygon[k]);
    pocket.push_back(ccw_polygon[to]);
    // Outline vertices on a hull edge (dropped from the hull as collinear) enclose no area.
    if (std::abs(signed_area2(pocket)) > 1e-12) pockets.push_back(counter_clockwise(pocket));
  }
  return pockets;
}

}  // namespace relayfleet::geometry
