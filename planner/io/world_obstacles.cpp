// World keys of walls and shelves (planner/io/world_obstacles.hpp); schema in docs/worlds.md.

#include "planner/io/world_obstacles.hpp"

#include <algorithm>
#include <filesystem>

#include "planner/geometry/grid_rectangles.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/grid_map.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/scenario_json.hpp"

namespace relayfleet::io {
namespace {

constexpr Range kPositiveMetres{0.0, kUnlimited, "m", /*above_min=*/true};

// The map's path as the process opens it: relative to the folder of the world file.
std::string map_path(const std::string& world_file, const std::string& map_file) {
  const std::filesystem::path file(map_file);
  if (file.is_absolute()) return map_file;
  return (std::filesystem::path(world_file).parent_path() / file).lexically_normal().string();
}

// {box: [[x0, y0], [x1, y1]]}: the rectangle with those opposite corners.
std::vector<Vec2> read_box(const Document& doc, const DocNode& node, const std::string& path) {
  const Fields f(doc, node, path, {"box"});
  const std::vector<Vec2> corners = f.points("box");
  if (corners.size() != 2) {
    f.fail_at("box", "expected two opposite corners [[x0, y0], [x1, y1]], got " +
                         std::to_string(corners.size()) + " points");
  }
  const double x0 = std::min(corners[0].x, corners[1].x), x1 = std::max(corners[0].x, corners[1].x);
  const double y0 = std::min(corners[0].y, corners[1].y), y1 = std::max(corners[0].y, corners[1].y);
  if (!(x1 > x0) || !(y1 > y0))
    f.fail_at("box", "expected a rectangle of positive width and height");
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace

WorldMap read_map(const Fields& root) {
  const Document& doc = root.doc();
  const Fields f(doc, root.required("map"), root.path_of("map"), {"file", "cell"});
  WorldMap map;
  map.file = f.text("file");
  if (map.file.empty()) f.fail_at("file", "expected the path of a grid map file");
  map.cell = f.number("cell", kPositiveMetres);
  GridMap grid;
  try {
    grid = load_grid_map_file(map_path(doc.file, map.file));
  } catch (const InputError& e) {
    if (e.where().line > 0) throw;  // the map's own syntax: its file, line and column
    const Value file = f.value("file");
    file.fail("cannot read the map '" + map.file + "' (looked for " + map_path(doc.file, map.file) +
              ", relative to the world file's folder): " + e.detail());
  }
  const double width = grid.width * map.cell, height = grid.height * map.cell;
  if (width > kMaxExtent || height > kMaxExtent) {
    f.fail_at("cell", "the map is " + std::to_string(grid.width) + " x " +
                          std::to_string(grid.height) + " cells; at this cell it is wider than " +
                          "the limit of 1e+07 m");
  }
  map.outline = {{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}};
  map.rectangles = geometry::blocked_rectangles(grid.blocked, grid.width, grid.height, map.cell);
  if (static_cast<long long>(map.rectangles.size()) > kMaxObstacles) {
    f.fail_at("file", "the map's blocked cells make " + std::to_string(map.rectangles.size()) +
                          " rectangles, more than the limit of " + std::to_string(kMaxObstacles) +
                          " obstacles");
  }
  return map;
}

std::vector<std::vector<Vec2>> read_obstacles(const Fields& f) {
  const Document& doc = f.doc();
  const DocNode& list = f.required("obstacles");
  const std::string path = f.path_of("obstacles");
  if (list.kind != DocKind::kArray) {
    fail(doc, list, path,
         "expected a list of polygons [[[x, y], ...], ...] or boxes {box: [[x0, y0], [x1, y1]]}, "
         "got " +
             describe_value(list));
  }
  require_count_at_most(doc, list, path, kMaxObstacles, "obstacles");
  std::vector<std::vector<Vec2>> obstacles;
  obstacles.reserve(list.items.size());
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const DocNode& item = list.items[i];
    const std::string key = index_key(path, i);
    if (item.kind == DocKind::kObject) {
      obstacles.push_back(read_box(doc, item, key));
      continue;
    }
    require_count_at_most(doc, item, key, kMaxPolygonVertices, "vertices");
    const std::vector<Vec2> polygon = Value(doc, item, key).points();
    if (const std::string problem = geometry::simplicity_problem(polygon); !problem.empty()) {
      fail(doc, item, key, "expected a simple polygon, but " + problem);
    }
    obstacles.push_back(geometry::counter_clockwise(polygon));
  }
  return obstacles;
}

double read_robot_radius(const Fields& f, bool walled) {
  double radius = walled ? kDefaultRobotRadius : 0.0;
  f.read("robot_radius", &radius, {0.0, kUnlimited, "m"});
  return radius;
}

void read_face_keys(const Fields& f, const Region& region, world::PointSpec* spec) {
  if (!region.free || region.obstacles == 0) {
    f.fail_at("placement", "shelf_faces needs obstacles: give the world 'obstacles' or a 'map'");
  }
  const bool map = region.map_cell > 0.0;
  const std::string need = " (without a map there is no cell to default to)";
  if (!map && f.optional("offset") == nullptr) {
    f.fail_at("offset", "missing required key 'offset' (m, from an obstacle's edge)" + need);
  }
  if (!map && f.optional("spacing") == nullptr) {
    f.fail_at("spacing", "missing required key 'spacing' (m, between faces along an edge)" + need);
  }
  spec->face_offset = region.map_cell / 2.0;
  spec->face_spacing = region.map_cell;
  f.read("offset", &spec->face_offset, kPositiveMetres);
  f.read("spacing", &spec->face_spacing, kPositiveMetres);
  f.read("walls", &spec->faces_of_walls);
}

}  // namespace relayfleet::io
