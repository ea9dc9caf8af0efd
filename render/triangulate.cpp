#include "render/triangulate.hpp"

#include <algorithm>
#include <cmath>

namespace relayfleet::render {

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

std::vector<Vec2> hull_of(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // Andrew's monotone chain: the lower hull left to right, then the upper right to left.
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<std::vector<Vec2>> hull_pockets(const std::vector<Vec2>& ccw_polygon) {
  std::vector<std::vector<Vec2>> pockets;
  const std::vector<Vec2> hull = hull_of(ccw_polygon);
  const std::size_t n = ccw_polygon.size();
  // The hull's corners are corners of the polygon; between two of them that are not neighbours
  // on the outline, the outline dents in, and the dent closed by the hull's edge is a pocket.
  std::vector<std::size_t> on_hull;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(hull.begin(), hull.end(), ccw_polygon[i]) != hull.end()) on_hull.push_back(i);
  }
  for (std::size_t h = 0; h < on_hull.size(); ++h) {
    const std::size_t from = on_hull[h];
    const std::size_t to = on_hull[(h + 1) % on_hull.size()];
    const std::size_t steps = (to + n - from) % n;
    if (steps < 2) continue;
    std::vector<Vec2> pocket;  // the outline from `to` back to `from`: counter-clockwise
    for (std::size_t s = 0; s <= steps; ++s) pocket.push_back(ccw_polygon[(to + n - s) % n]);
    double area2 = 0.0;
    for (std::size_t i = 0; i < pocket.size(); ++i) {
      area2 += cross(pocket[i], pocket[(i + 1) % pocket.size()]);
    }
    if (area2 > 1e-12) pockets.push_back(std::move(pocket));
  }
  return pockets;
}

}  // namespace relayfleet::render
