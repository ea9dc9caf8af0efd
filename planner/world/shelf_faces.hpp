#pragma once
// Shelf faces (docs/worlds.md, "Obstacles and grid maps"): the places in front of shelves where
// a robot picks or drops a package, for the `shelf_faces` placement.

#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::world {

/// Where shelf faces are put and which obstacles count as shelves.
struct FaceRule {
  double offset = 0.5;   // m, from an obstacle's edge outwards (> 0)
  double spacing = 1.0;  // m, between neighbouring faces along an edge (> 0)
  bool walls = false;    // also faces of obstacles that touch the workspace's outline
};

/// The shelf faces of `obstacles` (counter-clockwise) in `workspace`: along each edge a -> b of
/// length L of each obstacle, in order, n = floor(L / spacing + 1e-9) points at a + (i + 0.5) /
/// n * (b - a) moved `offset` outwards, i = 0 .. n-1, each rounded to the millimetre and kept
/// when it lies in `space` (free) and was not kept before. An obstacle that touches the
/// workspace's outline (a wall, a map's border) has no faces unless rule.walls. With a grid map
/// of cell side c, offset c / 2 and spacing c, the faces are the centres of the free cells
/// beside a shelf.
std::vector<Vec2> shelf_faces(const geometry::FreeSpace& space, const std::vector<Vec2>& workspace,
                              const std::vector<std::vector<Vec2>>& obstacles,
                              const FaceRule& rule);

}  // namespace relayfleet::world
