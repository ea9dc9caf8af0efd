// Solid robots in zones (sim/stand_off.cpp, LimitWatch::keep_swerve_in_zone, docs/simulator.md
// "Solid robots in zones"): a robot serves a place on an inner edge of its zone from a stand
// point a body's depth inside, and local avoidance never steers it out of its zone.

#include <catch2/catch.hpp>
#include <vector>

#include "planner/schedule/timeline_builder.hpp"
#include "sim/limit_watch.hpp"
#include "sim/simulate.hpp"
#include "sim/stand_off.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

// A 100 m x 40 m yard cut at x = 50 into a west zone (robot 0) and an east zone (robot 1); the
// depot on the shared edge, near its south end; one goal in the east.
Scenario two_zones() {
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {50, 5}, {{70, 20}},
                                      {{40, 20}, {60, 20}}, 1);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
             {{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {1}}};
  REQUIRE(find_scenario_problems(s).empty());
  return s;
}

sim::SimConfig solid() {
  sim::SimConfig config;
  config.collisions = true;
  return config;
}

}  // namespace

TEST_CASE("stand off: a place on a shared edge is served a body's depth inside each zone",
          "[sim][limits][stand-off]") {
  const Scenario s = two_zones();
  const sim::SimConfig config = solid();
  const double depth = sim::stand_off_depth(config);
  CHECK(depth == Approx(config.robot_radius + config.arrival_tolerance));
  const sim::StandOff stand(s, config);
  const Vec2 h{50, 20};
  const Vec2 west = stand.point(0, h), east = stand.point(1, h);
  CHECK(west.x == Approx(50.0 - depth));
  CHECK(east.x == Approx(50.0 + depth));
  CHECK(west.y == Approx(20.0));
  // Two bodies that arrived within the tolerance do not touch.
  CHECK(distance(west, east) - 2.0 * config.arrival_tolerance >= 2.0 * config.robot_radius);
  // Places deep inside, on the workspace wall (only inner edges are kept off) and outside the
  // zone (the plan's breach, which the watch must see) are their own stand points.
  CHECK(stand.point(0, {25, 20}) == Vec2{25, 20});
  CHECK(stand.point(0, {25, 0}) == Vec2{25, 0});
  CHECK(stand.point(0, {50.5, 20}) == Vec2{50.5, 20});
  // The inner region: the west zone less a strip of `depth` along x = 50 only.
  const auto inner = sim::StandOff::inner_region(s.zones[0].polygon, s.workspace, depth);
  REQUIRE(inner.size() == 4);
  for (const Vec2& v : inner) {
    CHECK((v.x == Approx(0.0) || v.x == Approx(50.0 - depth)));
    CHECK((v.y == Approx(0.0) || v.y == Approx(40.0)));
  }
  // Without collisions robots are points: every place is its own stand point.
  const sim::StandOff points(s, sim::SimConfig{});
  CHECK(points.point(0, h) == h);
  // Where the service radius does not reach that deep, as deep as it does.
  sim::SimConfig tight = config;
  tight.service_radius = 0.2;
  const Vec2 shallow = sim::StandOff(s, tight).point(0, h);
  CHECK(shallow.x == Approx(50.0 - (tight.service_radius - tight.arrival_tolerance)));
  CHECK(shallow.y == Approx(20.0));
}

TEST_CASE("stand off: avoidance keeps a robot in its zone, a plan's own leg out still goes out",
          "[sim][limits][stand-off]") {
  const Scenario s = two_zones();
  const sim::LimitWatch watch(s, 0.01);
  const double dt = 0.05;
  const Vec2 p{50, 10};  // robot 0 on its zone's east edge, driving north along it
  const Vec2 planned{0, 1};
  // A swerve east would leave the zone: none of it is kept.
  const Vec2 kept = watch.keep_swerve_in_zone(0, p, planned, {1, 1}, dt);
  CHECK((p + dt * kept).x <= 50.0 + 1e-12);
  CHECK(kept == planned);
  // A swerve west stays inside: all of it is kept.
  CHECK(watch.keep_swerve_in_zone(0, p, planned, {-1, 1}, dt) == Vec2{-1, 1});
  // From inside, the part of a swerve that stays within the edge is kept.
  const Vec2 q{49.98, 10};
  const Vec2 part = watch.keep_swerve_in_zone(0, q, planned, {1, 1}, dt);
  CHECK((q + dt * part).x == Approx(50.0));
  // A plan whose leg itself leaves the zone: the swerve may go as far out as the leg does.
  CHECK(watch.keep_swerve_in_zone(0, p, {1, 0}, {1, 0.5}, dt) == Vec2{1, 0.5});
  // Robot 1's zone is the east one: a swerve east is inside for it.
  CHECK(watch.keep_swerve_in_zone(1, {50, 10}, planned, {1, 1}, dt) == Vec2{1, 1});
}

TEST_CASE("stand off: solid robots hand over on a shared edge without leaving their zones",
          "[sim][limits][stand-off]") {
  // Robot 1 waits at the handoff point (50, 20) while robot 0 brings the package from the depot
  // along the shared edge, straight at it: as points both stand on the edge; as solid bodies
  // robot 0 would be steered round robot 1 and pushed over the edge.
  const Scenario s = two_zones();
  const Vec2 h{50, 20};
  schedule::TimelineBuilder west(0, s.robots[0], s.speed, s.service_time);
  west.travel(s.depot);
  west.service(ActionKind::kPickup, {0});
  west.travel(h);
  west.service(ActionKind::kDeposit, {0}, 0);
  schedule::TimelineBuilder east(1, s.robots[1], s.speed, s.service_time);
  east.travel(h);
  east.wait_until(west.time(), {0}, 0);
  east.service(ActionKind::kPickup, {0}, 0);
  east.travel(s.goals[0]);
  east.service(ActionKind::kDeliver, {0});
  const Plan plan = testing::hand_plan(s, {west.take(), east.take()}, {h});
  const sim::SimConfig config = solid();
  const sim::SimLog log = sim::simulate(s, plan, config);
  INFO(testing::violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.delivered == 1);
  // Each served the handoff from its own side, its whole body in its zone.
  int services = 0;
  for (const sim::SimEvent& e : log.events) {
    if (e.relay != 0 || (e.kind != "deposit" && e.kind != "pickup")) continue;
    ++services;
    if (e.robot == 0) CHECK(e.pos.x <= 50.0 - config.robot_radius);
    if (e.robot == 1) CHECK(e.pos.x >= 50.0 + config.robot_radius);
  }
  CHECK(services == 2);
}
