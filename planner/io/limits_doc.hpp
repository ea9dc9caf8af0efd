#pragma once
// The operating-limit keys `zones`, `range` and `deadline` (docs/design.md §9), as world YAML
// and scenario JSON write them. Shared by both readers so a key reads the same in either.

#include <vector>

#include "planner/io/fields.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// `zones:`: "voronoi", {grid: [cols, rows]} (when `allow_grid`), or a list of
/// {polygon: [[x, y], ...], robots: [...]} (robots optional). Polygons must be convex; they are
/// stored counter-clockwise.
world::ZoneSpec read_zones(const Fields& f, bool allow_grid);

/// `range:` in a world: a number (m) or {min, max} drawn per robot.
world::RangeSpec read_world_range(const Fields& f);

/// `range:` in a scenario: one number for the fleet or one per robot (`robots` of them).
std::vector<double> read_scenario_range(const Fields& f, int robots);

/// `deadline:` (s), > 0; kUnlimited when absent.
double read_deadline(const Fields& f);

}  // namespace relayfleet::io
