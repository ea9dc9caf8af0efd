#pragma once
// The readers world YAML shares between its point sets (robots, goals, fleet groups, origins,
// transfer points): the workspace they lie in and a point set's placement keys. Internal to
// the world loader (planner/io/world_yaml.cpp); the schema is docs/worlds.md.

#include <memory>
#include <string>
#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/io/fields.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// The workspace, counter-clockwise, as the world's fixed points are checked against.
struct Region {
  std::vector<Vec2> ccw;
  double tolerance = 0.0;  // m, the same boundary allowance as find_scenario_problems
  // With obstacles or a workspace that is not convex: fixed points must lie in free space.
  std::shared_ptr<const geometry::FreeSpace> free;
  int obstacles = 0;      // how many the world has (listed and the map's)
  double map_cell = 0.0;  // m, the map's cell side (0: no map)
};

/// `workspace:`, a rectangle or a simple polygon.
Region load_workspace(const Document& doc, const DocNode& node);

/// The region of a polygon already known to be simple (a grid map's rectangle).
Region region_of(const std::vector<Vec2>& workspace);

/// Why a fixed point of the world cannot be where it is ("point (1, 101) lies outside the
/// workspace", "... lies inside obstacle 3 (grown by the robot radius 0.3 m)"), or "".
std::string point_problem(const Region& region, Vec2 p);

/// What a point set is for: its noun in messages and how many points it may hold.
struct PointSetRules {
  std::string noun;         // "robots", "goals", "origins"
  long long min_count = 0;  // at least this many points
  long long max_count = 0;  // at most this many (docs/formats.md, "Limits")
  bool counted = true;      // false: one point per package, so the set has no `count` key
};

/// The keys of a point set besides `placement`: count, clusters, spread, centres, positions,
/// offset, spacing, walls.
const std::vector<std::string>& point_set_keys();

/// The point set of the mapping `f` with `placement` (uniform, clustered or explicit): the keys
/// that do not apply to it are errors, `count` agrees with an explicit list, fixed centres lie
/// inside `region`.
world::PointSpec read_point_spec(const Fields& f, world::Placement placement,
                                 const PointSetRules& rules, const Region& region);

/// The placement named at `f`'s `placement`, one of `allowed` (of uniform, clustered, explicit,
/// shelf_faces).
world::Placement placement_of(const Fields& f, const std::vector<std::string>& allowed);

/// Fixed points of the world at `key` of `f`: a list [[x, y], ...] or a grid
/// {grid: {from: [x, y], to: [x, y], count: [cols, rows]}}, each point inside `region`.
std::vector<Vec2> read_fixed_points(const Fields& f, const std::string& key, const Region& region);

}  // namespace relayfleet::io
