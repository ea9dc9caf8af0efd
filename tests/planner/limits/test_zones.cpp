#include <catch2/catch.hpp>
#include <vector>

#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

TEST_CASE("zones: a grid over a diamond gives its corner triangles, no corner repeated",
          "[limits][geometry]") {
  // The grid lines meet the diamond's edges at its corners: each cell corner there lies on an
  // edge's line next to a cell corner outside it, which the clipper's tie rule must not repeat.
  const std::vector<Vec2> diamond = {{0, -50}, {50, 0}, {0, 50}, {-50, 0}};
  const std::vector<Zone> zones = limits::grid_zones(diamond, 2, 2);
  REQUIRE(zones.size() == 4);
  CHECK(zones[0].polygon == std::vector<Vec2>{{0, -50}, {0, 0}, {-50, 0}});
  for (const Zone& z : zones) {
    CHECK(z.polygon.size() == 3);
    CHECK(geometry::is_convex(z.polygon));
    CHECK(0.5 * geometry::signed_area2(z.polygon) == Approx(1250.0));
  }

  Scenario s;
  s.workspace = diamond;
  s.depot = {0, 0};
  s.robots = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  s.goals = {{-20, -5}, {20, 5}};
  s.zones = zones;
  limits::assign_robots_by_start(&s.zones, s.robots, limits::zone_tolerance(s));
  CHECK(limits::find_zone_problems(s).empty());
}

TEST_CASE("zones: overlapping zones are found, zones sharing an edge are not", "[limits]") {
  Scenario s;
  s.workspace = {{0, 0}, {4, 0}, {4, 2}, {0, 2}};
  s.depot = {1, 1};
  s.robots = {{1, 1}, {3, 1}};
  s.zones = {{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {0}}, {{{2, 0}, {4, 0}, {4, 2}, {2, 2}}, {1}}};
  CHECK(limits::find_zone_problems(s).empty());
  s.zones[1].polygon = {{1, 0}, {4, 0}, {4, 2}, {1, 2}};
  const auto problems = limits::find_zone_problems(s);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].key == "zones[1].polygon");
  CHECK(problems[0].message.find("overlaps zones[0] (2 m^2 in common)") != std::string::npos);
}

TEST_CASE("zones: the test that no method can serve claims nothing once packages have origins",
          "[limits][general]") {
  // Three strips; the middle one has no robot, so the east robot cannot reach the depot's zone.
  Scenario s = testing::hand_scenario(testing::rectangle(90, 40), {10, 20}, {{20, 20}, {80, 20}},
                                      {{5, 5}, {85, 5}}, 2);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {30, 0}, {30, 40}, {0, 40}}, {0}},
             {{{30, 0}, {60, 0}, {60, 40}, {30, 40}}, {}},
             {{{60, 0}, {90, 0}, {90, 40}, {60, 40}}, {1}}};
  REQUIRE(find_scenario_problems(s).empty());
  REQUIRE(limits::stranded_zones(s).size() == 1);
  // Package 1 waiting in the east strip is the east robot's to deliver: the proof, made from the
  // depot's zone, would be false, so it is not made.
  s.origins = {{10, 20}, {70, 20}};
  REQUIRE(find_scenario_problems(s).empty());
  CHECK(limits::stranded_zones(s).empty());
  CHECK(limits::zone_infeasibility(s).empty());
}
