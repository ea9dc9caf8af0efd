#pragma once
// Which key of a world a problem of a scenario sampled from it comes from, so that the error
// names the line of the world file at fault (docs/worlds.md, "Errors"). Internal to the sampler.

#include <string>

#include "planner/world/world.hpp"

namespace relayfleet::world {

/// The world key `scenario_key` ("goals[9]", "robots[3]", "ends[2]", "sizes[4]") is owed to:
/// "goals.positions[9]" for explicit goals and "zones" for drawn ones (only the zones can be at
/// fault for a drawn point), "depot" is "depot.position" for a fixed depot, "robots[3]" is the
/// robot's fleet group ("fleet[1].positions[0]", "fleet[1]"), "capacity[3]", "speed[3]",
/// "range[3]" and "ends[3]" the group's key, "zones[1].polygon" stays itself for listed
/// polygons; other keys are the same in both.
std::string world_key(const World& world, const std::string& scenario_key);

}  // namespace relayfleet::world
