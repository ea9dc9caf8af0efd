// World YAML loader. The schema it accepts is documented key by key in docs/worlds.md.

#include "planner/io/world_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "planner/core/point_text.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"

namespace relayfleet::io {
namespace {

using world::Placement;

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

constexpr Range kPositiveMetres{0.0, kUnlimited, "m", /*above_min=*/true};

// The placement named at `placement`, one of `allowed`.
Placement placement_of(const Fields& f, const std::vector<std::string>& allowed) {
  const std::string name = f.choice("placement", allowed);
  if (name == "uniform") return Placement::kUniform;
  if (name == "clustered") return Placement::kClustered;
  return Placement::kExplicit;
}

// The workspace, counter-clockwise, as its points are checked against.
struct Region {
  std::vector<Vec2> ccw;
  double tolerance = 0.0;  // m, the same boundary allowance as find_scenario_problems
};

// Fixed cluster centres: a world rule (a scenario has none), with the scenario's message.
std::vector<Vec2> centres_inside(const Fields& f, const Region& region) {
  std::vector<Vec2> points = f.points("centres");
  const DocNode& list = f.required("centres");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!geometry::convex_contains(region.ccw, points[i], region.tolerance)) {
      fail(f.doc(), list.items[i], index_key(f.path_of("centres"), i),
           "point " + point_text(points[i]) + " lies outside the workspace");
    }
  }
  return points;
}

Region load_workspace(const Document& doc, const DocNode& node) {
  Fields f(doc, node, "workspace", {"rectangle", "polygon"});
  const DocNode* rectangle = f.optional("rectangle");
  const DocNode* polygon = f.optional("polygon");
  if ((rectangle == nullptr) == (polygon == nullptr)) {
    fail(doc, node, "workspace", "expected exactly one of 'rectangle' or 'polygon'");
  }
  std::vector<Vec2> vertices;
  if (rectangle != nullptr) {
    const std::string path = f.path_of("rectangle");
    Fields r(doc, *rectangle, path, {"width", "height", "origin"});
    const double width = r.number("width", kPositiveMetres);
    const double height = r.number("height", kPositiveMetres);
    Vec2 o;
    if (const auto origin = r.find("origin")) o = origin->point();
    vertices = {o, {o.x + width, o.y}, {o.x + width, o.y + height}, {o.x, o.y + height}};
    require_extent(doc, *rectangle, path, vertices);
    for (const Vec2& v : vertices) {
      if (std::abs(v.x) > kMaxCoordinate || std::abs(v.y) > kMaxCoordinate) {
        fail(doc, *rectangle, path,
             "corner " + point_text(v) + " lies beyond +-" + number_text(kMaxCoordinate) +
                 " m (the limit for coordinates)");
      }
    }
  } else {
    require_count_at_most(doc, *polygon, f.path_of("polygon"), kMaxPolygonVertices, "vertices");
    vertices = f.points("polygon");
    require_extent(doc, *polygon, f.path_of("polygon"), vertices);
    if (const std::string problem = workspace_problem(vertices); !problem.empty()) {
      fail(doc, *polygon, f.path_of("polygon"), problem);
    }
  }
  Region region;
  region.ccw = geometry::counter_clockwise(vertices);
  const geometry::Box box = geometry::bounding_box(region.ccw);
  region.tolerance = 1e-9 * std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  return region;
}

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

// Explicit positions, agreeing with `count` when both are given. Being inside the workspace
// and distinct goals are rules of the scenario, located back here by world_key.
void load_explicit(const Document& doc, const Fields& f, const std::string& key,
                   world::PointSpec* spec) {
  const DocNode& list = f.required("positions");
  const std::string path = f.path_of("positions");
  require_count_at_most(doc, list, path, key == "robots" ? kMaxRobots : kMaxGoals, key);
  spec->positions = f.points("positions");
  if (key == "robots" && spec->positions.empty()) {
    fail(doc, list, path, "expected at least one robot position");
  }
  spec->count = static_cast<int>(spec->positions.size());
  if (const auto count = f.find("count")) {
    const long long n = count->integer();
    if (n != spec->count) {
      count->fail("expected " + std::to_string(spec->count) +
                  " (the number of positions listed), got " + std::to_string(n));
    }
  }
}

// Clustered: a spread, and cluster centres drawn (clusters) or fixed (centres), or both agreeing.
void load_clustered(const Document& doc, const DocNode& node, const Fields& f, const Region& region,
                    world::PointSpec* spec) {
  spec->spread = f.number("spread", kPositiveMetres);
  const DocNode* clusters = f.optional("clusters");
  const DocNode* centres = f.optional("centres");
  if (clusters == nullptr && centres == nullptr) {
    fail(doc, node, f.path_of("clusters"),
         "expected 'clusters' (how many centres to draw) or 'centres' (fixed centres)");
  }
  if (centres != nullptr) {
    spec->centres = centres_inside(f, region);
    if (spec->centres.empty())
      fail(doc, *centres, f.path_of("centres"), "expected at least one centre");
  }
  if (clusters != nullptr) {
    const long long n = f.integer("clusters", 1);
    if (n > kMaxGoals) {
      f.fail_at("clusters", std::to_string(n) + " clusters, more than the limit of " +
                                std::to_string(kMaxGoals));
    }
    spec->clusters = static_cast<int>(n);
    if (centres != nullptr && spec->clusters != static_cast<int>(spec->centres.size())) {
      fail(doc, *clusters, f.path_of("clusters"),
           "expected " + std::to_string(spec->centres.size()) +
               " (the number of centres listed), got " + std::to_string(spec->clusters));
    }
  } else {
    spec->clusters = static_cast<int>(spec->centres.size());
  }
}

// robots or goals.
world::PointSpec load_points(const Document& doc, const DocNode& node, const std::string& key,
                             const Region& region) {
  Fields f(doc, node, key, {"placement", "count", "clusters", "spread", "centres", "positions"});
  world::PointSpec spec;
  if (f.optional("placement") != nullptr) {
    spec.placement = placement_of(f, {"uniform", "clustered", "explicit"});
  }
  const std::string here = std::string(" (here it is ") + world::to_string(spec.placement) + ")";
  const std::string placement_key = "'" + f.path_of("placement") + "'";
  if (spec.placement != Placement::kClustered) {
    for (const char* k : {"clusters", "spread", "centres"}) {
      f.forbid(k, "applies only when " + placement_key + " is clustered" + here);
    }
  }
  if (spec.placement != Placement::kExplicit) {
    f.forbid("positions", "applies only when " + placement_key + " is explicit" + here);
  }
  if (spec.placement == Placement::kExplicit) {
    load_explicit(doc, f, key, &spec);
    return spec;
  }
  const long long count = f.integer("count", key == "robots" ? 1 : 0);
  const long long max = key == "robots" ? kMaxRobots : kMaxGoals;
  if (count > max) {
    f.fail_at("count", std::to_string(count) + " " + key + ", more than the limit of " +
                           std::to_string(max));
  }
  spec.count = static_cast<int>(count);
  if (spec.placement == Placement::kClustered) load_clustered(doc, node, f, region, &spec);
  return spec;
}

}  // namespace

world::World load_world(const Document& doc) {
  Fields f(doc, doc.root, "",
           {"name", "description", "workspace", "depot", "robots", "goals", "capacity", "speed",
            "service_time", "zones", "range", "deadline"});
  world::World w;
  w.source = doc.file;
  w.name = f.text("name");
  if (w.name.empty()) f.fail_at("name", "expected a non-empty world name");
  f.read("description", &w.description);

  const Region region = load_workspace(doc, f.required("workspace"));
  w.workspace = region.ccw;
  w.depot = load_depot(doc, f.required("depot"));
  w.robots = load_points(doc, f.required("robots"), "robots", region);
  w.goals = load_points(doc, f.required("goals"), "goals", region);

  w.capacity = static_cast<int>(f.integer("capacity", 1, kMaxCapacity));
  w.speed = f.number("speed", {0.0, kUnlimited, "m/s", /*above_min=*/true});
  w.service_time = f.number("service_time", {0.0, kUnlimited, "s"});
  require_time_scales(doc, f, w.speed, w.service_time);
  w.zones = read_zones(f, /*allow_grid=*/true);
  w.range = read_world_range(f);
  w.deadline = read_deadline(f);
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
