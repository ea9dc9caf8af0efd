// Point-set readers of world YAML (planner/io/world_points.hpp); schema in docs/worlds.md.

#include "planner/io/world_points.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/core/point_text.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_obstacles.hpp"
#include "planner/world/free_points.hpp"

namespace relayfleet::io {
namespace {

using world::Placement;

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

constexpr Range kPositiveMetres{0.0, kUnlimited, "m", /*above_min=*/true};

// Inside the workspace's outline (cluster centres need not lie in free space).
bool inside(const Region& region, Vec2 p) {
  if (region.free) return geometry::polygon_contains(region.ccw, p, region.tolerance);
  return geometry::convex_contains(region.ccw, p, region.tolerance);
}

// Fixed cluster centres: a world rule (a scenario has none), with the scenario's message.
std::vector<Vec2> centres_inside(const Fields& f, const Region& region) {
  std::vector<Vec2> points = f.points("centres");
  const DocNode& list = f.required("centres");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!inside(region, points[i])) {
      fail(f.doc(), list.items[i], index_key(f.path_of("centres"), i),
           "point " + point_text(points[i]) + " lies outside the workspace");
    }
  }
  return points;
}

// Explicit positions, agreeing with `count` when both are given. Being inside the workspace
// and distinct goals are rules of the scenario, located back here by world_key.
void load_explicit(const Fields& f, const PointSetRules& rules, world::PointSpec* spec) {
  const DocNode& list = f.required("positions");
  const std::string path = f.path_of("positions");
  require_count_at_most(f.doc(), list, path, rules.max_count, rules.noun);
  spec->positions = f.points("positions");
  if (rules.min_count > 0 && spec->positions.empty()) {
    fail(f.doc(), list, path, "expected at least one robot position");
  }
  spec->count = static_cast<int>(spec->positions.size());
  if (!rules.counted) return;
  if (const auto count = f.find("count")) {
    const long long n = count->integer();
    if (n != spec->count) {
      count->fail("expected " + std::to_string(spec->count) +
                  " (the number of positions listed), got " + std::to_string(n));
    }
  }
}

// Clustered: a spread, and cluster centres drawn (clusters) or fixed (centres), or both agreeing.
void load_clustered(const Fields& f, const Region& region, world::PointSpec* spec) {
  const Document& doc = f.doc();
  spec->spread = f.number("spread", kPositiveMetres);
  const DocNode* clusters = f.optional("clusters");
  const DocNode* centres = f.optional("centres");
  if (clusters == nullptr && centres == nullptr) {
    fail(doc, f.node(), f.path_of("clusters"),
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

// {from, to, count: [cols, rows]}: cols x rows points evenly spaced, row by row from `from`.
std::vector<Vec2> read_grid(const Fields& f) {
  const Fields g(f.doc(), f.required("grid"), f.path_of("grid"), {"from", "to", "count"});
  const Vec2 from = g.point("from");
  const Vec2 to = g.point("to");
  const std::vector<int> count = g.integers("count");
  if (count.size() != 2 || count[0] < 1 || count[1] < 1 ||
      count[0] * 1LL * count[1] > kMaxPointList) {
    g.fail_at("count", "expected [cols, rows], two integers >= 1 (at most " +
                           std::to_string(kMaxPointList) + " points)");
  }
  // One column (or row) lies at from.x (from.y).
  const auto step = [](double a, double b, int i, int n) {
    return n == 1 ? a : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  };
  std::vector<Vec2> points;
  for (int r = 0; r < count[1]; ++r) {
    for (int c = 0; c < count[0]; ++c) {
      points.push_back({step(from.x, to.x, c, count[0]), step(from.y, to.y, r, count[1])});
    }
  }
  return points;
}

}  // namespace

Placement placement_of(const Fields& f, const std::vector<std::string>& allowed) {
  const std::string name = f.choice("placement", allowed);
  if (name == "uniform") return Placement::kUniform;
  if (name == "clustered") return Placement::kClustered;
  if (name == "shelf_faces") return Placement::kShelfFaces;
  return Placement::kExplicit;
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
  return region_of(vertices);
}

Region region_of(const std::vector<Vec2>& workspace) {
  Region region;
  region.ccw = geometry::counter_clockwise(workspace);
  const geometry::Box box = geometry::bounding_box(region.ccw);
  region.tolerance = 1e-9 * std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  return region;
}

std::string point_problem(const Region& region, Vec2 p) {
  if (region.free) return world::free_point_problem(*region.free, p, region.tolerance);
  if (inside(region, p)) return "";
  return "point " + point_text(p) + " lies outside the workspace";
}

const std::vector<std::string>& point_set_keys() {
  static const std::vector<std::string> keys = {"count",     "clusters", "spread",  "centres",
                                                "positions", "offset",   "spacing", "walls"};
  return keys;
}

world::PointSpec read_point_spec(const Fields& f, Placement placement, const PointSetRules& rules,
                                 const Region& region) {
  world::PointSpec spec;
  spec.placement = placement;
  const std::string here = std::string(" (here it is ") + world::to_string(placement) + ")";
  const std::string placement_key = "'" + f.path_of("placement") + "'";
  if (placement != Placement::kClustered) {
    for (const char* k : {"clusters", "spread", "centres"}) {
      f.forbid(k, "applies only when " + placement_key + " is clustered" + here);
    }
  }
  if (placement != Placement::kExplicit) {
    f.forbid("positions", "applies only when " + placement_key + " is explicit" + here);
  }
  if (placement != Placement::kShelfFaces) {
    for (const char* k : {"offset", "spacing", "walls"}) {
      f.forbid(k, "applies only when " + placement_key + " is shelf_faces" + here);
    }
  }
  if (placement == Placement::kExplicit) {
    load_explicit(f, rules, &spec);
    return spec;
  }
  if (rules.counted) {
    const long long count = f.integer("count", rules.min_count);
    if (count > rules.max_count) {
      f.fail_at("count", std::to_string(count) + " " + rules.noun + ", more than the limit of " +
                             std::to_string(rules.max_count));
    }
    spec.count = static_cast<int>(count);
  }
  if (placement == Placement::kClustered) load_clustered(f, region, &spec);
  if (placement == Placement::kShelfFaces) read_face_keys(f, region, &spec);
  return spec;
}

std::vector<Vec2> read_fixed_points(const Fields& f, const std::string& key, const Region& region) {
  const DocNode& node = f.required(key);
  const std::string path = f.path_of(key);
  if (node.kind == DocKind::kArray) {
    const std::vector<Vec2> points = f.points(key);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (const std::string problem = point_problem(region, points[i]); !problem.empty()) {
        fail(f.doc(), node.items[i], index_key(path, i), problem);
      }
    }
    return points;
  }
  if (node.kind != DocKind::kObject) {
    fail(f.doc(), node, path,
         "expected a list of points [[x, y], ...] or {grid: {from: [x, y], to: [x, y], count: "
         "[cols, rows]}}, got " +
             describe_value(node));
  }
  const Fields g(f.doc(), node, path, {"grid"});
  const std::vector<Vec2> points = read_grid(g);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (const std::string problem = point_problem(region, points[i]); !problem.empty()) {
      const std::string which = "point " + std::to_string(i) + " of the grid";
      g.fail_at("grid", region.free ? which + ": " + problem
                                    : which + ", " + point_text(points[i]) +
                                          ", lies outside the workspace");
    }
  }
  return points;
}

}  // namespace relayfleet::io
