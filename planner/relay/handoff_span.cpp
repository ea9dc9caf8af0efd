#include "planner/relay/handoff_span.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace relayfleet::relay {
namespace {

// m: how far in from `end` (an end of the shared edge, running along the unit vector u into
// it) a point keeps `clearance` from the edge of `zone` that meets the shared edge there.
double end_margin(const Zone& zone, Vec2 end, Vec2 u, double length, double clearance) {
  const std::vector<Vec2>& poly = zone.polygon;
  const double tol = 1e-9 * std::max(1.0, length);
  double theta = std::numbers::pi;  // the end is not a vertex of the zone: its edge runs on
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (distance(poly[i], end) > tol) continue;
    // Of the vertex's two edges, the one along the shared edge has no cross product with u.
    const Vec2 prev = poly[(i + poly.size() - 1) % poly.size()] - end;
    const Vec2 next = poly[(i + 1) % poly.size()] - end;
    const Vec2 other =
        std::abs(cross(u, normalized(prev))) > std::abs(cross(u, normalized(next))) ? prev : next;
    theta = std::atan2(std::abs(cross(u, other)), dot(u, other));
    break;
  }
  return theta < 0.5 * std::numbers::pi ? clearance / std::sin(theta) : clearance;
}

}  // namespace

Span handoff_span(const limits::SharedEdge& e, const std::vector<Zone>& zones, double clearance) {
  const double length = distance(e.p, e.q);
  if (clearance <= 0.0 || length <= 0.0) return {e.p, e.q};
  const Vec2 u = (1.0 / length) * (e.q - e.p);
  double from_p = 0.0;
  double from_q = 0.0;
  for (const int z : {e.a, e.b}) {
    from_p = std::max(from_p, end_margin(zones[z], e.p, u, length, clearance));
    from_q = std::max(from_q, end_margin(zones[z], e.q, -1.0 * u, length, clearance));
  }
  if (from_p + from_q >= length) {
    const Vec2 at = lerp(e.p, e.q, from_p / (from_p + from_q));
    return {at, at};
  }
  return {e.p + from_p * u, e.q - from_q * u};
}

}  // namespace relayfleet::relay
