// The scene of a general-form run (docs/design.md §1, docs/renderer.md): packages waiting at their
// origins with a line to their goals until picked up, robots' ends, fixed transfer points, robot
// discs sized by capacity with a legend row per kind, and no depot marker without a depot.

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "render/scene.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scene_queries.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
using relayfleet::testing::has_text;
using relayfleet::testing::in_layer;

using relayfleet::testing::log_event;

namespace {

// No depot; package 0 waits at (10, 10) for goal (40, 50), package 1 at (60, 10) for (90, 50).
// Robot 0 is a cart (capacity 8, 2 m/s) that ends at (50, 5); robot 1 a courier (2, 1 m/s).
Scenario general_scenario() {
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  s.has_depot = false;
  s.origins = {{10, 10}, {60, 10}};
  s.goals = {{40, 50}, {90, 50}};
  s.robots = {{20, 30}, {70, 30}};
  s.capacity = 8;
  s.capacities = {8, 2};
  s.speeds = {2.0, 1.0};
  s.ends = {Vec2{50, 5}, std::nullopt};
  s.transfer_points = {{50, 30}};
  s.world = "hand";
  return s;
}

Plan general_plan() {
  Plan p;
  p.method = "hungarian";
  p.timelines = {{0, {}}, {1, {}}};
  return p;
}

// Robot 0 picks up package 0 at 10 s, robot 1 package 1 at 30 s; both deliver later.
sim::SimLog general_log() {
  sim::SimLog log;
  log.method = "hungarian";
  log.robots = 2;
  log.packages = 2;
  log.poses = {{0, {{20, 30}, {70, 30}}, {0, 0}},
               {10, {{10, 10}, {65, 20}}, {1, 0}},
               {30, {{40, 50}, {60, 10}}, {0, 1}},
               {60, {{50, 5}, {90, 50}}, {0, 0}}};
  log.events = {log_event(10, 10, 0, "pickup", {0}), log_event(30, 30, 1, "pickup", {1}),
                log_event(30, 30, 0, "deliver", {0}), log_event(60, 60, 1, "deliver", {1}),
                log_event(60, 60, 0, "finish", {}), log_event(60, 60, 1, "finish", {})};
  log.summary.makespan = 60.0;
  log.summary.delivered = 2;
  log.summary.packages = 2;
  return log;
}

Scene general_scene_at(double t) {
  return build_scene(general_scenario(), general_plan(), general_log(), t, SceneOptions{});
}

}  // namespace

TEST_CASE("render: a package waits at its origin with a line to its goal until picked up",
          "[render]") {
  const Scene at0 = general_scene_at(0.0);
  CHECK(in_layer(at0.polygons, kLayerOrigins).size() == 2);
  const auto links = in_layer(at0.polylines, kLayerOriginLinks);
  REQUIRE(links.size() == 2);
  CHECK(links[0]->points.front() == Vec2{10, 10});
  CHECK(links[0]->points.back() == Vec2{40, 50});
  CHECK(links[0]->color.a < 0.5F);  // faint
  // Package 0 is taken at 10 s, package 1 at 30 s.
  const Scene at20 = general_scene_at(20.0);  // the scene outlives the pointers into it
  const auto links20 = in_layer(at20.polylines, kLayerOriginLinks);
  REQUIRE(links20.size() == 1);
  CHECK(links20[0]->ref == 1);
  const Scene at40 = general_scene_at(40.0);
  CHECK(in_layer(at40.polylines, kLayerOriginLinks).empty());
  CHECK(has_text(at0, "package at its origin; line to goal"));
}

TEST_CASE("render: no depot marker without a depot, and ends and transfer points are drawn",
          "[render]") {
  const Scene scene = general_scene_at(0.0);
  CHECK(in_layer(scene.polygons, kLayerDepot).empty());
  CHECK_FALSE(has_text(scene, "depot"));
  // Robot 0's end: a closed square in its colour round (50, 5); robot 1 has none.
  std::vector<const Polyline*> ends;
  for (const Polyline* l : in_layer(scene.polylines, kLayerStarts)) {
    if (l->points.size() == 4 && l->closed) ends.push_back(l);
  }
  REQUIRE(ends.size() == 1);
  CHECK(ends[0]->ref == 0);
  Vec2 centre;
  for (const Vec2 p : ends[0]->points) centre = centre + 0.25 * p;
  CHECK(centre.x == Approx(50.0));
  CHECK(centre.y == Approx(5.0));
  const auto points = in_layer(scene.map->discs, kLayerTransferPoints);
  REQUIRE(points.size() == 1);
  CHECK(points[0]->center == Vec2{50, 30});
  CHECK(has_text(scene, "robot's end, in its colour"));
  CHECK(has_text(scene, "transfer point: the only handoff places"));
}

TEST_CASE("render: robots of a mixed fleet are sized by capacity, one legend row per kind",
          "[render]") {
  const Scene scene = general_scene_at(0.0);
  const auto robots = in_layer(scene.discs, kLayerRobots);
  REQUIRE(robots.size() == 2);
  CHECK(robots[0]->radius > 1.5 * robots[1]->radius);
  CHECK(has_text(scene, "1 robot: capacity 2, 1 m/s"));
  CHECK(has_text(scene, "1 robot: capacity 8, 2 m/s"));
  // The same fleet with one kind: equal discs and no kind rows.
  Scenario alike = general_scenario();
  alike.capacities.clear();
  alike.speeds.clear();
  const Scene one = build_scene(alike, general_plan(), general_log(), 0.0, SceneOptions{});
  const auto same = in_layer(one.discs, kLayerRobots);
  REQUIRE(same.size() == 2);
  CHECK(same[0]->radius == same[1]->radius);
  CHECK_FALSE(has_text(one, "2 robots: capacity 8, 1 m/s"));
}

TEST_CASE("render: a package's chain starts at its origin", "[render]") {
  const std::vector<PackageChain> chains =
      extract_chains(general_scenario(), general_plan(), general_log());
  REQUIRE(chains.size() == 2);
  REQUIRE(chains[1].legs.size() == 1);
  CHECK(chains[1].legs[0].from.kind == StopKind::kOrigin);
  CHECK(chains[1].legs[0].from.pos == Vec2{60, 10});
  CHECK(chains[1].legs[0].to.pos == Vec2{90, 50});
}
