#pragma once
// The world keys of walls and shelves (docs/worlds.md, "Obstacles and grid maps"): `map`,
// `obstacles` and `robot_radius`. Internal to the world loader (planner/io/world_yaml.cpp).

#include <string>
#include <vector>

#include "planner/io/fields.hpp"
#include "planner/io/world_points.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// A grid map read for a world: its rectangles of blocked cells and its outline.
struct WorldMap {
  std::string file;   // as the world writes it (relative to the world file's folder)
  double cell = 0.0;  // m
  std::vector<std::vector<Vec2>> rectangles;  // counter-clockwise, m, the map's lower left at 0
  std::vector<Vec2> outline;                  // the map's rectangle, counter-clockwise, m
};

/// `map: {file, cell}` of the root mapping `f`, read from the folder of the world file
/// (f.doc().file). Throws InputError at `map.file` when the map cannot be read (a map's own
/// syntax errors name the map file, its line and column) and at `map.cell` unless cell > 0.
WorldMap read_map(const Fields& f);

/// `obstacles:`, a list of polygons, each [[x, y], ...] (simple, either orientation, at least 3
/// vertices) or {box: [[x0, y0], [x1, y1]]} (an axis-aligned rectangle by two opposite
/// corners); returned counter-clockwise. Throws at the polygon that is not simple, with
/// simplicity_problem's words.
std::vector<std::vector<Vec2>> read_obstacles(const Fields& f);

/// `robot_radius:` (m, >= 0); when absent, kDefaultRobotRadius for a world with walls
/// (`walled`: obstacles, a map or a workspace that is not convex), else 0.
double read_robot_radius(const Fields& f, bool walled);

/// The robots' radius (m) a world with walls has unless it says otherwise: the simulator's
/// default body (sim/config.hpp).
inline constexpr double kDefaultRobotRadius = 0.3;

/// The keys of a `shelf_faces` point set (offset, spacing, walls) into `spec`, with their
/// defaults: half the map's cell and the cell (`region.map_cell`), else required. Throws unless
/// the world has obstacles.
void read_face_keys(const Fields& f, const Region& region, world::PointSpec* spec);

}  // namespace relayfleet::io
