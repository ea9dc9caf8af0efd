#pragma once
// Internal to render/: the triangles of simple polygons that are not convex (a workspace shaped
// like an L, walls), and the pockets between a workspace and its convex hull (docs/renderer.md,
// "Obstacles"). The map layer computes them once per replay; the drawer fills the triangles
// as they are.

#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::render {

/// Ear clipping: index triples into `polygon` (a simple polygon, either orientation; repeated
/// and collinear vertices allowed) whose triangles cover it exactly, each counter-clockwise.
/// Deterministic. Empty for fewer than three vertices or no area.
std::vector<int> triangulate(const std::vector<Vec2>& polygon);

/// The regions between the convex hull of a simple counter-clockwise polygon and its outline, as
/// counter-clockwise polygons (empty when it is convex): where a map whose cells or zones were
/// cut from the hull must be covered again.
std::vector<std::vector<Vec2>> hull_pockets(const std::vector<Vec2>& ccw_polygon);

/// The convex hull of `points`, counter-clockwise, without collinear vertices.
std::vector<Vec2> hull_of(std::vector<Vec2> points);

}  // namespace relayfleet::render
