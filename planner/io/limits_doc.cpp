#include "planner/io/limits_doc.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "planner/geometry/polygon.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::io {
namespace {

constexpr double kMaxMetres = 1e9;  // m; ranges and coordinates beyond this are refused as typos

// Zones may share edges, never area: the later of two overlapping polygons is refused.
void require_disjoint(const Document& doc, const DocNode& list, const std::string& path,
                      const std::vector<Zone>& zones) {
  for (std::size_t b = 1; b < zones.size(); ++b) {
    for (std::size_t a = 0; a < b; ++a) {
      const std::vector<Vec2> common = limits::clip_convex(zones[a].polygon, zones[b].polygon);
      const double area = common.size() >= 3 ? 0.5 * geometry::signed_area2(common) : 0.0;
      const double smaller = 0.5 * std::min(geometry::signed_area2(zones[a].polygon),
                                            geometry::signed_area2(zones[b].polygon));
      if (area > 1e-9 * smaller) {
        char amount[48];
        std::snprintf(amount, sizeof amount, "%.6g", area);
        const DocNode& zone = list.items[b];
        const DocNode* polygon = zone.find("polygon");
        fail(doc, polygon != nullptr ? *polygon : zone, index_key(path, b) + ".polygon",
             "overlaps " + index_key(path, a) + " (" + amount +
                 " m^2 in common); zones may share edges, not area");
      }
    }
  }
}

world::ZoneSpec read_polygons(const Document& doc, const DocNode& list, const std::string& path) {
  world::ZoneSpec spec;
  spec.mode = world::ZoneMode::kPolygons;
  if (list.items.empty()) fail(doc, list, path, "expected at least one zone polygon");
  require_count_at_most(doc, list, path, kMaxZones, "zones");
  std::size_t with_robots = 0;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const std::string key = index_key(path, i);
    const Fields z(doc, list.items[i], key, {"polygon", "robots"});
    Zone zone;
    const std::vector<Vec2> vertices = z.points("polygon");
    if (!geometry::is_convex(vertices)) {
      z.fail_at("polygon",
                "expected a convex polygon: at least 3 distinct vertices, positive area, every "
                "turn the same way");
    }
    zone.polygon = geometry::counter_clockwise(vertices);
    if (z.optional("robots") != nullptr) {
      zone.robots = z.integers("robots");
      for (std::size_t r = 0; r < zone.robots.size(); ++r) {
        if (zone.robots[r] < 0) {
          fail(doc, z.required("robots").items[r], index_key(z.path_of("robots"), r),
               "expected a robot index >= 0");
        }
      }
      ++with_robots;
    }
    spec.polygons.push_back(std::move(zone));
  }
  require_disjoint(doc, list, path, spec.polygons);
  if (with_robots != 0 && with_robots != list.items.size()) {
    fail(doc, list, path,
         "expected 'robots' in every zone or in none (then each robot belongs to the zone it "
         "starts in)");
  }
  spec.robots_listed = with_robots != 0;
  return spec;
}

// A number > 0 and at most `max`, in `unit`.
double positive(const Document& doc, const DocNode& node, const std::string& path, double max,
                const char* unit) {
  const std::string expected = std::string("expected a number > 0 (") + unit + "), got ";
  if (!is_number(node)) fail(doc, node, path, expected + describe_value(node));
  const double v = as_double(doc, node, path, -std::numeric_limits<double>::max(), max, unit);
  if (!(v > 0.0)) fail(doc, node, path, expected + describe_value(node));
  return v;
}

}  // namespace

world::ZoneSpec read_zones(const Fields& f, bool allow_grid) {
  world::ZoneSpec spec;
  const DocNode* node = f.optional("zones");
  if (node == nullptr) return spec;
  const Document& doc = f.doc();
  const std::string path = f.path_of("zones");
  if (node->kind == DocKind::kArray) return read_polygons(doc, *node, path);
  if (node->kind == DocKind::kObject && allow_grid) {
    const Fields g(doc, *node, path, {"grid"});
    const DocNode& grid = g.required("grid");
    const std::vector<int> cells = as_int_list(doc, grid, g.path_of("grid"));
    if (cells.size() != 2 || cells[0] < 1 || cells[1] < 1 || cells[0] * 1LL * cells[1] > 10000) {
      fail(doc, grid, g.path_of("grid"), "expected [cols, rows], two integers >= 1 (at most 10,000 cells)");
    }
    spec.mode = world::ZoneMode::kGrid;
    spec.cols = cells[0];
    spec.rows = cells[1];
    return spec;
  }
  const std::string word = node->kind == DocKind::kString ? node->text : "";
  if (word != "voronoi") {
    fail(doc, *node, path,
         std::string("expected voronoi") + (allow_grid ? ", {grid: [cols, rows]}" : "") +
             " or a list of zones {polygon, robots}, got " + describe_value(*node));
  }
  spec.mode = world::ZoneMode::kVoronoi;
  return spec;
}

world::RangeSpec read_world_range(const Fields& f) {
  world::RangeSpec r;
  const DocNode* node = f.optional("range");
  if (node == nullptr) return r;
  if (node->kind == DocKind::kObject) {
    const Fields m(f.doc(), *node, f.path_of("range"), {"min", "max"});
    r.min = positive(f.doc(), m.required("min"), m.path_of("min"), kMaxMetres, "m");
    r.max = positive(f.doc(), m.required("max"), m.path_of("max"), kMaxMetres, "m");
    if (r.max < r.min) m.fail_at("max", "expected max >= min");
    return r;
  }
  r.min = r.max = positive(f.doc(), *node, f.path_of("range"), kMaxMetres, "m");
  return r;
}

std::vector<double> read_scenario_range(const Fields& f, int robots) {
  const DocNode* node = f.optional("range");
  if (node == nullptr) return {};
  if (node->kind != DocKind::kArray) {
    return std::vector<double>(static_cast<std::size_t>(robots),
                               positive(f.doc(), *node, f.path_of("range"), kMaxMetres, "m"));
  }
  if (static_cast<int>(node->items.size()) != robots) {
    f.fail_at("range", "expected one number for the fleet or one per robot (" + std::to_string(robots) +
                           "), got a list of " + std::to_string(node->items.size()));
  }
  std::vector<double> range;
  for (std::size_t i = 0; i < node->items.size(); ++i) {
    range.push_back(positive(f.doc(), node->items[i], index_key(f.path_of("range"), i), kMaxMetres, "m"));
  }
  return range;
}

double read_deadline(const Fields& f) {
  const DocNode* node = f.optional("deadline");
  return node == nullptr ? kUnlimited : positive(f.doc(), *node, f.path_of("deadline"), 1e12, "s");
}

}  // namespace relayfleet::io
