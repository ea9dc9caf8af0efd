// Scenario JSON version 4 (docs/formats.md): walls and shelves, written only when used, read
// back exactly; older scenarios unchanged.

#include <catch2/catch.hpp>
#include <string>

#include "planner/core/error.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "tests/support/errors.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

Scenario read_scenario(const std::string& text) {
  return io::scenario_from_doc(io::parse_json(text, "s.json"));
}

// A 20 m x 10 m floor with one shelf, in the middle, given clockwise.
const char* kV4 = R"({
  "format": "relayfleet-scenario", "version": 4, "world": "hand", "seed": 3,
  "workspace": [[0, 0], [20, 0], [20, 10], [0, 10]],
  "depot": [1, 5],
  "capacity": 2, "speed": 1.5, "service_time": 2,
  "robots": [[1, 1], [19, 9]],
  "goals": [[10, 2], [10, 8.5]],
  "obstacles": [[[8, 4], [8, 6], [12, 6], [12, 4]]],
  "robot_radius": 0.3,
  "map_file": "maps/m.map",
  "map_cell": 1
})";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

void fails_with(const std::string& text, const std::string& key, const std::string& part) {
  const std::string what = testing::input_error_of([&] { read_scenario(text); }).what();
  INFO(what);
  CHECK_THAT(what, Contains("s.json:"));
  CHECK_THAT(what, Contains("'" + key + "'"));
  CHECK_THAT(what, Contains(part));
}

}  // namespace

TEST_CASE("scenario JSON version 4 reads and writes obstacles, radius and map",
          "[io][json][obstacles]") {
  const Scenario s = read_scenario(kV4);
  REQUIRE(s.obstacles.size() == 1);
  // Stored counter-clockwise, whatever the file's orientation.
  CHECK(s.obstacles[0] == std::vector<Vec2>{{12, 4}, {12, 6}, {8, 6}, {8, 4}});
  CHECK(s.robot_radius == 0.3);
  CHECK(s.map_file == "maps/m.map");
  CHECK(s.map_cell == 1.0);
  const std::string text = io::scenario_to_json(s);
  CHECK_THAT(text, Contains("\"version\": 4"));
  // Written back, read again: the same scenario, the same bytes.
  const Scenario again = read_scenario(text);
  CHECK(again.obstacles == s.obstacles);
  CHECK(again.robot_radius == s.robot_radius);
  CHECK(again.map_file == s.map_file);
  CHECK(again.map_cell == s.map_cell);
  CHECK(io::scenario_to_json(again) == text);
}

TEST_CASE("scenario JSON: the version-4 keys only when used", "[io][json][obstacles]") {
  Scenario s = read_scenario(kV4);
  s.obstacles.clear();
  s.robot_radius = 0.0;
  s.map_file.clear();
  s.map_cell = 0.0;
  const std::string plain = io::scenario_to_json(s);
  CHECK_THAT(plain, Contains("\"version\": 1"));
  for (const char* key : {"obstacles", "robot_radius", "map_file", "map_cell"}) {
    CHECK_THAT(plain, !Contains(key));
  }
  // A radius alone, or a workspace that is not convex, is version 4 too.
  Scenario radius = s;
  radius.robot_radius = 0.25;
  CHECK_THAT(io::scenario_to_json(radius), Contains("\"version\": 4"));
  Scenario l_shape = s;
  l_shape.workspace = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  const std::string l_text = io::scenario_to_json(l_shape);
  CHECK_THAT(l_text, Contains("\"version\": 4"));
  CHECK(io::scenario_to_json(read_scenario(l_text)) == l_text);
}

TEST_CASE("scenario JSON: bad obstacles and points in them are refused", "[io][json][obstacles]") {
  fails_with(replace(kV4, "\"version\": 4", "\"version\": 3"), "obstacles",
             "'obstacles' is a version-4 key; this file says version 3");
  fails_with(
      replace(kV4, "[[8, 4], [8, 6], [12, 6], [12, 4]]", "[[8, 4], [12, 6], [8, 6], [12, 4]]"),
      "obstacles[0]", "expected a simple polygon, but");
  fails_with(replace(kV4, "\"robot_radius\": 0.3", "\"robot_radius\": -1"), "robot_radius",
             "expected a number >= 0");
  // A goal inside the shelf, one within the robot radius of it, one outside the workspace.
  fails_with(replace(kV4, "[10, 8.5]", "[10, 5]"), "goals[1]",
             "point (10, 5) lies inside obstacle 0 (grown by the robot radius 0.3 m)");
  fails_with(replace(kV4, "[10, 8.5]", "[10, 6.2]"), "goals[1]", "lies inside obstacle 0");
  fails_with(replace(kV4, "[19, 9]", "[21, 9]"), "robots[1]",
             "point (21, 9) lies outside the workspace");
  // Voronoi cells are clipped to the workspace, which must then be convex.
  const std::string l_shape =
      replace(replace(kV4, "[[0, 0], [20, 0], [20, 10], [0, 10]]",
                      "[[0, 0], [20, 0], [20, 10], [14, 10], [14, 20], [0, 20]]"),
              "\"map_cell\": 1", "\"map_cell\": 1, \"zones\": \"voronoi\"");
  fails_with(l_shape, "zones", "voronoi zones need a convex workspace");
}

TEST_CASE("scenario JSON: zone polygons in a workspace that is not convex survive a round trip",
          "[io][json][obstacles]") {
  Scenario s;
  s.workspace = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};  // an L
  s.depot = {2, 2};
  s.goals = {{18, 5}, {5, 18}};
  s.robots = {{3, 3}, {5, 15}, {15, 5}};
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {0}},
             {{{0, 10}, {10, 10}, {10, 20}, {0, 20}}, {1}},
             {{{10, 0}, {20, 0}, {20, 10}, {10, 10}}, {2}}};
  s.transfer_points = {{5, 10}, {10, 5}};
  const Scenario again = read_scenario(io::scenario_to_json(s));
  REQUIRE(again.zones.size() == 3);
  for (std::size_t z = 0; z < 3; ++z) CHECK(again.zones[z].robots == s.zones[z].robots);
  CHECK(io::scenario_to_json(again) == io::scenario_to_json(s));
}
