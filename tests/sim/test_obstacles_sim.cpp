// Walls and shelves in the simulator (docs/simulator.md "Obstacles"): Box2D solids around the
// obstacles and a workspace's pockets, the body radius, wall contacts as violations in both
// loops, and back-to-back travels at full speed.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "sim/walls.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::schedule::TimelineBuilder;
using relayfleet::testing::hand_plan;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::kind_count;
using relayfleet::testing::rectangle;
using relayfleet::testing::violations_text;

namespace {

std::vector<Vec2> square(Vec2 lo, double side) {
  return {lo, {lo.x + side, lo.y}, {lo.x + side, lo.y + side}, {lo.x, lo.y + side}};
}

// A 20 x 10 m room; obstacle 0 a 1 m square in a corner, obstacle 1 the 4 m square
// [8, 12] x [3, 7] between the depot (2, 5), where robot 0 starts, and the goal (18, 5).
// Robots are discs of 0.3 m.
Scenario room_with_square() {
  Scenario s = hand_scenario(rectangle(20, 10), {2, 5}, {{18, 5}}, {{2, 5}}, 1);
  s.obstacles = {square({17, 8}, 1), square({8, 3}, 4)};
  s.robot_radius = 0.3;
  return s;
}

// Pickup at the depot, the travels through `waypoints` to the goal, the delivery.
Plan trip(const Scenario& s, const std::vector<Vec2>& waypoints) {
  TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.service(ActionKind::kPickup, {0});
  for (const Vec2& w : waypoints) tb.travel(w);
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  return hand_plan(s, {tb.take()});
}

sim::SimLog run(const Scenario& s, const Plan& plan, bool fixed_steps) {
  sim::SimConfig config;
  config.fixed_steps = fixed_steps;
  return sim::simulate(s, plan, config);
}

const sim::SimEvent* first_violation(const sim::SimLog& log, const std::string& kind) {
  for (const sim::SimEvent& e : log.events) {
    if (e.kind == "violation" && e.violation == kind) return &e;
  }
  return nullptr;
}

double finish_time(const sim::SimLog& log, int robot) {
  for (const sim::SimEvent& e : log.events) {
    if (e.kind == "finish" && e.robot == robot) return e.t;
  }
  return -1.0;
}

// Runs the plan both ways and requires what an honest plan gives: no violation, the check
// passed, the fleet distance and the finish at their planned values.
void require_as_planned(const Scenario& s, const Plan& plan) {
  const double planned_end = plan.timelines[0].actions.back().t_end;
  for (const bool fixed : {false, true}) {
    INFO((fixed ? "fixed steps" : "event to event"));
    const sim::SimLog log = run(s, plan, fixed);
    INFO(violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(sim::check_run(plan, log.summary).passed);
    // Box2D keeps positions in single precision.
    CHECK(log.summary.fleet_distance ==
          Approx(plan.predicted.fleet_distance).epsilon(fixed ? 1e-4 : 1e-12));
    // Box2D lands each leg at its time within a step (from float positions); event to event is
    // exact. A leg that lost the rest of the step it began in would be up to 0.05 s late.
    CHECK(finish_time(log, 0) == Approx(planned_end).margin(fixed ? 2e-3 : 1e-9));
    CHECK((log.summary.steps > 0) == fixed);
  }
}

}  // namespace

TEST_CASE("obstacles sim: the body is the scenario's disc, else the config's, points 5 mm",
          "[sim][obstacles]") {
  sim::SimConfig config;
  config.robot_radius = 0.4;
  Scenario s = room_with_square();
  CHECK(sim::body_radius(s, config) == 0.3);
  s.robot_radius = 0.0;
  CHECK(sim::body_radius(s, config) == sim::kPointRobotRadius);
  s.obstacles.clear();
  CHECK(sim::body_radius(s, config) == 0.4);
  // The log records the body the run used.
  const Scenario with = room_with_square();
  const Plan plan = trip(with, {{7.6, 2.6}, {12.4, 2.6}});
  CHECK(sim::simulate(with, plan, config).config.robot_radius == 0.3);
  CHECK(sim::simulate(s, trip(s, {}), config).config.robot_radius == 0.4);
}

TEST_CASE("obstacles sim: a plan round the square runs as planned both ways", "[sim][obstacles]") {
  const Scenario s = room_with_square();
  // Below the square, 0.4 m off its bottom edge and 0.57 m off its corners.
  const Plan plan = trip(s, {{7.6, 2.6}, {12.4, 2.6}});
  REQUIRE(sim::steps_by_events(s, plan, {}));
  require_as_planned(s, plan);
}

TEST_CASE("obstacles sim: a travel through the square is a wall contact naming it, both ways",
          "[sim][obstacles]") {
  const Scenario s = room_with_square();
  const Plan plan = trip(s, {});
  // The straight leg meets the square: Box2D decides it even in the default (event) mode.
  CHECK_FALSE(sim::steps_by_events(s, plan, {}));
  for (const bool fixed : {false, true}) {
    INFO((fixed ? "fixed steps" : "default"));
    const sim::SimLog log = run(s, plan, fixed);
    INFO(violations_text(log));
    REQUIRE(kind_count(log, "wall-contact") >= 1);
    const sim::SimEvent* e = first_violation(log, "wall-contact");
    CHECK(e->robot == 0);
    CHECK(e->message.find("robot 0 touched obstacle 1 at (") == 0);
    CHECK(e->message.find("travel to (18.00, 5.00)") != std::string::npos);
    CHECK(e->message.find("package(s) 0 on board") != std::string::npos);
    // Stopped at the square's face: 0.3 m and Box2D's 1 cm skin short of x = 8.
    CHECK(e->pos.x == Approx(8.0 - 0.31).margin(0.02));
    CHECK(e->pos.y == Approx(5.0).margin(1e-3));
    // After the 2 s pickup, 5.69 m at 1.5 m/s; reported at the end of that step.
    CHECK(e->t == Approx(2.0 + 5.69 / 1.5).margin(0.06));
    CHECK(log.summary.violation_kinds.at("wall-contact") == kind_count(log, "wall-contact"));
    CHECK_FALSE(sim::check_run(plan, log.summary).passed);
  }
}

TEST_CASE("obstacles sim: a leg grazing the square closer than the disc is a contact",
          "[sim][obstacles]") {
  const Scenario s = room_with_square();
  // 0.25 m below the bottom edge: the 0.3 m disc overlaps it by 5 cm.
  const Plan grazing = trip(s, {{7.0, 2.75}, {13.0, 2.75}});
  CHECK_FALSE(sim::steps_by_events(s, grazing, {}));
  const sim::SimLog log = run(s, grazing, false);
  INFO(violations_text(log));
  CHECK(kind_count(log, "wall-contact") >= 1);
  // 0.35 m below: clear of the disc and the skin, event to event without a report.
  const Plan clear = trip(s, {{7.0, 2.65}, {13.0, 2.65}});
  CHECK(sim::steps_by_events(s, clear, {}));
  require_as_planned(s, clear);
}

TEST_CASE("obstacles sim: a long chain of back-to-back travels keeps full speed both ways",
          "[sim][obstacles]") {
  Scenario s = hand_scenario(rectangle(60, 40), {5, 5}, {{55, 35}}, {{5, 5}}, 1);
  TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.service(ActionKind::kPickup, {0});
  // 60 legs of irregular lengths (1.4-4.6 m) zigzagging across the room: almost every waypoint
  // is reached part-way through a 0.05 s step.
  for (int k = 0; k < 60; ++k) {
    const double h = 1.2 + std::fmod(0.737 * k, 3.3);
    tb.travel({6.0 + 0.8 * k, k % 2 == 0 ? 10.0 + h : 10.0});
  }
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  const Plan plan = hand_plan(s, {tb.take()});
  require_as_planned(s, plan);
}

TEST_CASE("obstacles sim: back-to-back travels around shelves keep full speed, fixed steps",
          "[sim][obstacles]") {
  // A row of three shelves; the robot weaves between them: 9 corners, all at full speed.
  Scenario s = hand_scenario(rectangle(40, 12), {2, 6}, {{38, 6}}, {{2, 6}}, 1);
  s.robot_radius = 0.3;
  for (int i = 0; i < 3; ++i) {
    const double x = 8.0 + 10.0 * i;
    s.obstacles.push_back({{x, 4}, {x + 4, 4}, {x + 4, 8}, {x, 8}});
  }
  std::vector<Vec2> waypoints;
  for (int i = 0; i < 3; ++i) {
    const double x = 8.0 + 10.0 * i;
    const double y = i % 2 == 0 ? 3.5 : 8.5;
    waypoints.push_back({x - 0.5, y});
    waypoints.push_back({x + 4.5, y});
    waypoints.push_back({x + 5.0, 6.0});
  }
  const Plan plan = trip(s, waypoints);
  REQUIRE(sim::steps_by_events(s, plan, {}));
  require_as_planned(s, plan);
}

TEST_CASE("obstacles sim: an L-shaped workspace keeps its hull's wall, its pocket is a solid",
          "[sim][obstacles]") {
  // The square [0, 20]^2 less [8, 20]^2: the pocket between hull and outline is the triangle
  // (8, 8), (20, 8), (8, 20).
  const std::vector<Vec2> l_shape{{0, 0}, {20, 0}, {20, 8}, {8, 8}, {8, 20}, {0, 20}};
  Scenario s = hand_scenario(l_shape, {18, 4}, {{4, 18}}, {{18, 4}}, 1);
  s.robot_radius = 0.3;
  const sim::Walls walls = sim::walls_of(s);
  CHECK(walls.boundary == std::vector<Vec2>{{0, 0}, {20, 0}, {20, 8}, {8, 20}, {0, 20}});
  REQUIRE(walls.solids.size() == 1);
  CHECK(walls.solids[0] == std::vector<Vec2>{{8, 20}, {8, 8}, {20, 8}});
  CHECK(walls.ids[0] == geometry::kOutside);

  // Round the inner corner, 0.4 m off both of its edges.
  const Plan around = trip(s, {{7.6, 7.6}});
  REQUIRE(sim::steps_by_events(s, around, {}));
  require_as_planned(s, around);

  // Cutting the corner runs into the outline at its edge y = 8, near x = 22 - 7.69.
  const Plan cut = trip(s, {});
  CHECK_FALSE(sim::steps_by_events(s, cut, {}));
  for (const bool fixed : {false, true}) {
    INFO((fixed ? "fixed steps" : "default"));
    const sim::SimLog log = run(s, cut, fixed);
    INFO(violations_text(log));
    REQUIRE(kind_count(log, "wall-contact") >= 1);
    const sim::SimEvent* e = first_violation(log, "wall-contact");
    CHECK(e->message.find("robot 0 touched the workspace's outline at (") == 0);
    CHECK(e->message.find("at (14.2") != std::string::npos);
    // Where the robot is at the end of that step: against the edge, slid along it a little.
    CHECK(e->pos.y == Approx(8.0 - 0.31).margin(0.02));
    CHECK(e->pos.x == Approx(22.0 - e->pos.y).margin(0.1));
    for (const sim::SimEvent& v : log.events) {
      if (v.violation == "wall-contact")
        CHECK(v.message.find("the workspace's outline") != std::string::npos);
    }
    CHECK_FALSE(sim::check_run(cut, log.summary).passed);
  }
}

TEST_CASE("obstacles sim: a wall grid finds what a scan of every edge finds", "[sim][obstacles]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-5.0, 105.0);
  std::vector<std::vector<Vec2>> solids;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Vec2 lo{2.0 + 10.0 * i, 3.0 + 16.0 * j};
      solids.push_back({lo, {lo.x + 6, lo.y}, {lo.x + 6, lo.y + 1.5}, {lo.x, lo.y + 1.5}});
    }
  }
  solids.push_back({{50, 50}, {54, 52}, {51, 56}});  // a triangle among the shelves
  const double reach = 0.31;
  const sim::WallGrid grid(solids, reach);
  int hits = 0;
  for (int q = 0; q < 3000; ++q) {
    const Vec2 a{coord(rng), coord(rng)};
    const double len = q % 3 == 0 ? 60.0 : 4.0;
    const Vec2 b = a + len * normalized(Vec2{coord(rng) - 50.0, coord(rng) - 50.0});
    double best = reach * reach;
    int expected = -1;
    for (std::size_t si = 0; si < solids.size(); ++si) {
      const auto& p = solids[si];
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double d2 = sim::segment_distance2(a, b, p[k], p[(k + 1) % p.size()]);
        if (d2 < best) {
          best = d2;
          expected = static_cast<int>(si);
        }
      }
    }
    const std::optional<int> got = grid.touched(a, b);
    INFO("query " << q);
    REQUIRE(got.has_value() == (expected >= 0));
    if (got) {
      ++hits;
      CHECK(*got == expected);
    }
  }
  // Both answers occur often enough to mean something.
  CHECK(hits > 300);
  CHECK(hits < 2700);
}

TEST_CASE("obstacles sim: segment distances", "[sim][obstacles]") {
  CHECK(sim::segment_distance2({0, 0}, {2, 0}, {1, -1}, {1, 1}) == 0.0);            // crossing
  CHECK(sim::segment_distance2({0, 0}, {2, 0}, {3, 0}, {5, 0}) == Approx(1.0));     // collinear
  CHECK(sim::segment_distance2({0, 0}, {2, 0}, {1, 0.5}, {1, 3}) == Approx(0.25));  // above
  CHECK(sim::segment_distance2({0, 0}, {2, 0}, {2, 0}, {3, 1}) == 0.0);             // shared end
}
