#pragma once
// Points in free space (docs/worlds.md, "Obstacles and grid maps"): where a robot's centre may
// be once walls and shelves stand in the workspace. Shared by the scenario check, the sampler
// and the world loader, so that all three accept the same points and word a refusal alike.

#include <memory>
#include <string>
#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::world {

/// The free space of a workspace, its obstacles and the robots' radius (m), or nullptr when
/// there is nothing to drive around (a convex workspace without obstacles): a point then only
/// has to lie in the workspace. Preconditions: the workspace and the obstacles are simple
/// polygons, radius >= 0.
std::shared_ptr<const geometry::FreeSpace> free_space_of(
    const std::vector<Vec2>& workspace, const std::vector<std::vector<Vec2>>& obstacles,
    double radius);

/// Why a robot's centre cannot be at p, or "" when it can: "point (12, 4) lies inside obstacle
/// 7 (grown by the robot radius 0.3 m)", "point (130, 5) lies outside the workspace", or, in a
/// workspace that is not convex, "point (39.9, 50) lies within the robot radius 0.3 m of the
/// workspace's outline". A point up to `tolerance` (m) outside the workspace's outline counts as
/// on it, as find_scenario_problems allows.
std::string free_point_problem(const geometry::FreeSpace& space, Vec2 p, double tolerance);

}  // namespace relayfleet::world
