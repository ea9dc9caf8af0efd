#pragma once
// Line search along a segment for functions convex along it (demand-aware relays,
// docs/design.md §3.2; the relay method's handoff points, docs/relay.md).

#include <functional>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// argmin over the segment [a, b] of f, convex along it: golden-section search until the
/// bracket is below 1e-12 of the segment (at most 200 steps), then the best of the bracket's
/// midpoint, its two probes and both ends (the bracket never holds the ends themselves).
/// Returns a when a == b.
Vec2 minimise_on_segment(Vec2 a, Vec2 b, const std::function<double(Vec2)>& f);

}  // namespace relayfleet::geometry
