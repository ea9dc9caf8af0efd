#pragma once
// Convex polygon predicates for the workspace (docs/design.md §1).

#include <string>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// Twice the signed area; > 0 for counter-clockwise vertex order. m^2.
double signed_area2(const std::vector<Vec2>& polygon);

/// True when the polygon has at least 3 vertices, positive area, no repeated consecutive
/// vertices and turns the same way at every vertex (collinear vertices allowed).
bool is_convex(const std::vector<Vec2>& polygon);

/// Why `polygon` is not convex in is_convex's sense, in words for an error message ("it turns
/// the other way at vertex 3 (5, 5)"; vertices counted from 0 as written), or "" when it is.
std::string convexity_problem(const std::vector<Vec2>& polygon);

/// The polygon in counter-clockwise order (reversed when it was clockwise).
std::vector<Vec2> counter_clockwise(std::vector<Vec2> polygon);

/// True when p lies inside or on the boundary of the convex counter-clockwise polygon,
/// allowing `tolerance` metres outside an edge.
bool convex_contains(const std::vector<Vec2>& ccw_polygon, Vec2 p, double tolerance = 1e-9);

struct Box {
  Vec2 lo;  // m
  Vec2 hi;  // m
};
Box bounding_box(const std::vector<Vec2>& points);

// Simple polygons (docs/design.md §12): obstacles and a workspace of any shape.

/// Why `polygon` is not a simple polygon (fewer than 3 vertices, no area, a repeated vertex, two
/// edges that cross or touch away from their shared vertex), in words for an error message
/// ("edges 2 and 5 cross at (4, 1)"; vertices counted from 0 as written), or "" when it is one.
std::string simplicity_problem(const std::vector<Vec2>& polygon);

/// True when p lies inside or on the boundary of the simple polygon (either orientation),
/// allowing `tolerance` metres outside it.
bool polygon_contains(const std::vector<Vec2>& polygon, Vec2 p, double tolerance = 1e-9);

/// Ear clipping: index triples into `polygon` (a simple polygon, either orientation; repeated
/// and collinear vertices allowed) whose triangles cover it exactly, each counter-clockwise.
/// Deterministic. Empty for fewer than three vertices or no area.
std::vector<int> triangulate(const std::vector<Vec2>& polygon);

/// A simple counter-clockwise polygon cut into convex pieces: itself when it is convex, else the
/// triangles of triangulate.
std::vector<std::vector<Vec2>> convex_pieces(const std::vector<Vec2>& ccw_polygon);

/// The convex hull of `points`, counter-clockwise, without collinear vertices (Andrew's monotone
/// chain).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

/// The regions between the convex hull of a simple counter-clockwise polygon and its outline,
/// each a simple counter-clockwise polygon (empty when the polygon is convex): the solid parts of
/// a workspace that is not convex.
std::vector<std::vector<Vec2>> hull_pockets(const std::vector<Vec2>& ccw_polygon);

}  // namespace relayfleet::geometry
