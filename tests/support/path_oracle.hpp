#pragma once
// An exact shortest-path oracle for tests (docs/design.md §12): every vertex of every grown piece
// as a node, every node pair joined when an independent segment test finds it clear,
// Floyd-Warshall over that graph. It prunes nothing and indexes nothing, so it shares no code
// with paths::Metric beyond the grown outlines themselves. Cubic in the vertices: for worlds of
// a few dozen obstacles.

#include <vector>

#include "planner/geometry/free_space.hpp"

namespace relayfleet::testing {

/// Strictly inside a convex counter-clockwise polygon by more than 1e-7 m (looser than the
/// metric's 1e-9, so a path the metric lets graze an outline is not counted as entering).
bool oracle_inside(const std::vector<Vec2>& poly, Vec2 p);

/// Whether segment a-b enters some piece's interior: some sub-interval between the points where
/// it crosses a piece's edge lines has its midpoint inside.
bool oracle_blocked(const std::vector<geometry::GrownPiece>& pieces, Vec2 a, Vec2 b);

struct Oracle {
  explicit Oracle(const geometry::FreeSpace& space);
  /// The shortest collision-free path length from a to b, m.
  double shortest(Vec2 a, Vec2 b) const;

  std::vector<Vec2> nodes;
  std::vector<double> d;  // Floyd-Warshall distances between nodes
  const std::vector<geometry::GrownPiece>* pieces = nullptr;
  std::vector<Vec2> hull;
};

}  // namespace relayfleet::testing
