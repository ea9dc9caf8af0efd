// World YAML loader. The schema it accepts is documented key by key in docs/worlds.md.

#include "planner/io/world_yaml.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "planner/geometry/polygon.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_general.hpp"
#include "planner/io/world_obstacles.hpp"
#include "planner/io/world_points.hpp"
#include "planner/world/free_points.hpp"

namespace relayfleet::io {
namespace {

using world::Placement;

world::DepotSpec load_depot(const Document& doc, const DocNode& node) {
  Fields f(doc, node, "depot", {"placement", "position"});
  world::DepotSpec depot;
  if (f.optional("placement") != nullptr)
    depot.placement = placement_of(f, {"explicit", "uniform"});
  if (depot.placement == Placement::kUniform) {
    f.forbid("position", "applies only when 'depot.placement' is explicit (here it is uniform)");
    return depot;
  }
  // Inside the workspace is a rule of the scenario, located back here by world_key.
  depot.position = f.point("position");
  return depot;
}

// robots or goals.
world::PointSpec load_points(const Document& doc, const DocNode& node, const std::string& key,
                             const Region& region) {
  std::vector<std::string> keys = point_set_keys();
  keys.insert(keys.begin(), "placement");
  const Fields f(doc, node, key, keys);
  Placement placement = Placement::kUniform;
  if (f.optional("placement") != nullptr) {
    placement = placement_of(f, {"uniform", "clustered", "explicit", "shelf_faces"});
  }
  const bool robots = key == "robots";
  const PointSetRules rules{key, robots ? 1 : 0, robots ? kMaxRobots : kMaxGoals, true};
  return read_point_spec(f, placement, rules, region);
}

// With `fleet`, the groups say what `robots`, `capacity` and `speed` say without it.
void forbid_robot_keys(const Fields& f) {
  f.forbid("robots",
           "applies only without 'fleet': with a fleet, each group places its robots "
           "('placement', 'count', ...)");
  for (const char* k : {"capacity", "speed"}) {
    f.forbid(k, std::string("applies only without 'fleet': with a fleet, each group gives its "
                            "own '") +
                    k + "'");
  }
}

int largest_capacity(const world::World& w) {
  int largest = w.capacity;
  for (const world::FleetGroup& g : w.fleet) largest = std::max(largest, g.capacity);
  return largest;
}

// The floor: the map (whose rectangle is the workspace unless `workspace` is given), the
// workspace, the listed obstacles and then the map's, and the robots' radius; the region the
// world's fixed points are checked in.
Region load_floor(const Fields& f, world::World* w) {
  const bool has_map = f.optional("map") != nullptr;
  WorldMap map;
  if (has_map) map = read_map(f);
  Region region = !has_map || f.optional("workspace") != nullptr
                      ? load_workspace(f.doc(), f.required("workspace"))
                      : region_of(map.outline);
  w->workspace = region.ccw;
  if (f.optional("obstacles") != nullptr) w->obstacles = read_obstacles(f);
  w->obstacles.insert(w->obstacles.end(), map.rectangles.begin(), map.rectangles.end());
  if (static_cast<long long>(w->obstacles.size()) > kMaxObstacles) {
    f.fail_at("obstacles", std::to_string(w->obstacles.size()) +
                               " obstacles with the map's, more than the limit of " +
                               std::to_string(kMaxObstacles));
  }
  w->map_file = map.file;
  w->map_cell = map.cell;
  const bool walled = !w->obstacles.empty() || has_map || !geometry::is_convex(w->workspace);
  w->robot_radius = read_robot_radius(f, walled);
  region.free = world::free_space_of(region.ccw, w->obstacles, w->robot_radius);
  region.obstacles = static_cast<int>(w->obstacles.size());
  region.map_cell = map.cell;
  return region;
}

}  // namespace

world::World load_world(const Document& doc) {
  Fields f(doc, doc.root, "",
           {"name", "description", "workspace", "depot", "robots", "goals", "capacity", "speed",
            "service_time", "zones", "range", "deadline", "fleet", "origins", "sizes",
            "transfer_points", "map", "obstacles", "robot_radius"});
  world::World w;
  w.source = doc.file;
  w.name = f.text("name");
  if (w.name.empty()) f.fail_at("name", "expected a non-empty world name");
  f.read("description", &w.description);

  const Region region = load_floor(f, &w);
  w.has_depot = f.optional("depot") != nullptr;
  if (w.has_depot) w.depot = load_depot(doc, f.required("depot"));
  const bool fleet = f.optional("fleet") != nullptr;
  if (fleet) {
    forbid_robot_keys(f);
    w.fleet = read_fleet(f, region, w.has_depot);
  } else {
    w.robots = load_points(doc, f.required("robots"), "robots", region);
  }
  w.goals = load_points(doc, f.required("goals"), "goals", region);

  if (!fleet) {
    w.capacity = static_cast<int>(f.integer("capacity", 1, kMaxCapacity));
    w.speed = f.number("speed", {0.0, kUnlimited, "m/s", /*above_min=*/true});
  }
  w.service_time = f.number("service_time", {0.0, kUnlimited, "s"});
  require_time_scales(doc, f, fleet ? 0.0 : w.speed, w.service_time);
  w.zones = read_zones(f, /*allow_grid=*/true);
  const bool cells =
      w.zones.mode == world::ZoneMode::kVoronoi || w.zones.mode == world::ZoneMode::kGrid;
  if (cells && !geometry::is_convex(w.workspace)) {
    f.fail_at("zones",
              "voronoi and grid zones need a convex workspace (their cells are clipped to it); "
              "with this one give the zones as convex polygons");
  }
  w.range = read_world_range(f);
  w.deadline = read_deadline(f);

  // The general form (docs/worlds.md, "Packages, fleets and transfer points").
  const int packages = w.goals.placement == Placement::kExplicit
                           ? static_cast<int>(w.goals.positions.size())
                           : w.goals.count;
  w.origins = read_origins(f, region, packages);
  if (!w.has_depot && w.origins.mode == world::OriginMode::kDepot) {
    f.fail_at("depot",
              "missing required key 'depot': packages wait at the depot unless 'origins' gives "
              "them their own places");
  }
  w.sizes = read_sizes(f, packages, largest_capacity(w));
  if (f.optional("transfer_points") != nullptr) {
    w.transfer_points = read_fixed_points(f, "transfer_points", region);
    if (w.transfer_points.empty()) {
      f.fail_at("transfer_points",
                "expected at least one point (without the key, handoffs may happen anywhere)");
    }
  }
  return w;
}

world::World load_world_file(const std::string& path) {
  const Document doc = load_yaml_file(path, kWorldFileLimit);
  return load_world(doc);
}

namespace {

// The sampler names the world key at fault, not where the file writes it:
// true when `e` is such an error of `file` whose key the file, not `elsewhere`, holds.
bool needs_locating(const InputError& e, const std::string& file,
                    const std::vector<std::string>& elsewhere) {
  const InputLocation& where = e.where();
  const std::string top = where.key.substr(0, where.key.find_first_of(".["));
  return where.line == 0 && where.file == file &&
         std::find(elsewhere.begin(), elsewhere.end(), top) == elsewhere.end();
}

}  // namespace

Scenario sample_world(const Document& doc, const world::World& world, std::uint64_t seed,
                      const std::vector<std::string>& elsewhere) {
  try {
    return world::sample_scenario(world, seed);
  } catch (const InputError& e) {
    if (!needs_locating(e, doc.file, elsewhere)) throw;
    throw InputError(locate(doc, e.where().key), e.detail());
  }
}

Scenario sample_world_file(const std::string& path, const world::World& world, std::uint64_t seed,
                           const std::vector<std::string>& elsewhere) {
  try {
    return world::sample_scenario(world, seed);
  } catch (const InputError& e) {
    if (!needs_locating(e, path, elsewhere)) throw;
    // Only on failure: read the file again to locate the key in it.
    throw InputError(locate(load_yaml_file(path, kWorldFileLimit), e.where().key), e.detail());
  }
}

}  // namespace relayfleet::io
