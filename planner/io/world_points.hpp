#pragma once
// The readers world YAML shares between its point sets (robots, goals, fleet groups, origins,
// transfer points): the workspace they lie in and a point set's placement keys. Internal to
// the world loader (planner/io/world_yaml.cpp); the schema is docs/worlds.md.

#include <string>
#include <vector>

#include "planner/io/fields.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// The workspace, counter-clockwise, as the world's fixed points are checked against.
struct Region {
  std::vector<Vec2> ccw;
  double tolerance = 0.0;  // m, the same boundary allowance as find_scenario_problems
};

/// `workspace:`, a rectangle or a convex polygon.
Region load_workspace(const Document& doc, const DocNode& node);

/// What a point set is for: its noun in messages and how many points it may hold.
struct PointSetRules {
  std::string noun;         // "robots", "goals", "origins"
  long long min_count = 0;  // at least this many points
  long long max_count = 0;  // at most this many (docs/formats.md, "Limits")
  bool counted = true;      // false: one point per package, so the set has no `count` key
};

/// The keys of a point set besides `placement`: count, clusters, spread, centres, positions.
const std::vector<std::string>& point_set_keys();

/// The point set of the mapping `f` with `placement` (uniform, clustered or explicit): the keys
/// that do not apply to it are errors, `count` agrees with an explicit list, fixed centres lie
/// inside `region`.
world::PointSpec read_point_spec(const Fields& f, world::Placement placement,
                                 const PointSetRules& rules, const Region& region);

/// The placement named at `f`'s `placement`, one of `allowed` (of uniform, clustered, explicit).
world::Placement placement_of(const Fields& f, const std::vector<std::string>& allowed);

/// Fixed points of the world at `key` of `f`: a list [[x, y], ...] or a grid
/// {grid: {from: [x, y], to: [x, y], count: [cols, rows]}}, each point inside `region`.
std::vector<Vec2> read_fixed_points(const Fields& f, const std::string& key, const Region& region);

}  // namespace relayfleet::io
