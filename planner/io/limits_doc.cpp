#include "planner/io/limits_doc.hpp"

#include <algorithm>
#include <limits>

#include "planner/geometry/polygon.hpp"
#include "planner/io/input_limits.hpp"

namespace relayfleet::io {
namespace {

constexpr double kMaxMetres = 1e9;  // m; ranges and coordinates beyond this are refused as typos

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
    // Convexity and overlaps are rules of the scenario (limits::find_zone_problems), checked
    // once there and located back here by key.
    zone.polygon = geometry::counter_clockwise(z.points("polygon"));
    if (z.optional("robots") != nullptr) {
      zone.robots = z.integers("robots");
      for (std::size_t r = 0; r < zone.robots.size(); ++r) {
        if (zone.robots[r] < 0) z.value("robots").item(r).fail("expected a robot index >= 0");
      }
      ++with_robots;
    }
    spec.polygons.push_back(std::move(zone));
  }
  if (with_robots != 0 && with_robots != list.items.size()) {
    fail(doc, list, path,
         "expected 'robots' in every zone or in none (then each robot belongs to the zone it "
         "starts in)");
  }
  spec.robots_listed = with_robots != 0;
  return spec;
}

// A number > 0 and at most `max`, in `unit`.
constexpr Range positive(double max, const char* unit) { return {0.0, max, unit, true}; }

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
    const std::vector<int> cells = g.integers("grid");
    if (cells.size() != 2 || cells[0] < 1 || cells[1] < 1 || cells[0] * 1LL * cells[1] > 10000) {
      g.fail_at("grid", "expected [cols, rows], two integers >= 1 (at most 10,000 cells)");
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
    r.min = m.number("min", positive(kMaxMetres, "m"));
    r.max = m.number("max", positive(kMaxMetres, "m"));
    if (r.max < r.min) m.fail_at("max", "expected max >= min");
    return r;
  }
  r.min = r.max = f.number("range", positive(kMaxMetres, "m"));
  return r;
}

std::vector<double> read_scenario_range(const Fields& f, int robots) {
  const DocNode* node = f.optional("range");
  if (node == nullptr) return {};
  if (node->kind != DocKind::kArray) {
    return std::vector<double>(static_cast<std::size_t>(robots),
                               f.number("range", positive(kMaxMetres, "m")));
  }
  if (static_cast<int>(node->items.size()) != robots) {
    f.fail_at("range", "expected one number for the fleet or one per robot (" + std::to_string(robots) +
                           "), got a list of " + std::to_string(node->items.size()));
  }
  std::vector<double> range;
  const Value list = f.value("range");
  for (std::size_t i = 0; i < node->items.size(); ++i) {
    range.push_back(list.item(i).number(positive(kMaxMetres, "m")));
  }
  return range;
}

double read_deadline(const Fields& f) {
  const DocNode* node = f.optional("deadline");
  return node == nullptr ? kUnlimited : f.number("deadline", positive(1e12, "s"));
}

}  // namespace relayfleet::io
