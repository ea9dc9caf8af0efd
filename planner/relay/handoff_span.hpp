#pragma once
// Where on a shared edge the relay method may put a handoff point (docs/relay.md, "Handoff
// points"): away from the edge's ends, where a third zone or the workspace wall meets it, so
// that a robot body can stand beside the point inside its own zone on either side.

#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::relay {

/// m: the clearance handoff points keep on the scenario's zones. A handoff point lies on the
/// edge both zones share; a solid robot of radius r serves it from a stand point r plus the
/// arrival tolerance inside its own zone (docs/simulator.md, "Solid robots in zones"). A point
/// this far from every other edge of both zones near the ends leaves such a stand point inside
/// the zone for r + tolerance up to half of it: 0.49 m at the simulator's 0.01 m tolerance (its
/// default robot has r = 0.3 m).
inline constexpr double kHandoffClearance = 1.0;

/// A stretch of a shared edge, m.
struct Span {
  Vec2 p;
  Vec2 q;
};

/// The part of edge `e` (shared by zones[e.a] and zones[e.b], convex and counter-clockwise)
/// whose points lie at least `clearance` m from each of the two zones' edges that meet it at
/// its ends: at an end where a zone's boundary turns by an interior angle theta the span starts
/// clearance / sin(theta) in for theta < 90 degrees, else `clearance` in. An edge too short for
/// both margins gives the one point that splits it in their ratio; clearance 0 the whole edge.
Span handoff_span(const limits::SharedEdge& e, const std::vector<Zone>& zones, double clearance);

}  // namespace relayfleet::relay
