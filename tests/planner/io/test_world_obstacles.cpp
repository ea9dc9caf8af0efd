// World YAML with walls and shelves (planner/io/world_obstacles.cpp, docs/worlds.md "Obstacles
// and grid maps"): obstacles, grid maps and the robot radius, their errors at line and column,
// and points refused where no robot fits.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/world/free_points.hpp"
#include "planner/world/world.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/world_errors.hpp"

namespace relayfleet::io {
namespace {

namespace fs = std::filesystem;
using testing::require_world_error;

world::World load_text(const std::string& yaml) {
  return load_world(parse_yaml(yaml, "inline.yaml"));
}

// kInlineWorld (100 m x 80 m) with one 10 m square shelf at [10, 20] x [10, 20], appended as
// line 9; `more` follows on line 10.
std::string with_shelf(const std::string& more = "") {
  return testing::kInlineWorld + "obstacles: [[[10, 10], [20, 10], [20, 20], [10, 20]]]\n" + more;
}

// kInlineWorld with line `prefix...` replaced by `line`.
std::string replaced(std::string yaml, const std::string& prefix, const std::string& line) {
  const std::size_t at = yaml.find(prefix);
  REQUIRE(at != std::string::npos);
  const std::size_t end = yaml.find('\n', at);
  return yaml.replace(at, end - at, line);
}

// kInlineWorld on an L: [0, 100] x [0, 40] and [0, 50] x [40, 80], the depot at (25, 20).
std::string l_world() {
  return replaced(
      replaced(testing::kInlineWorld, "workspace:",
               "workspace: {polygon: [[0, 0], [100, 0], [100, 40], [50, 40], [50, 80], [0, 80]]}"),
      "depot:", "depot: {position: [25, 20]}");
}

// A folder of its own for world and map files, removed afterwards.
struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() /
             ("relayfleet-obstacles-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(path);
    fs::create_directories(path / "maps");
  }
  ~Folder() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

// A 6 x 4 map: a shelf of 2 x 2 cells in the middle and a wall piece on the top edge.
const std::string kMap =
    "type octile\nheight 4\nwidth 6\nmap\n"
    "@@....\n"
    "..@@..\n"
    "..@@..\n"
    "......\n";

std::string map_world(const std::string& goals) {
  return "name: m\n"
         "map: {file: maps/m.map, cell: 2}\n"
         "depot: {position: [1, 1]}\n"
         "robots: {count: 2}\n" +
         goals +
         "capacity: 2\n"
         "speed: 1.5\n"
         "service_time: 1\n";
}

}  // namespace

TEST_CASE("world yaml: obstacles are stored counter-clockwise, with a robot radius",
          "[io][world][obstacles]") {
  const world::World w = load_text(testing::kInlineWorld +
                                   "obstacles:\n"
                                   "  - [[10, 10], [10, 20], [20, 20], [20, 10]]\n"
                                   "  - {box: [[40, 30], [30, 35]]}\n");
  REQUIRE(w.obstacles.size() == 2);
  CHECK(geometry::signed_area2(w.obstacles[0]) > 0.0);
  CHECK(w.obstacles[1] == std::vector<Vec2>{{30, 30}, {40, 30}, {40, 35}, {30, 35}});
  CHECK(w.robot_radius == 0.3);  // the default with walls
  CHECK(load_text(testing::kInlineWorld).robot_radius == 0.0);
  CHECK(load_text(with_shelf("robot_radius: 0.5\n")).robot_radius == 0.5);
  CHECK(load_text(with_shelf("robot_radius: 0\n")).robot_radius == 0.0);
  CHECK(world::has_obstacles(w));
  CHECK_FALSE(world::has_obstacles(load_text(testing::kInlineWorld)));
}

TEST_CASE("world yaml: bad obstacles are refused at their line and column",
          "[io][world][obstacles]") {
  const std::string base = testing::kInlineWorld;
  require_world_error(base + "obstacles: [[[10, 10], [20, 20], [20, 10], [10, 20]]]\n", 9, 13,
                      "obstacles[0]", "expected a simple polygon, but");
  require_world_error(base + "obstacles: {box: [[0, 0], [1, 1]]}\n", 9, 12, "obstacles",
                      "expected a list of polygons");
  require_world_error(base + "obstacles: [{box: [[10, 10], [10, 20]]}]\n", 9, 19,
                      "obstacles[0].box", "positive width and height");
  require_world_error(base + "obstacles: [[[10, 10], [20, 10]]]\n", 9, 13, "obstacles[0]",
                      "simple polygon");
  require_world_error(with_shelf("robot_radius: -1\n"), 10, 15, "robot_radius", ">= 0");
}

TEST_CASE("world yaml: points where no robot fits are refused, naming the obstacle",
          "[io][world][obstacles]") {
  // Explicit points: found on the sampled scenario, located at the world key.
  require_world_error(replaced(with_shelf(), "goals:",
                               "goals: {placement: explicit, positions: [[5, 5], [15, 15]]}"),
                      5, 50, "goals.positions[1]",
                      "point (15, 15) lies inside obstacle 0 (grown by the robot radius 0.3 m)");
  require_world_error(replaced(with_shelf(), "goals:",
                               "goals: {placement: explicit, positions: [[5, 5], [20.2, 15]]}"),
                      5, 50, "goals.positions[1]", "lies inside obstacle 0");
  require_world_error(replaced(with_shelf(), "depot:", "depot: {position: [15, 15]}"), 3, 19,
                      "depot.position", "lies inside obstacle 0");
  // Fixed points of the world: at load.
  require_world_error(with_shelf("transfer_points: [[5, 5], [15, 15]]\n"), 10, 27,
                      "transfer_points[1]", "point (15, 15) lies inside obstacle 0");
  // Outside an L-shaped workspace (inside its hull), and at its inner corner.
  require_world_error(
      replaced(l_world(), "goals:", "goals: {placement: explicit, positions: [[5, 5], [80, 60]]}"),
      5, 50, "goals.positions[1]", "point (80, 60) lies outside the workspace");
  require_world_error(
      replaced(l_world(), "goals:", "goals: {placement: explicit, positions: [[5, 5], [50, 40]]}"),
      5, 50, "goals.positions[1]",
      "point (50, 40) lies within the robot radius 0.3 m of the workspace's outline");
}

TEST_CASE("world yaml: a workspace of any simple shape", "[io][world][obstacles]") {
  const std::string l_shape = l_world();
  const world::World w = load_text(l_shape);
  CHECK(w.robot_radius == 0.3);  // a workspace that is not convex has walls
  CHECK(world::has_obstacles(w));
  // Drawn points lie in the L, never in its pocket [50, 100] x [40, 80].
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = world::sample_scenario(w, seed);
    for (const Vec2& g : s.goals) {
      INFO(g.x << ", " << g.y);
      CHECK(geometry::polygon_contains(s.workspace, g, 0.0));
      CHECK_FALSE((g.x > 50 && g.y > 40));
    }
  }
  // Voronoi and grid zones clip to the workspace, which must then be convex.
  require_world_error(l_shape + "zones: voronoi\n", 9, 8, "zones",
                      "voronoi and grid zones need a convex workspace");
  require_world_error(l_shape + "zones: {grid: [2, 2]}\n", 9, 8, "zones", "convex workspace");
}

TEST_CASE("world yaml: shelf_faces keys and errors", "[io][world][obstacles]") {
  require_world_error(
      replaced(testing::kInlineWorld, "goals:", "goals: {placement: shelf_faces, count: 3}"), 5, 20,
      "goals.placement", "shelf_faces needs obstacles");
  require_world_error(replaced(with_shelf(), "goals:", "goals: {placement: shelf_faces, count: 3}"),
                      5, 8, "goals.offset", "missing required key 'offset'");
  require_world_error(
      replaced(with_shelf(), "goals:", "goals: {placement: uniform, count: 3, offset: 1}"), 5, 39,
      "goals.offset", "applies only when 'goals.placement' is shelf_faces");
  // The square shelf's faces 0.5 m out, one per metre: 10 per side.
  const std::string faces =
      replaced(with_shelf(),
               "goals:", "goals: {placement: shelf_faces, count: 40, offset: 0.5, spacing: 1}");
  const Scenario s = world::sample_scenario(load_text(faces), 2);
  std::set<std::pair<double, double>> seen;
  for (const Vec2& g : s.goals) {
    INFO(g.x << ", " << g.y);
    const bool beside_x = (g.x == 9.5 || g.x == 20.5) && g.y > 10 && g.y < 20;
    const bool beside_y = (g.y == 9.5 || g.y == 20.5) && g.x > 10 && g.x < 20;
    CHECK((beside_x || beside_y));
    CHECK(seen.insert({g.x, g.y}).second);
  }
  require_world_error(
      replaced(with_shelf(),
               "goals:", "goals: {placement: shelf_faces, count: 41, offset: 0.5, spacing: 1}"),
      5, 40, "goals.count", "the obstacles have 40 shelf faces");
}

TEST_CASE("world yaml: a grid map world", "[io][world][obstacles][map]") {
  const Folder folder("map");
  folder.write("maps/m.map", kMap);
  const std::string file =
      folder.write("w.yaml", map_world("goals: {placement: shelf_faces, count: 6}\n"));
  const world::World w = load_world_file(file);
  // The workspace is the map's rectangle, 6 x 4 cells of 2 m; row 0 at the top.
  CHECK(w.workspace == std::vector<Vec2>{{0, 0}, {12, 0}, {12, 8}, {0, 8}});
  CHECK(w.obstacles == std::vector<std::vector<Vec2>>{{{0, 6}, {4, 6}, {4, 8}, {0, 8}},
                                                      {{4, 2}, {8, 2}, {8, 6}, {4, 6}}});
  CHECK(w.map_file == "maps/m.map");
  CHECK(w.map_cell == 2.0);
  CHECK(w.robot_radius == 0.3);
  const Scenario s = sample_world_file(file, w, 1);
  CHECK(s.map_file == "maps/m.map");
  CHECK(s.map_cell == 2.0);
  CHECK(s.obstacles == w.obstacles);
  // The shelf's faces are the centres of the 8 free cells beside it; the wall on the top edge
  // has none. Drawn: 6 of the 8.
  const std::set<std::pair<double, double>> faces = {{3, 3}, {3, 5}, {9, 3}, {9, 5},
                                                     {5, 1}, {7, 1}, {5, 7}, {7, 7}};
  for (const Vec2& g : s.goals) CHECK(faces.count({g.x, g.y}) == 1);
  CHECK(s.goals.size() == 6);
}

TEST_CASE("world yaml: map errors name the file, line, column and key",
          "[io][world][obstacles][map]") {
  const Folder folder("map-errors");
  const auto error_of = [&](const std::string& world_text) {
    const std::string file = folder.write("w.yaml", world_text);
    return testing::input_error_of([&] { load_world_file(file); });
  };
  const std::string goals = "goals: {count: 3}\n";
  {
    const InputError e = error_of(map_world(goals));  // no maps/m.map yet
    CHECK(e.where().key == "map.file");
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 13);
    CHECK_THAT(e.what(), Catch::Contains("cannot read the map 'maps/m.map'"));
  }
  {
    folder.write("maps/m.map", kMap);
    std::string text = map_world(goals);
    text = replaced(text, "map:", "map: {file: maps/m.map, cell: 0}");
    const InputError e = error_of(text);
    CHECK(e.where().key == "map.cell");
    CHECK(e.where().line == 2);
    CHECK_THAT(e.what(), Catch::Contains("expected a number > 0"));
  }
  {
    folder.write("maps/m.map", "type octile\nheight 4\nwidth 6\nmap\n@@....\n..@x..\n");
    const InputError e = error_of(map_world(goals));
    CHECK(e.where().file == (folder.path / "maps/m.map").string());
    CHECK(e.where().line == 6);
    CHECK(e.where().column == 4);
    CHECK_THAT(e.what(), Catch::Contains("found 'x'"));
  }
}

}  // namespace relayfleet::io
