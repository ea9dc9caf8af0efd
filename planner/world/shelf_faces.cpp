// Shelf faces (planner/world/shelf_faces.hpp).

#include "planner/world/shelf_faces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "planner/geometry/polygon.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::world {
namespace {

// Distance from p to the segment a-b, m.
double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double length2 = dot(d, d);
  const double t = length2 > 0.0 ? std::clamp(dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * d);
}

// Smallest distance between the vertices of one polygon and the edges of the other, m.
double vertex_gap(const std::vector<Vec2>& vertices, const std::vector<Vec2>& polygon) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Vec2& p : vertices) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      gap = std::min(gap, segment_distance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
    }
  }
  return gap;
}

// True when the obstacle's outline meets the workspace's (within `tolerance` m): for two
// outlines that do not cross, the nearest points are a vertex of one and an edge of the other.
bool touches_outline(const std::vector<Vec2>& obstacle, const std::vector<Vec2>& workspace,
                     double tolerance) {
  return vertex_gap(obstacle, workspace) <= tolerance ||
         vertex_gap(workspace, obstacle) <= tolerance;
}

}  // namespace

std::vector<Vec2> shelf_faces(const geometry::FreeSpace& space, const std::vector<Vec2>& workspace,
                              const std::vector<std::vector<Vec2>>& obstacles,
                              const FaceRule& rule) {
  const geometry::Box box = geometry::bounding_box(workspace);
  const double tolerance = 1e-9 * std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  std::vector<Vec2> faces;
  std::set<std::pair<double, double>> seen;
  for (const std::vector<Vec2>& obstacle : obstacles) {
    if (!rule.walls && touches_outline(obstacle, workspace, tolerance)) continue;
    const std::vector<Vec2> ccw = geometry::counter_clockwise(obstacle);
    for (std::size_t e = 0; e < ccw.size(); ++e) {
      const Vec2 a = ccw[e];
      const Vec2 b = ccw[(e + 1) % ccw.size()];
      const double length = distance(a, b);
      const auto n = static_cast<long long>(std::floor(length / rule.spacing + 1e-9));
      if (n < 1) continue;
      // The outward normal of a counter-clockwise edge is on its right.
      const Vec2 out = (1.0 / length) * Vec2{b.y - a.y, a.x - b.x};
      for (long long i = 0; i < n; ++i) {
        const double t = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
        const Vec2 p = round_to_mm(a + t * (b - a) + rule.offset * out);
        if (!space.contains(p) || !seen.insert({p.x, p.y}).second) continue;
        faces.push_back(p);
      }
    }
  }
  return faces;
}

}  // namespace relayfleet::world
