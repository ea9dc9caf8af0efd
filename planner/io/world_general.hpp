#pragma once
// The world keys of the general form (docs/design.md §1): `fleet`, `origins`, `sizes` and
// `transfer_points`. Internal to the world loader (planner/io/world_yaml.cpp); the schema is
// docs/worlds.md, "Packages, fleets and transfer points".

#include <vector>

#include "planner/io/fields.hpp"
#include "planner/io/world_points.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// `fleet:` at the root `f`: a non-empty list of groups {count, capacity, speed, range,
/// placement (with the point-set keys of `robots`), end, label}, at most kMaxRobots robots in
/// all. `end` is start, depot (only when `has_depot`) or a point.
std::vector<world::FleetGroup> read_fleet(const Fields& f, const Region& region, bool has_depot);

/// `origins:` at the root `f`: {placement: depot | uniform | clustered | explicit | sites, ...};
/// depot when absent. `packages` is the world's goal count: explicit origins list one each.
world::OriginSpec read_origins(const Fields& f, const Region& region, int packages);

/// `sizes:` at the root `f`: an integer, {min, max}, or one integer per package; every size
/// at most `largest_capacity` (the largest robot's).
world::SizeSpec read_sizes(const Fields& f, int packages, int largest_capacity);

}  // namespace relayfleet::io
