#include <catch2/catch.hpp>
#include <cmath>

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
  s.goals[1] = s.goals[0];  // two packages may go to one point
  CHECK_FALSE(has_problem(s, "goals[1]"));
  s = good;
  s.robots[0] = {NAN, 0};
  CHECK(has_problem(s, "robots[0]"));
  s = good;
  s.workspace = {{0, 0}, {10, 0}, {5, 2}, {10, 10}, {0, 10}};  // a dent
  CHECK(has_problem(s, "workspace"));
  s = good;
  s.workspace = {{0, 0}, {10, 0}, {20, 0}};  // no area
  CHECK(has_problem(s, "workspace"));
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
