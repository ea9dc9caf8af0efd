// Where the relay method may put a handoff point on a shared edge (planner/relay/handoff_span.hpp,
// docs/relay.md "Handoff points"): a clearance in from the edge's ends, by the corners' angles.

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "planner/limits/zones.hpp"
#include "planner/relay/handoff_span.hpp"

using namespace relayfleet;
using relayfleet::relay::handoff_span;
using relayfleet::relay::Span;

namespace {

// m: the distance from p to the line through a and b.
double line_distance(Vec2 p, Vec2 a, Vec2 b) { return std::abs(cross(a, b, p)) / distance(a, b); }

// m: how far the closest point of the polygon's edges other than the one holding both a and b
// lies from p (the clearance a handoff point at p has).
double clearance_at(const std::vector<Vec2>& polygon, Vec2 p, Vec2 a, Vec2 b) {
  double best = kUnlimited;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 u = polygon[i];
    const Vec2 v = polygon[(i + 1) % polygon.size()];
    if (line_distance(u, a, b) < 1e-9 && line_distance(v, a, b) < 1e-9) continue;  // the edge
    best = std::min(best, distance(p, closest_on_segment(p, u, v)));
  }
  return best;
}

}  // namespace

TEST_CASE("handoff span: a clearance in from square corners, the whole edge without one",
          "[relay][handoff]") {
  const std::vector<Zone> zones = {{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
                                   {{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {1}}};
  const auto edges = limits::shared_edges(zones, 1e-6);
  REQUIRE(edges.size() == 1);
  const limits::SharedEdge& e = edges[0];
  const Span whole = handoff_span(e, zones, 0.0);
  CHECK(whole.p == e.p);
  CHECK(whole.q == e.q);
  const Span span = handoff_span(e, zones, 1.0);
  // Right angles on both sides at both ends: exactly the clearance in.
  CHECK(span.p.x == Approx(50.0));
  CHECK(span.q.x == Approx(50.0));
  CHECK(std::min(span.p.y, span.q.y) == Approx(1.0));
  CHECK(std::max(span.p.y, span.q.y) == Approx(39.0));
}

TEST_CASE("handoff span: an acute corner takes clearance / sin(angle), a short edge one point",
          "[relay][handoff]") {
  // Zone 0 is a wedge with a 30 degree corner at (0, 0) on the shared edge y = 0, 0 <= x <= 20;
  // zone 1 the rectangle below it.
  const double angle = std::numbers::pi / 6.0;
  const Vec2 tip{20.0 * std::cos(angle), 20.0 * std::sin(angle)};
  const std::vector<Zone> zones = {{{{0, 0}, {20, 0}, tip}, {0}},
                                   {{{0, -10}, {20, -10}, {20, 0}, {0, 0}}, {1}}};
  const auto edges = limits::shared_edges(zones, 1e-6);
  REQUIRE(edges.size() == 1);
  const double c = 1.0;
  const Span span = handoff_span(edges[0], zones, c);
  const Vec2 near0 = span.p.x < span.q.x ? span.p : span.q;
  const Vec2 near20 = span.p.x < span.q.x ? span.q : span.p;
  CHECK(near0.x == Approx(c / std::sin(angle)));        // 2 m: the wedge's corner
  const double corner = 5.0 * std::numbers::pi / 12.0;  // 75 degrees at (20, 0)
  CHECK(near20.x == Approx(20.0 - c / std::sin(corner)));
  // Every point of the span keeps the clearance from both zones' other edges.
  for (int i = 0; i <= 10; ++i) {
    const Vec2 h = lerp(span.p, span.q, i / 10.0);
    for (const Zone& z : zones) {
      CHECK(clearance_at(z.polygon, h, edges[0].p, edges[0].q) >= c * (1.0 - 1e-9));
    }
  }
  // A body of depth up to c / 2 stands beside the span's ends inside the wedge: the point
  // c / 2 in from the shared edge is c / 2 from the wedge's other edges too.
  for (const Vec2 h : {near0, near20}) {
    const Vec2 stand = h + Vec2{0.0, 0.5 * c};
    CHECK(clearance_at(zones[0].polygon, stand, edges[0].p, edges[0].q) >= 0.5 * c - 1e-9);
  }
  // An edge shorter than both margins: the one point that splits it in their ratio.
  const Span tight = handoff_span(edges[0], zones, 8.0);
  CHECK(tight.p == tight.q);
  const double from0 = 8.0 / std::sin(angle), from20 = 8.0 / std::sin(corner);
  CHECK(tight.p.x == Approx(20.0 * from0 / (from0 + from20)));
}
