#pragma once
// Free space (docs/design.md §12): the workspace minus every obstacle grown by the robots'
// radius. Obstacles are simple polygons; a workspace that is not convex counts as its convex
// hull with the pockets between hull and outline as obstacles. Each obstacle is cut into convex
// pieces and each piece grown by an outer polygonal approximation of the robot's disc, so a
// segment clear here keeps the whole disc off the obstacle.

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/geometry/polygon.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// The grown outline of one convex piece of an obstacle.
struct GrownPiece {
  std::vector<Vec2> polygon;  // convex, counter-clockwise, m
  int obstacle = -1;          // index into the obstacles, or kOutside for a workspace pocket
  Box box;                    // bounding box of polygon
  // Edge i's inward unit normal and offset: a point x lies inside edge i's half-plane by
  // dot(normal[i], x) - offset[i] (m).
  std::vector<Vec2> normal;
  std::vector<double> offset;
};

/// The obstacle index of a workspace pocket (the workspace's outside).
inline constexpr int kOutside = -2;

/// Where a segment first enters a grown obstacle.
struct Crossing {
  int obstacle = -1;  // obstacle index, or kOutside
  Vec2 point;         // m, a point of the segment strictly inside that grown obstacle
};

/// Clearance added to the robots' radius when obstacles are grown (m): Box2D keeps a skin of
/// b2_polygonRadius (0.01 m) around static shapes, so a disc that only touches a grown outline
/// stays out of contact.
inline constexpr double kObstacleSkin = 0.02;

/// Immutable once built; every query is safe from many threads.
class FreeSpace {
 public:
  /// `workspace`: a simple polygon; `obstacles`: simple polygons; `radius` (m) >= 0. Obstacles
  /// are grown by radius + kObstacleSkin with a regular polygon of `sides` sides circumscribing
  /// that disc (8: corners cut at 45 degrees). Preconditions: the polygons are simple.
  FreeSpace(std::vector<Vec2> workspace, std::vector<std::vector<Vec2>> obstacles, double radius,
            int sides = 8);

  const std::vector<Vec2>& workspace() const { return workspace_; }
  const std::vector<std::vector<Vec2>>& obstacles() const { return obstacles_; }
  double radius() const { return radius_; }
  /// The workspace's convex hull (the workspace itself when convex), counter-clockwise.
  const std::vector<Vec2>& hull() const { return hull_; }
  /// The regions between hull and workspace outline, simple counter-clockwise polygons: the
  /// solid parts of a workspace that is not convex (empty when it is).
  const std::vector<std::vector<Vec2>>& pockets() const { return pockets_; }
  const std::vector<GrownPiece>& pieces() const { return pieces_; }

  /// -1 when p lies in free space (on a grown outline counts as free), else the obstacle whose
  /// grown outline holds p strictly inside, or kOutside when p lies outside the workspace.
  int blocking(Vec2 p) const;
  bool contains(Vec2 p) const { return blocking(p) == -1; }

  /// True when the segment a-b passes through no grown obstacle's interior (running along an
  /// outline or through its corner is clear).
  bool clear(Vec2 a, Vec2 b) const { return !crossing(a, b, false).has_value(); }
  /// The first grown obstacle the segment a-b passes through (nearest to a), or nothing.
  std::optional<Crossing> crossing(Vec2 a, Vec2 b) const { return crossing(a, b, true); }

  /// The corners of the grown pieces that lie in free space: the nodes of the visibility graph.
  const std::vector<Vec2>& corners() const { return corners_; }
  /// corner_piece()[i] is the grown piece corner i belongs to, corner_vertex()[i] its vertex.
  const std::vector<int>& corner_piece() const { return corner_piece_; }
  const std::vector<int>& corner_vertex() const { return corner_vertex_; }

  /// True when the segment from p through corner i only grazes corner i's piece (both of the
  /// piece's edges at corner i lie on one side of the line): a shortest path can bend there.
  bool tangent(Vec2 p, int corner) const;

 private:
  // With `nearest` false, any crossing (the first found) will do.
  std::optional<Crossing> crossing(Vec2 a, Vec2 b, bool nearest) const;
  void index_pieces();
  template <class F>
  void visit_cells(Vec2 a, Vec2 b, F&& f) const;

  std::vector<Vec2> workspace_;
  std::vector<std::vector<Vec2>> obstacles_;
  double radius_ = 0.0;
  std::vector<Vec2> hull_;
  std::vector<std::vector<Vec2>> pockets_;
  std::vector<GrownPiece> pieces_;
  std::vector<Vec2> corners_;
  std::vector<int> corner_piece_;
  std::vector<int> corner_vertex_;
  // A uniform grid over the pieces' boxes: cell (i, j) lists the pieces overlapping it.
  Box grid_box_;
  double cell_ = 1.0;
  int cols_ = 1;
  int rows_ = 1;
  std::vector<std::size_t> cell_start_;  // CSR offsets, cols_ * rows_ + 1
  std::vector<int> cell_pieces_;
};

}  // namespace relayfleet::geometry
