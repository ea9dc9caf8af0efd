#pragma once
// Voronoi partition of the workspace by generators (docs/design.md §3.1), clipped to the convex
// workspace, and the boundary segments neighbouring cells share (docs/design.md §3.2).

#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// One generator's cell: a convex polygon, counter-clockwise. Edge k runs from polygon[k] to
/// polygon[(k + 1) % n]; edge_neighbor[k] is the generator on the other side of it, or -1
/// where it is the workspace boundary. Empty for a generator that coincides with a
/// lower-indexed one (that one owns the cell).
struct VoronoiCell {
  std::vector<Vec2> polygon;     // m
  std::vector<int> edge_neighbor;
};

struct VoronoiDiagram {
  std::vector<VoronoiCell> cells;  // one per generator, same index
};

/// The Voronoi cells of `generators` inside the convex counter-clockwise `workspace`.
/// Robust to coincident generators (lowest index owns the cell), collinear generators and
/// generators on or outside the workspace boundary.
VoronoiDiagram compute_voronoi(const std::vector<Vec2>& generators,
                               const std::vector<Vec2>& workspace);

/// A boundary segment of positive length shared by the cells of generators i < j.
struct SharedBoundary {
  int i = -1;
  int j = -1;
  Vec2 a;  // m, segment end
  Vec2 b;  // m, segment end
};

/// Every pair of cells sharing a segment longer than `min_length` (m), sorted by (i, j).
std::vector<SharedBoundary> shared_boundaries(const VoronoiDiagram& diagram, double min_length);

/// Nearest-generator queries (docs/design.md §3.2: a point equidistant from several generators
/// belongs to the lowest index).
class GeneratorIndex {
 public:
  explicit GeneratorIndex(const std::vector<Vec2>& generators);
  int nearest(Vec2 p) const;

 private:
  // Uniform grid of generator ids; see voronoi.cpp.
  std::vector<Vec2> generators_;
  Vec2 origin_;
  double cell_size_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<int> cell_start_;  // CSR layout over grid cells
  std::vector<int> ids_;
};

}  // namespace relayfleet::geometry
