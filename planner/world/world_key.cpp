// Scenario key -> world key, for errors found on a sampled scenario (planner/world/world_key.hpp).

#include "planner/world/world_key.hpp"

#include <cstdlib>

namespace relayfleet::world {
namespace {

// The index of "[12]" at the start of `rest`, or -1.
long index_in(const std::string& rest) {
  if (rest.size() < 3 || rest[0] != '[') return -1;
  char* end = nullptr;
  const long i = std::strtol(rest.c_str() + 1, &end, 10);
  return end != nullptr && *end == ']' && i >= 0 ? i : -1;
}

// The key of a point of `spec` at `rest` ("[3]"), `top` being its world key ("goals",
// "fleet[1]"). A drawn point lies inside the workspace and apart from the others; what can be
// wrong with it is that the zones leave it uncovered.
std::string point_key(const World& world, const PointSpec& spec, const std::string& top,
                      const std::string& rest) {
  if (spec.placement == Placement::kExplicit && !rest.empty() && rest[0] == '[') {
    return top + ".positions" + rest;
  }
  if (!rest.empty() && world.zones.mode != ZoneMode::kNone) return "zones";
  return top;
}

// Robot m's fleet group and its place in the group; false when m is past the fleet.
bool group_of(const World& world, long m, std::size_t* group, long* within) {
  for (std::size_t g = 0; g < world.fleet.size(); ++g) {
    const PointSpec& starts = world.fleet[g].starts;
    const long n = static_cast<long>(starts.placement == Placement::kExplicit
                                         ? starts.positions.size()
                                         : static_cast<std::size_t>(starts.count));
    if (m < n) {
      *group = g;
      *within = m;
      return true;
    }
    m -= n;
  }
  return false;
}

// A per-robot key of a world with `fleet`: robots[m], capacity[m], speed[m], range[m], ends[m].
std::string fleet_key(const World& world, const std::string& top, const std::string& rest) {
  std::size_t g = 0;
  long i = 0;
  if (!group_of(world, index_in(rest), &g, &i)) return "fleet";
  const std::string group = "fleet[" + std::to_string(g) + "]";
  if (top == "robots") {
    return point_key(world, world.fleet[g].starts, group, "[" + std::to_string(i) + "]");
  }
  if (top == "ends") return group + ".end";
  if (top == "range") return world.fleet[g].range.min < kUnlimited ? group + ".range" : "range";
  return group + "." + top;  // capacity, speed
}

}  // namespace

std::string world_key(const World& world, const std::string& scenario_key) {
  const std::size_t end = scenario_key.find_first_of(".[");
  const std::string top = scenario_key.substr(0, end);
  const std::string rest = end == std::string::npos ? "" : scenario_key.substr(end);
  if (top == "depot") {
    return world.depot.placement == Placement::kExplicit ? "depot.position" : "depot";
  }
  const bool per_robot =
      top == "robots" || top == "capacity" || top == "speed" || top == "range" || top == "ends";
  if (!world.fleet.empty() && per_robot) {
    return index_in(rest) >= 0 ? fleet_key(world, top, rest) : top == "range" ? top : "fleet";
  }
  if (top == "robots") return point_key(world, world.robots, top, rest);
  if (top == "goals") return point_key(world, world.goals, top, rest);
  if (top == "origins") {
    if (world.origins.mode == OriginMode::kPoints) {
      return point_key(world, world.origins.points, top, rest);
    }
    // Sites are checked inside the workspace when the world is read.
    return !rest.empty() && world.zones.mode != ZoneMode::kNone ? "zones" : top;
  }
  if (top == "sizes") return world.sizes.values.empty() ? top : scenario_key;
  // Listed polygons keep their order; Voronoi and grid zones are made from one key.
  if (top == "zones") return world.zones.mode == ZoneMode::kPolygons ? scenario_key : top;
  if (top == "range") return top;
  return scenario_key;
}

}  // namespace relayfleet::world
