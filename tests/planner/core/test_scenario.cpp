#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>

#include "planner/core/scenario.hpp"
#include "planner/core/suggest.hpp"
#include "planner/geometry/polygon.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

bool has_problem(const Scenario& s, const std::string& key) {
  for (const auto& p : find_scenario_problems(s)) {
    if (p.key == key) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a sound scenario has no problems", "[scenario]") {
  for (const auto& [name, s] : testing::hand_cases()) {
    INFO(name);
    CHECK(find_scenario_problems(s).empty());
  }
}

TEST_CASE("each kind of unusable scenario is named by its key", "[scenario]") {
  const Scenario good = hand_scenario(rectangle(10, 10), {5, 5}, {{1, 1}, {2, 2}}, {{0, 0}}, 1);
  Scenario s = good;
  s.capacity = 0;
  CHECK(has_problem(s, "capacity"));
  s = good;
  s.speed = 0.0;
  CHECK(has_problem(s, "speed"));
  s = good;
  s.service_time = -1.0;
  CHECK(has_problem(s, "service_time"));
  s = good;
  s.robots.clear();
  CHECK(has_problem(s, "robots"));
  s = good;
  s.goals[1] = {11, 2};
  CHECK(has_problem(s, "goals[1]"));
  s = good;
  s.goals[1] = s.goals[0];  // coincident goals are legal: packages are told apart by id
  CHECK(find_scenario_problems(s).empty());
  s = good;
  s.robots[0] = {NAN, 0};
  CHECK(has_problem(s, "robots[0]"));
  s = good;
  s.workspace = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};  // a bow tie: not simple
  CHECK(has_problem(s, "workspace"));
  s = good;
  s.workspace = {{0, 0}, {10, 0}, {20, 0}};  // no area
  CHECK(has_problem(s, "workspace"));
  s = good;
  s.workspace = {{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}};  // a dent: a simple polygon is fine
  CHECK(find_scenario_problems(s).empty());
}

TEST_CASE("every point must lie in free space, its refusal naming the obstacle",
          "[scenario][obstacles]") {
  // A 20 m x 10 m floor with a shelf [8, 12] x [4, 6] (obstacle 1) behind a post (obstacle 0).
  Scenario good =
      hand_scenario(rectangle(20, 10), {1, 5}, {{10, 2}, {10, 8}}, {{1, 1}, {19, 9}}, 1);
  good.obstacles = {{{15, 1}, {16, 1}, {16, 2}, {15, 2}}, {{8, 4}, {12, 4}, {12, 6}, {8, 6}}};
  good.robot_radius = 0.3;
  REQUIRE(find_scenario_problems(good).empty());
  const auto message_of = [](const Scenario& s, const std::string& key) {
    for (const ScenarioProblem& p : find_scenario_problems(s)) {
      if (p.key == key) return p.message;
    }
    return std::string("(no problem at ") + key + ")";
  };
  Scenario s = good;
  s.goals[1] = {12, 4};
  CHECK(message_of(s, "goals[1]") ==
        "point (12, 4) lies inside obstacle 1 (grown by the robot radius 0.3 m)");
  s.goals[1] = {12.25, 5};  // outside the shelf, inside it grown by 0.3 m
  CHECK(message_of(s, "goals[1]") ==
        "point (12.25, 5) lies inside obstacle 1 (grown by the robot radius 0.3 m)");
  s.goals[1] = {12.4, 5};  // clear of the grown shelf
  CHECK(find_scenario_problems(s).empty());
  s = good;
  s.depot = {15.5, 1.5};
  CHECK(message_of(s, "depot") ==
        "point (15.5, 1.5) lies inside obstacle 0 (grown by the robot radius 0.3 m)");
  s = good;
  s.robots[1] = {21, 9};
  CHECK(message_of(s, "robots[1]") == "point (21, 9) lies outside the workspace");
  s = good;
  s.origins = {{10, 5}, {1, 1}};
  CHECK(message_of(s, "origins[0]").find("inside obstacle 1") != std::string::npos);
  s = good;
  s.ends = {std::nullopt, Vec2{9, 5}};
  CHECK(message_of(s, "ends[1]").find("inside obstacle 1") != std::string::npos);
  s = good;
  s.transfer_points = {{5, 5}, {15.2, 1.2}};
  CHECK(message_of(s, "transfer_points[1]").find("inside obstacle 0") != std::string::npos);
  // Without a radius the obstacle itself (and the contact skin) is what counts.
  s = good;
  s.robot_radius = 0.0;
  s.goals[1] = {10, 5};
  CHECK(message_of(s, "goals[1]") == "point (10, 5) lies inside obstacle 1");
  // An obstacle that is not simple is refused itself.
  s = good;
  s.obstacles[1] = {{8, 4}, {12, 6}, {12, 4}, {8, 6}};
  CHECK(message_of(s, "obstacles[1]").rfind("expected a simple polygon, but ", 0) == 0);
  s = good;
  s.robot_radius = -1.0;
  CHECK(has_problem(s, "robot_radius"));
}

TEST_CASE("convexity accepts either orientation and collinear vertices", "[geometry]") {
  CHECK(geometry::is_convex({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  CHECK(geometry::is_convex({{0, 0}, {0, 10}, {10, 10}, {10, 0}}));
  CHECK(geometry::is_convex({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}));
  CHECK_FALSE(geometry::is_convex({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));  // bow tie
  CHECK(geometry::convexity_problem({{0, 0}, {10, 0}, {10, 10}}).empty());
  CHECK(geometry::convexity_problem({{0, 0}, {10, 0}}) ==
        "it has 2 vertices, at least 3 are needed");
  CHECK(geometry::convexity_problem({{0, 0}, {10, 0}, {10, 0}, {0, 10}}) ==
        "vertex 2 (10, 0) repeats the one before it");
  CHECK(geometry::convexity_problem({{0, 0}, {5, 0}, {10, 0}}) ==
        "its area is zero (every vertex on one line)");
  // An L: the corner at (5, 5) turns against the others.
  CHECK(geometry::convexity_problem({{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}}) ==
        "it turns the other way at vertex 3 (5, 5) (a reflex corner: the polygon is not convex)");
  const auto ccw = geometry::counter_clockwise({{0, 0}, {0, 10}, {10, 10}, {10, 0}});
  CHECK(geometry::signed_area2(ccw) > 0);
  CHECK(geometry::convex_contains(ccw, {10, 5}));
  CHECK_FALSE(geometry::convex_contains(ccw, {10.01, 5}));
}

TEST_CASE("closest_match suggests near misses only", "[suggest]") {
  CHECK(edit_distance("capacity", "cpacity") == 1);
  CHECK(edit_distance("ab", "ba") == 1);
  CHECK(closest_match("capcity", {"speed", "capacity"}) == "capacity");
  CHECK(closest_match("hungarain", {"hungarian", "hungarian-batched"}) == "hungarian");
  CHECK(closest_match("zzzz", {"speed", "capacity"}).empty());
}
