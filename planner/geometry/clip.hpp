#pragma once
// The one convex clipper (Sutherland–Hodgman): Voronoi cells (voronoi.cpp), zone overlaps and
// grid zones (limits/zones.cpp) and the relay method's power cells (relay/virtual_zones.cpp).

#include <span>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// The closed half-plane side(x) <= 0, side(x) = dot(normal, x - origin) - offset: `normal`
/// points out of it and may have any length (side is |normal| times the signed distance from
/// the line). Measuring from an `origin` near the polygon avoids the cancellation that the
/// offset form alone suffers far from (0, 0).
struct HalfPlane {
  Vec2 normal;          // any length; m, or unitless
  Vec2 origin;          // m
  double offset = 0.0;  // m times |normal|
};

double side_of(const HalfPlane& h, Vec2 x);

/// The half-plane left of the directed line a -> b: the inside of that edge of a
/// counter-clockwise polygon. Everything when a == b.
HalfPlane left_of(Vec2 a, Vec2 b);

/// The tie rule: what a vertex on the line (within the tolerance) takes part in. Either way it
/// is kept, so a polygon touching the line from inside is unchanged.
enum class OnLine {
  /// It counts as inside, and an edge from it to an outside vertex is cut as any other
  /// (at t clamped to [0, 1]): the cut point repeats the vertex, exactly or to within the
  /// tolerance. The result depends only on which vertices are inside; the caller merges the
  /// repeats (Voronoi cells, whose edge labels ride on them).
  kInside,
  /// It is a cut point itself: only edges whose ends lie strictly on opposite sides of the band
  /// are cut, and no vertex repeats (zones and power cells, which are checked for repeats).
  kBoundary,
};

struct ClipRule {
  double tolerance = 0.0;  // m: vertices this close to the line are on it
  OnLine on_line = OnLine::kBoundary;
};

/// Clips the convex polygon `in` (either orientation) to `h`, writing the result to `out`.
/// `in_labels` is empty or holds one label per edge (edge k runs from in[k] to in[k + 1]); the
/// labels follow their edges into `out_labels` and the new edge along the line gets
/// `cut_label`. Returns false, leaving out and out_labels alone, when no vertex lies outside
/// (the polygon is unchanged: callers skip a copy). An empty `out` means nothing is left.
bool clip_half_plane(std::span<const Vec2> in, std::span<const int> in_labels, const HalfPlane& h,
                     const ClipRule& rule, int cut_label, std::vector<Vec2>& out,
                     std::vector<int>& out_labels);

/// The part of the convex `polygon` inside `h`.
std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& polygon, const HalfPlane& h,
                                  const ClipRule& rule = {});

/// The intersection of the convex polygon `subject` with the convex counter-clockwise polygon
/// `clip`: `subject` clipped by the half-plane left of each edge of `clip` in turn. Shared
/// edges give a polygon of no area; disjoint polygons give an empty one.
std::vector<Vec2> clip_convex(const std::vector<Vec2>& subject, const std::vector<Vec2>& clip,
                              const ClipRule& rule = {});

}  // namespace relayfleet::geometry
