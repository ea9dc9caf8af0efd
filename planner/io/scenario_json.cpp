#include "planner/io/scenario_json.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "planner/geometry/polygon.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/text_file.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::io {
namespace {

// The keys only version 3 knows (docs/formats.md): the general form of docs/design.md §1.
constexpr const char* kVersion3Keys[] = {"origins", "sizes", "ends", "transfer_points"};

// The keys only version 4 knows (docs/formats.md): walls and shelves, docs/design.md §12.
constexpr const char* kVersion4Keys[] = {"obstacles", "robot_radius", "map_file", "map_cell"};

// A scenario with walls: obstacles, a robot radius, a map, or a workspace that is not convex.
bool has_obstacle_keys(const Scenario& s) {
  return !s.obstacles.empty() || s.robot_radius != 0.0 || !s.map_file.empty() ||
         s.map_cell != 0.0 || !geometry::is_convex(s.workspace);
}

bool has_general_keys(const Scenario& s) {
  return !s.has_depot || !s.origins.empty() || !s.sizes.empty() || !s.ends.empty() ||
         !s.capacities.empty() || !s.speeds.empty() || !s.transfer_points.empty();
}

Json ends_json(const std::vector<std::optional<Vec2>>& ends) {
  Json list = Json::array();
  for (const auto& e : ends) list.push_back(e ? point_json(*e) : Json(nullptr));
  return list;
}

// A version-3 list of one value per robot where versions 1 and 2 take one number.
bool is_list(const Fields& f, const char* key) {
  const DocNode* node = f.optional(key);
  return node != nullptr && node->kind == DocKind::kArray;
}

// `capacity` and `speed`: one number for the fleet, or (version 3) a list with one per robot;
// a list sets the fleet's value to robot 0's.
void read_fleet_values(const Document& doc, const Fields& f, Scenario* s) {
  if (is_list(f, "capacity")) {
    require_count_at_most(doc, f.required("capacity"), "capacity", kMaxRobots, "robots");
    const Value list = f.value("capacity");
    for (std::size_t m = 0; m < f.required("capacity").items.size(); ++m) {
      s->capacities.push_back(static_cast<int>(list.item(m).integer(1, kMaxCapacity)));
    }
    if (s->capacities.empty()) f.fail_at("capacity", "expected a number or one per robot, got []");
    s->capacity = s->capacities[0];
  } else {
    s->capacity = static_cast<int>(f.integer("capacity", 1, kMaxCapacity));
  }
  if (is_list(f, "speed")) {
    require_count_at_most(doc, f.required("speed"), "speed", kMaxRobots, "robots");
    const Value list = f.value("speed");
    for (std::size_t m = 0; m < f.required("speed").items.size(); ++m) {
      s->speeds.push_back(list.item(m).number({kMinSpeed, kMaxSpeed, "m/s"}));
    }
    if (s->speeds.empty()) f.fail_at("speed", "expected a number or one per robot, got []");
    s->speed = s->speeds[0];
  } else {
    s->speed = f.number("speed");
  }
}

// The version-3 keys of packages, robot ends and transfer points (docs/formats.md).
void read_general_keys(const Document& doc, const Fields& f, Scenario* s) {
  if (f.optional("origins") != nullptr) {
    require_count_at_most(doc, f.required("origins"), "origins", kMaxGoals, "origins");
    s->origins = f.points("origins");
  }
  if (f.optional("sizes") != nullptr) {
    require_count_at_most(doc, f.required("sizes"), "sizes", kMaxGoals, "sizes");
    const Value list = f.value("sizes");
    if (list.node().kind != DocKind::kArray)
      list.fail("expected a list of integers, one per package");
    for (std::size_t k = 0; k < list.node().items.size(); ++k) {
      s->sizes.push_back(static_cast<int>(list.item(k).integer(1, kMaxCapacity)));
    }
  }
  if (f.optional("ends") != nullptr) {
    require_count_at_most(doc, f.required("ends"), "ends", kMaxRobots, "robots");
    const Value list = f.value("ends");
    if (list.node().kind != DocKind::kArray)
      list.fail("expected a list of [x, y] or null, one per robot");
    for (std::size_t m = 0; m < list.node().items.size(); ++m) {
      const Value end = list.item(m);
      s->ends.push_back(end.node().kind == DocKind::kNull ? std::nullopt
                                                          : std::optional<Vec2>(end.point()));
    }
  }
  if (f.optional("transfer_points") != nullptr) {
    require_count_at_most(doc, f.required("transfer_points"), "transfer_points", kMaxRelays,
                          "points");
    s->transfer_points = f.points("transfer_points");
    if (s->transfer_points.empty()) {
      f.fail_at("transfer_points",
                "expected at least one point; leave the key out to allow "
                "handoffs anywhere");
    }
  }
}

// The version-4 keys (docs/formats.md): each obstacle a simple polygon, as written (its
// orientation is made counter-clockwise once it is known to be simple).
void read_obstacle_keys(const Document& doc, const Fields& f, Scenario* s) {
  if (const DocNode* list = f.optional("obstacles")) {
    if (list->kind != DocKind::kArray) {
      fail(doc, *list, "obstacles",
           "expected a list of polygons [[[x, y], ...], ...], got " + describe_value(*list));
    }
    require_count_at_most(doc, *list, "obstacles", kMaxObstacles, "obstacles");
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      const std::string key = index_key("obstacles", i);
      require_count_at_most(doc, list->items[i], key, kMaxPolygonVertices, "vertices");
      const std::vector<Vec2> polygon = Value(doc, list->items[i], key).points();
      if (const std::string problem = geometry::simplicity_problem(polygon); !problem.empty()) {
        fail(doc, list->items[i], key, "expected a simple polygon, but " + problem);
      }
      s->obstacles.push_back(geometry::counter_clockwise(polygon));
    }
  }
  f.read("robot_radius", &s->robot_radius, {0.0, kUnlimited, "m"});
  f.read("map_file", &s->map_file);
  f.read("map_cell", &s->map_cell, {0.0, kMaxExtent, "m"});
}

}  // namespace

std::string scenario_to_json(const Scenario& s) {
  Json j;
  j["format"] = "relayfleet-scenario";
  j["version"] = has_obstacle_keys(s) ? 4 : has_general_keys(s) ? 3 : s.has_limits() ? 2 : 1;
  j["world"] = s.world;
  j["seed"] = s.seed;
  j["workspace"] = points_json(s.workspace);
  if (s.has_depot) j["depot"] = point_json(s.depot);
  j["capacity"] = s.capacities.empty() ? Json(s.capacity) : Json(s.capacities);
  j["speed"] = s.speeds.empty() ? Json(s.speed) : Json(s.speeds);
  j["service_time"] = s.service_time;
  j["robots"] = points_json(s.robots);
  if (!s.ends.empty()) j["ends"] = ends_json(s.ends);
  j["goals"] = points_json(s.goals);
  if (!s.origins.empty()) j["origins"] = points_json(s.origins);
  if (!s.sizes.empty()) j["sizes"] = s.sizes;
  if (s.zone_kind == ZoneKind::kVoronoi) {
    j["zones"] = "voronoi";
  } else if (s.has_zones()) {
    Json zones = Json::array();
    for (const Zone& z : s.zones)
      zones.push_back({{"polygon", points_json(z.polygon)}, {"robots", z.robots}});
    j["zones"] = zones;
  }
  if (!s.range.empty()) {
    const bool same =
        std::all_of(s.range.begin(), s.range.end(), [&](double r) { return r == s.range[0]; });
    j["range"] = same ? Json(s.range[0]) : Json(s.range);
  }
  if (s.deadline < kUnlimited) j["deadline"] = s.deadline;
  if (!s.transfer_points.empty()) j["transfer_points"] = points_json(s.transfer_points);
  // Walls and shelves (version 4), each only when used.
  if (!s.obstacles.empty()) {
    Json obstacles = Json::array();
    for (const std::vector<Vec2>& o : s.obstacles) obstacles.push_back(points_json(o));
    j["obstacles"] = obstacles;
  }
  if (s.robot_radius != 0.0) j["robot_radius"] = s.robot_radius;
  if (!s.map_file.empty()) j["map_file"] = s.map_file;
  if (s.map_cell != 0.0) j["map_cell"] = s.map_cell;
  return to_json_text(j);
}

void check_format(const Document& doc, const std::string& format, int max_version) {
  const Fields f = Fields::any_keys(doc, doc.root, "");
  const Value fmt = f.value("format");
  if (fmt.text() != format) {
    fmt.fail("expected \"" + format + "\", got \"" + fmt.node().text + "\"");
  }
  const Value ver = f.value("version");
  const long long v = ver.integer();
  if (v < 1 || v > max_version) {
    ver.fail("this relayfleet reads " + format + " versions 1 to " + std::to_string(max_version) +
             ", the file has version " + std::to_string(v));
  }
}

Scenario scenario_from_doc(const Document& doc) {
  check_format(doc, "relayfleet-scenario", kScenarioVersion);
  const Fields f(
      doc, doc.root, "",
      {"format",    "version",      "world",        "seed",    "workspace", "depot",
       "capacity",  "speed",        "service_time", "robots",  "goals",     "zones",
       "range",     "deadline",     "origins",      "sizes",   "ends",      "transfer_points",
       "obstacles", "robot_radius", "map_file",     "map_cell"});
  const long long version = f.integer("version");
  const std::string says = "; this file says version " + std::to_string(version);
  if (version < 2) {
    for (const char* key : {"zones", "range", "deadline"}) {
      f.forbid(key, std::string("'") + key + "' is a version-2 key" + says);
    }
  }
  if (version < 3) {
    for (const char* key : kVersion3Keys) {
      f.forbid(key, std::string("'") + key + "' is a version-3 key" + says);
    }
    for (const char* key : {"capacity", "speed"}) {
      if (is_list(f, key))
        f.fail_at(key, std::string("one ") + key + " per robot is version 3" + says);
    }
  }
  if (version < 4) {
    for (const char* key : kVersion4Keys) {
      f.forbid(key, std::string("'") + key + "' is a version-4 key" + says);
    }
  }
  Scenario s;
  f.read("world", &s.world);
  f.read("seed", &s.seed);
  // Counts first, so that an absurd list is refused before its elements are read.
  require_count_at_most(doc, f.required("workspace"), "workspace", kMaxPolygonVertices, "vertices");
  require_count_at_most(doc, f.required("robots"), "robots", kMaxRobots, "robots");
  require_count_at_most(doc, f.required("goals"), "goals", kMaxGoals, "goals");
  s.workspace = f.points("workspace");
  require_extent(doc, f.required("workspace"), "workspace", s.workspace);
  // From version 3 on the depot is optional, once every package has an origin.
  s.has_depot = version < 3 || f.optional("depot") != nullptr;
  if (s.has_depot) s.depot = f.point("depot");
  read_fleet_values(doc, f, &s);
  s.service_time = f.number("service_time");
  // Zero and negative values are reported by require_usable below, as for a sampled scenario.
  require_time_scales(doc, f, s.speeds.empty() ? s.speed : 0.0, s.service_time);
  s.robots = f.points("robots");
  s.goals = f.points("goals");
  read_general_keys(doc, f, &s);
  read_obstacle_keys(doc, f, &s);
  const world::ZoneSpec zones = read_zones(f, /*allow_grid=*/false);
  s.zone_kind = zones.mode == world::ZoneMode::kVoronoi ? ZoneKind::kVoronoi
                : zones.mode == world::ZoneMode::kNone  ? ZoneKind::kNone
                                                        : ZoneKind::kPolygons;
  // Voronoi cells need a convex workspace (find_scenario_problems refuses them in any other);
  // zone polygons do not.
  if (zones.mode != world::ZoneMode::kVoronoi || geometry::is_convex(s.workspace)) {
    s.zones = limits::resolve_zones(zones, s.robots, geometry::counter_clockwise(s.workspace));
  }
  s.range = read_scenario_range(f, s.fleet_size());
  s.deadline = read_deadline(f);
  require_usable(s, &doc, doc.file);
  return s;
}

void require_time_scales(const Document& doc, const Fields& f, double speed, double service_time) {
  char text[128];
  if (speed > 0.0 && (speed < kMinSpeed || speed > kMaxSpeed)) {
    std::snprintf(text, sizeof text, "expected a speed in [%g, %g] m/s (the limit), got %g",
                  kMinSpeed, kMaxSpeed, speed);
    fail(doc, f.required("speed"), f.path_of("speed"), text);
  }
  if (service_time > kMaxServiceTime) {
    std::snprintf(text, sizeof text, "expected a service time <= %g s (the limit), got %g",
                  kMaxServiceTime, service_time);
    fail(doc, f.required("service_time"), f.path_of("service_time"), text);
  }
}

void require_extent(const Document& doc, const DocNode& node, const std::string& key,
                    const std::vector<Vec2>& vertices) {
  if (vertices.empty()) return;
  const geometry::Box box = geometry::bounding_box(vertices);
  const double extent = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  if (extent > kMaxExtent) {
    char text[96];
    std::snprintf(text, sizeof text, "workspace is %.6g m across, more than the limit of %.6g m",
                  extent, kMaxExtent);
    fail(doc, node, key, text);
  }
}

void require_usable(const Scenario& scenario, const Document* doc, const std::string& source) {
  const auto problems = find_scenario_problems(scenario);
  if (problems.empty()) return;
  const ScenarioProblem& p = problems.front();
  std::string detail = p.message;
  if (problems.size() > 1) detail += " (and " + std::to_string(problems.size() - 1) + " more)";
  if (doc != nullptr) throw InputError(locate(*doc, p.key), detail);
  throw InputError({source, 0, 0, p.key}, detail);
}

void require_servable(const Scenario& scenario, const Document* doc, const std::string& source) {
  const std::vector<limits::StrandedZone> stranded = limits::stranded_zones(scenario);
  if (stranded.empty()) return;
  const limits::StrandedZone& first = stranded.front();
  const std::string key = index_key("zones", static_cast<std::size_t>(first.zone));
  std::string detail = limits::stranded_reason(first) + "; no method can deliver them";
  if (stranded.size() > 1)
    detail += " (and " + std::to_string(stranded.size() - 1) + " more zones)";
  // A listed polygon is located at its entry; voronoi and grid zones at the key.
  if (doc != nullptr) throw InputError(locate(*doc, key), detail);
  throw InputError({source, 0, 0, key}, detail);
}

Scenario load_scenario_file(const std::string& path) {
  return scenario_from_doc(load_json_file(path, kScenarioFileLimit));
}

}  // namespace relayfleet::io
