// World YAML loader. The schema it accepts is documented key by key in docs/worlds.md.

#include "planner/io/world_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>
#include <vector>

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

std::string point_text(Vec2 p) { return "(" + number_text(p.x) + ", " + number_text(p.y) + ")"; }

void require_mapping(const Document& doc, const DocNode& node, const std::string& path,
                     const std::string& what) {
  if (node.kind != DocKind::kObject) {
    fail(doc, node, path, "expected a mapping (" + what + "), got " + describe_value(node));
  }
}

int integer_at_least(const Document& doc, const DocNode& node, const std::string& path,
                     long long min) {
  const long long v = as_integer(doc, node, path);
  if (v < min || v > std::numeric_limits<int>::max()) {
    fail(doc, node, path,
         "expected an integer >= " + std::to_string(min) + ", got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

double positive(const Document& doc, const DocNode& node, const std::string& path,
                const std::string& unit) {
  const double v = as_double(doc, node, path);
  if (!(v > 0.0))
    fail(doc, node, path, "expected a number > 0 (" + unit + "), got " + number_text(v));
  return v;
}

Placement placement_of(const Document& doc, const DocNode& node, const std::string& path,
                       const std::vector<std::string>& allowed) {
  const std::string name = as_string(doc, node, path);
  if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) {
    if (name == "uniform") return Placement::kUniform;
    if (name == "clustered") return Placement::kClustered;
    return Placement::kExplicit;
  }
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  std::string message = "unknown placement '" + name + "'";
  const std::string near = suggest(name, allowed);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  fail(doc, node, path, message + "; expected one of: " + list);
}

// The workspace, counter-clockwise, as its points are checked against.
struct Region {
  std::vector<Vec2> ccw;
  double tolerance = 0.0;  // m, the same boundary allowance as find_scenario_problems
};

void require_inside(const Document& doc, const DocNode& node, const std::string& path,
                    const Region& region, Vec2 p) {
  if (!geometry::convex_contains(region.ccw, p, region.tolerance)) {
    fail(doc, node, path, "point " + point_text(p) + " lies outside the workspace");
  }
}

// Reads a list of points that must lie inside the workspace.
std::vector<Vec2> points_inside(const Document& doc, const DocNode& node, const std::string& path,
                                const Region& region) {
  std::vector<Vec2> points = as_points(doc, node, path);
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_inside(doc, node.items[i], index_key(path, i), region, points[i]);
  }
  return points;
}

Region load_workspace(const Document& doc, const DocNode& node) {
  require_mapping(doc, node, "workspace", "rectangle or polygon");
  Fields f(doc, node, "workspace", {"rectangle", "polygon"});
  const DocNode* rectangle = f.optional("rectangle");
  const DocNode* polygon = f.optional("polygon");
  if ((rectangle == nullptr) == (polygon == nullptr)) {
    fail(doc, node, "workspace", "expected exactly one of 'rectangle' or 'polygon'");
  }
  std::vector<Vec2> vertices;
  if (rectangle != nullptr) {
    const std::string path = f.path_of("rectangle");
    require_mapping(doc, *rectangle, path, "width, height and optional origin");
    Fields r(doc, *rectangle, path, {"width", "height", "origin"});
    const double width = positive(doc, r.required("width"), r.path_of("width"), "m");
    const double height = positive(doc, r.required("height"), r.path_of("height"), "m");
    Vec2 o;
    if (const DocNode* origin = r.optional("origin"))
      o = as_point(doc, *origin, r.path_of("origin"));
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
    vertices = as_points(doc, *polygon, f.path_of("polygon"));
    require_extent(doc, *polygon, f.path_of("polygon"), vertices);
    if (!geometry::is_convex(vertices)) {
      fail(doc, *polygon, f.path_of("polygon"),
           "expected a convex polygon: at least 3 distinct vertices, positive area, every turn "
           "the same way (clockwise or counter-clockwise)");
    }
  }
  Region region;
  region.ccw = geometry::counter_clockwise(vertices);
  const geometry::Box box = geometry::bounding_box(region.ccw);
  region.tolerance = 1e-9 * std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  return region;
}

world::DepotSpec load_depot(const Document& doc, const DocNode& node, const Region& region) {
  require_mapping(doc, node, "depot", "position, or placement: uniform");
  Fields f(doc, node, "depot", {"placement", "position"});
  world::DepotSpec depot;
  if (const DocNode* p = f.optional("placement")) {
    depot.placement = placement_of(doc, *p, f.path_of("placement"), {"explicit", "uniform"});
  }
  if (depot.placement == Placement::kUniform) {
    f.forbid("position", "applies only when 'depot.placement' is explicit (here it is uniform)");
    return depot;
  }
  const DocNode& position = f.required("position");
  depot.position = as_point(doc, position, f.path_of("position"));
  require_inside(doc, position, f.path_of("position"), region, depot.position);
  return depot;
}

// Explicit positions: inside, agreeing with `count` when both are given; goals pairwise
// distinct (a package is known by its goal), robots may share a start (a charging bay).
void load_explicit(const Document& doc, const Fields& f, const std::string& key,
                   const Region& region, world::PointSpec* spec) {
  const DocNode& list = f.required("positions");
  const std::string path = f.path_of("positions");
  require_count_at_most(doc, list, path, key == "robots" ? kMaxRobots : kMaxGoals, key);
  spec->positions = points_inside(doc, list, path, region);
  std::map<std::pair<double, double>, std::size_t> seen;
  for (std::size_t i = 0; key == "goals" && i < spec->positions.size(); ++i) {
    const Vec2 p = spec->positions[i];
    const auto [it, fresh] = seen.emplace(std::make_pair(p.x, p.y), i);
    if (!fresh) {
      fail(doc, list.items[i], index_key(path, i),
           "repeats " + index_key(path, it->second) + "; " + key + " must be distinct");
    }
  }
  if (key == "robots" && spec->positions.empty()) {
    fail(doc, list, path, "expected at least one robot position");
  }
  spec->count = static_cast<int>(spec->positions.size());
  if (const DocNode* count = f.optional("count")) {
    const long long n = as_integer(doc, *count, f.path_of("count"));
    if (n != spec->count) {
      fail(doc, *count, f.path_of("count"),
           "expected " + std::to_string(spec->count) + " (the number of positions listed), got " +
               std::to_string(n));
    }
  }
}

// Clustered: a spread, and cluster centres drawn (clusters) or fixed (centres), or both agreeing.
void load_clustered(const Document& doc, const DocNode& node, const Fields& f, const Region& region,
                    world::PointSpec* spec) {
  spec->spread = positive(doc, f.required("spread"), f.path_of("spread"), "m");
  const DocNode* clusters = f.optional("clusters");
  const DocNode* centres = f.optional("centres");
  if (clusters == nullptr && centres == nullptr) {
    fail(doc, node, f.path_of("clusters"),
         "expected 'clusters' (how many centres to draw) or 'centres' (fixed centres)");
  }
  if (centres != nullptr) {
    spec->centres = points_inside(doc, *centres, f.path_of("centres"), region);
    if (spec->centres.empty())
      fail(doc, *centres, f.path_of("centres"), "expected at least one centre");
  }
  if (clusters != nullptr) {
    spec->clusters = integer_at_least(doc, *clusters, f.path_of("clusters"), 1);
    if (spec->clusters > kMaxGoals) {
      fail(doc, *clusters, f.path_of("clusters"),
           std::to_string(spec->clusters) + " clusters, more than the limit of " +
               std::to_string(kMaxGoals));
    }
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
  require_mapping(doc, node, key, "placement, count, ...");
  Fields f(doc, node, key, {"placement", "count", "clusters", "spread", "centres", "positions"});
  world::PointSpec spec;
  if (const DocNode* p = f.optional("placement")) {
    spec.placement =
        placement_of(doc, *p, f.path_of("placement"), {"uniform", "clustered", "explicit"});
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
    load_explicit(doc, f, key, region, &spec);
    return spec;
  }
  const DocNode& count = f.required("count");
  spec.count = integer_at_least(doc, count, f.path_of("count"), key == "robots" ? 1 : 0);
  const long long max = key == "robots" ? kMaxRobots : kMaxGoals;
  if (spec.count > max) {
    fail(
        doc, count, f.path_of("count"),
        std::to_string(spec.count) + " " + key + ", more than the limit of " + std::to_string(max));
  }
  if (spec.placement == Placement::kClustered) load_clustered(doc, node, f, region, &spec);
  return spec;
}

}  // namespace

world::World load_world(const Document& doc) {
  require_mapping(doc, doc.root, "", "a world: name, workspace, depot, robots, goals, ...");
  Fields f(doc, doc.root, "",
           {"name", "description", "workspace", "depot", "robots", "goals", "capacity", "speed",
            "service_time", "zones", "range", "deadline"});
  world::World w;
  w.source = doc.file;
  const DocNode& name = f.required("name");
  w.name = as_string(doc, name, "name");
  if (w.name.empty()) fail(doc, name, "name", "expected a non-empty world name");
  if (const DocNode* d = f.optional("description"))
    w.description = as_string(doc, *d, "description");

  const Region region = load_workspace(doc, f.required("workspace"));
  w.workspace = region.ccw;
  w.depot = load_depot(doc, f.required("depot"), region);
  w.robots = load_points(doc, f.required("robots"), "robots", region);
  w.goals = load_points(doc, f.required("goals"), "goals", region);

  w.capacity = integer_at_least(doc, f.required("capacity"), "capacity", 1);
  w.speed = positive(doc, f.required("speed"), "speed", "m/s");
  const DocNode& service = f.required("service_time");
  w.service_time = as_double(doc, service, "service_time");
  if (!(w.service_time >= 0.0)) {
    fail(doc, service, "service_time",
         "expected a number >= 0 (s), got " + number_text(w.service_time));
  }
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

}  // namespace relayfleet::io
