#include "planner/io/scenario_json.hpp"

#include <algorithm>
#include <cstdio>

#include "planner/geometry/polygon.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/text_file.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::io {

std::string scenario_to_json(const Scenario& s) {
  Json j;
  j["format"] = "relayfleet-scenario";
  j["version"] = s.has_limits() ? 2 : 1;
  j["world"] = s.world;
  j["seed"] = s.seed;
  j["workspace"] = points_json(s.workspace);
  j["depot"] = point_json(s.depot);
  j["capacity"] = s.capacity;
  j["speed"] = s.speed;
  j["service_time"] = s.service_time;
  j["robots"] = points_json(s.robots);
  j["goals"] = points_json(s.goals);
  if (s.zone_kind == ZoneKind::kVoronoi) {
    j["zones"] = "voronoi";
  } else if (s.has_zones()) {
    Json zones = Json::array();
    for (const Zone& z : s.zones) zones.push_back({{"polygon", points_json(z.polygon)}, {"robots", z.robots}});
    j["zones"] = zones;
  }
  if (!s.range.empty()) {
    const bool same = std::all_of(s.range.begin(), s.range.end(), [&](double r) { return r == s.range[0]; });
    j["range"] = same ? Json(s.range[0]) : Json(s.range);
  }
  if (s.deadline < kUnlimited) j["deadline"] = s.deadline;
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
  const Fields f(doc, doc.root, "",
                 {"format", "version", "world", "seed", "workspace", "depot", "capacity", "speed",
                  "service_time", "robots", "goals", "zones", "range", "deadline"});
  if (f.integer("version") < 2) {
    for (const char* key : {"zones", "range", "deadline"}) {
      f.forbid(key, std::string("'") + key + "' is a version-2 key; this file says version 1");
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
  s.depot = f.point("depot");
  s.capacity = static_cast<int>(f.integer("capacity", 1, kMaxCapacity));
  s.speed = f.number("speed");
  s.service_time = f.number("service_time");
  // Zero and negative values are reported by require_usable below, as for a sampled scenario.
  require_time_scales(doc, f, s.speed, s.service_time);
  s.robots = f.points("robots");
  s.goals = f.points("goals");
  const world::ZoneSpec zones = read_zones(f, /*allow_grid=*/false);
  s.zone_kind = zones.mode == world::ZoneMode::kVoronoi ? ZoneKind::kVoronoi
                : zones.mode == world::ZoneMode::kNone  ? ZoneKind::kNone
                                                        : ZoneKind::kPolygons;
  if (geometry::is_convex(s.workspace)) {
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
  if (stranded.size() > 1) detail += " (and " + std::to_string(stranded.size() - 1) + " more zones)";
  // A listed polygon is located at its entry; voronoi and grid zones at the key.
  if (doc != nullptr) throw InputError(locate(*doc, key), detail);
  throw InputError({source, 0, 0, key}, detail);
}

Scenario load_scenario_file(const std::string& path) {
  return scenario_from_doc(load_json_file(path, kScenarioFileLimit));
}

}  // namespace relayfleet::io
