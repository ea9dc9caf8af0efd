// The operating limits in the GL-free draw list (docs/renderer.md): a hand run with two zones,
// a range per robot and a deadline, written inline. Robot 0 runs out of range at 35 s with
// package 0 on board; robot 1 delivers packages 2 and 3 after the 35 s deadline.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "planner/limits/zones.hpp"
#include "render/scene.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scene_queries.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
using relayfleet::testing::has_text;
using relayfleet::testing::in_layer;

using relayfleet::testing::log_event;

namespace {

constexpr double kDeadline = 35.0;  // s

// 100 m x 60 m cut at x = 50: robot 0 left, robot 1 right; the relay on the shared edge.
Scenario limited_scenario() {
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  s.depot = {20, 30};
  s.goals = {{10, 10}, {30, 50}, {80, 10}, {90, 50}};
  s.robots = {{25, 30}, {75, 30}};
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 60}, {0, 60}}, {0}},
             {{{50, 0}, {100, 0}, {100, 60}, {50, 60}}, {1}}};
  s.range = {80.0, 120.0};
  s.deadline = kDeadline;
  return s;
}

Plan limited_plan() {
  Plan p;
  p.method = "vcst-rcp";
  p.timelines = {{0, {}}, {1, {}}};
  p.relays = {{50, 30}};
  p.trunk = {{0, 1, 1}, {0, 2, 1}, {0, 5, 2}, {5, 3, 1}, {5, 4, 1}};
  p.generators = {{25, 30}, {75, 30}};
  p.cell_robot = {0, 1};
  return p;
}

sim::SimEvent violation(double t, int robot, const char* name, std::vector<int> pk) {
  sim::SimEvent e = log_event(t, t, robot, "violation", std::move(pk));
  e.violation = name;
  e.message = name;
  return e;
}

// Robot 0: 5 m to the depot, 30 m to the relay, 28.28 m to goal 1, then 16.72 m towards goal 0
// where its 80 m run out (at 35 s). Robot 1: 25 m to the relay, then goals 2 and 3.
Vec2 stop_point() {
  const double rest = 80.0 - 5.0 - 30.0 - std::hypot(20.0, 20.0);
  const double leg = std::hypot(20.0, 40.0);
  return {30.0 - 20.0 * rest / leg, 50.0 - 40.0 * rest / leg};
}

// Robot 1's odometry at the end: 15 + 10 m to the relay, then 36.06 and 41.23 m.
const double kRobot1Total = 25.0 + std::hypot(30.0, 20.0) + std::hypot(10.0, 40.0);

sim::SimLog limited_log() {
  sim::SimLog log;
  log.method = "vcst-rcp";
  log.robots = 2;
  log.packages = 4;
  const Vec2 kStop = stop_point();
  log.poses = {{0, {{25, 30}, {75, 30}}, {0, 0}},  {10, {{20, 30}, {75, 30}}, {4, 0}},
               {20, {{50, 30}, {60, 30}}, {2, 0}}, {30, {{30, 50}, {50, 30}}, {1, 2}},
               {35, {kStop, {65, 20}}, {1, 2}},    {40, {kStop, {80, 10}}, {1, 1}},
               {50, {kStop, {90, 50}}, {1, 0}}};
  log.events = {log_event(10, 8, 0, "pickup", {0, 1, 2, 3}),
                log_event(20, 18, 0, "deposit", {2, 3}, 0),
                log_event(30, 28, 1, "pickup", {2, 3}, 0),
                log_event(30, 28, 0, "deliver", {1}),
                violation(35, 0, "battery_exhausted", {0}),
                log_event(40, 38, 1, "deliver", {2}),
                violation(40, 1, "late", {2}),
                log_event(50, 48, 1, "deliver", {3}),
                log_event(50, 50, 1, "finish", {})};
  log.summary.makespan = 50.0;
  log.summary.delivered = 3;
  log.summary.packages = 4;
  return log;
}

Scene scene_at(double t, const Scenario& scenario = limited_scenario()) {
  return build_scene(scenario, limited_plan(), limited_log(), t, SceneOptions{});
}

bool same_rgb(Rgba a, Rgba b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

const TextItem* find_text(const Scene& scene, const std::string& text) {
  for (const TextItem& t : scene.texts) {
    if (t.text == text) return &t;
  }
  return nullptr;
}

// Robot m's ring on the map: its track (closed) and its arc of range left (open, may be absent).
const Polyline* range_arc(const Scene& scene, int robot) {
  for (const Polyline* l : in_layer(scene.polylines, kLayerBattery, robot)) {
    if (!l->closed && l->points.size() > 2) return l;  // cross strokes have two points
  }
  return nullptr;
}

// Share of a full turn the arc sweeps round the robot's centre.
double swept_share(const Polyline& arc, Vec2 centre) {
  double turn = 0.0;
  for (std::size_t i = 1; i < arc.points.size(); ++i) {
    const Vec2 a = arc.points[i - 1] - centre;
    const Vec2 b = arc.points[i] - centre;
    turn += std::abs(std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y));
  }
  return turn / (2.0 * std::numbers::pi);
}

double range_left(const Scene& scene, int robot) {
  const Polyline* arc = range_arc(scene, robot);
  return arc == nullptr ? 0.0
                        : swept_share(*arc, in_layer(scene.discs, kLayerRobots)[robot]->center);
}

// The vermillion cross strokes drawn on robot m (or goal m in the goal marks' layer).
int crosses(const Scene& scene, int layer, int ref) {
  int n = 0;
  for (const Polyline* l : in_layer(scene.polylines, layer, ref)) {
    n += l->points.size() == 2 && same_rgb(l->color, palette::kAlarm) ? 1 : 0;
  }
  return n;
}

bool late_ring(const Scene& scene, int goal) {
  for (const Disc* d : in_layer(scene.discs, kLayerGoalMarks, goal)) {
    if (same_rgb(d->outline, palette::kAlarm) && d->fill.a == 0.0F) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("render limits: zones drawn with their polygons, robots in their zone's colour",
          "[render]") {
  const Scenario scenario = limited_scenario();
  const Scene scene = scene_at(0.0);
  const auto tints = in_layer(scene.map->polygons, kLayerZones);
  REQUIRE(tints.size() == 2);
  for (int z = 0; z < 2; ++z) {
    CHECK(tints[z]->ref == z);
    CHECK(tints[z]->points == scenario.zones[z].polygon);
    const auto edges = in_layer(scene.map->polylines, kLayerZoneEdges, z);
    REQUIRE(edges.size() == 1);
    CHECK(edges[0]->closed);
    CHECK(edges[0]->points == scenario.zones[z].polygon);
  }
  CHECK_FALSE(same_rgb(tints[0]->color, tints[1]->color));  // neighbours differ
  const auto robots = in_layer(scene.discs, kLayerRobots);
  CHECK(same_rgb(robots[0]->fill, tints[0]->color));
  CHECK(same_rgb(robots[1]->fill, tints[1]->color));
  // Zones replace the relay method's Voronoi cells; the legend names them.
  CHECK(in_layer(scene.map->polygons, kLayerCells).empty());
  CHECK(find_text(scene, "zone; its robots in shades of it") != nullptr);
  CHECK(find_text(scene, "Voronoi cell of a robot") == nullptr);
}

TEST_CASE("render limits: voronoi zones are drawn once, as zones", "[render]") {
  Scenario scenario = limited_scenario();
  scenario.zone_kind = ZoneKind::kVoronoi;
  scenario.zones = limits::voronoi_zones(scenario.robots, scenario.workspace);
  const Scene scene = scene_at(0.0, scenario);
  const auto tints = in_layer(scene.map->polygons, kLayerZones);
  REQUIRE(tints.size() == 2);
  CHECK(tints[1]->points == scenario.zones[1].polygon);
  CHECK(in_layer(scene.map->polygons, kLayerCells).empty());
  CHECK(in_layer(scene.map->polylines, kLayerCellEdges).empty());
  CHECK(find_text(scene, "zone: Voronoi cell of its robot") != nullptr);
}

TEST_CASE("render limits: the range ring empties with the distance travelled", "[render]") {
  // Robot 0's odometry from its pose samples: 0, 5, 20 (at 15 s), 35, 63.28 m; range 80 m.
  const std::vector<std::pair<double, double>> travelled = {
      {0.0, 0.0}, {10.0, 5.0}, {15.0, 20.0}, {20.0, 35.0}, {30.0, 35.0 + std::hypot(20.0, 20.0)}};
  double previous = 1.0 + 1e-9;
  for (const auto& [t, metres] : travelled) {
    INFO("t = " << t);
    const double left = range_left(scene_at(t), 0);
    CHECK(left == Approx(1.0 - metres / 80.0).margin(1e-6));
    CHECK(left < previous);
    previous = left;
  }
  // Every robot with a range has a ring: a closed track and its arc.
  const Scene scene = scene_at(15.0);
  CHECK(in_layer(scene.polylines, kLayerBattery, 1).size() == 2);
  CHECK(range_left(scene, 1) == Approx(1.0 - 7.5 / 120.0).margin(1e-6));
  // Below a fifth of the range the arc turns vermillion.
  CHECK(same_rgb(range_arc(scene_at(34.0), 0)->color, palette::kAlarm));
  CHECK(same_rgb(range_arc(scene, 0)->color, palette::kRangeLeft));
}

TEST_CASE("render limits: a robot out of range is grey and crossed from its event on", "[render]") {
  const Scene before = scene_at(34.9);
  CHECK(crosses(before, kLayerBattery, 0) == 0);
  CHECK_FALSE(same_rgb(in_layer(before.discs, kLayerRobots)[0]->fill, palette::kExhausted));
  CHECK(range_left(before, 0) > 0.0);
  for (const double t : {35.0, 42.0, 50.0}) {
    INFO("t = " << t);
    const Scene after = scene_at(t);
    CHECK(crosses(after, kLayerBattery, 0) == 2);
    CHECK(same_rgb(in_layer(after.discs, kLayerRobots)[0]->fill, palette::kExhausted));
    CHECK(range_arc(after, 0) == nullptr);  // only the empty track
    CHECK(crosses(after, kLayerBattery, 1) == 0);
    CHECK(find_text(after, "1 / 2 robots") != nullptr);
  }
  CHECK(find_text(before, "0 / 2 robots") != nullptr);
  CHECK(find_text(before, "robot: range left, out of range") != nullptr);
}

TEST_CASE("render limits: late and never-delivered goals are marked", "[render]") {
  const Scene mid = scene_at(45.0);
  CHECK(late_ring(mid, 2));                      // delivered at 40 s, after the 35 s deadline
  CHECK_FALSE(late_ring(mid, 1));                // delivered at 30 s
  CHECK_FALSE(late_ring(mid, 3));                // not yet delivered
  CHECK(crosses(mid, kLayerGoalMarks, 0) == 0);  // the run is not over
  const Scene end = scene_at(50.0);
  CHECK(late_ring(end, 3));                      // late by its deliver time alone (no late event)
  CHECK(crosses(end, kLayerGoalMarks, 0) == 2);  // package 0 stayed on the dead robot
  CHECK(crosses(end, kLayerGoalMarks, 1) == 0);
  for (const Scene& s : {mid, end}) {
    CHECK(find_text(s, "goal: delivered late") != nullptr);
    CHECK(find_text(s, "goal: never delivered") != nullptr);
  }
  const Scene summary = build_summary_scene(limited_scenario(), limited_plan(), limited_log(), {});
  CHECK(late_ring(summary, 2));
  CHECK(late_ring(summary, 3));
  CHECK(crosses(summary, kLayerGoalMarks, 0) == 2);
  CHECK(find_text(summary, "3 / 4") != nullptr);
}

TEST_CASE("render limits: the HUD shows the deadline and the time left, red once passed",
          "[render]") {
  const Scene early = scene_at(20.0);
  CHECK(find_text(early, "deadline 35.0 s") != nullptr);
  const TextItem* left = find_text(early, "15.0 s left");
  REQUIRE(left != nullptr);
  CHECK(same_rgb(left->color, palette::kInk));
  CHECK(left->space == Space::kScreen);
  const Scene later = scene_at(40.0);  // find_text points into the scene: keep it alive
  const TextItem* over = find_text(later, "5.0 s over");
  REQUIRE(over != nullptr);
  CHECK(same_rgb(over->color, palette::kAlarm));
  CHECK(find_text(scene_at(40.0), "deadline 35.0 s") != nullptr);
  // Late so far: package 2 at 40 s, package 3 at 50 s.
  const Scene late = scene_at(45.0);
  const auto label = std::find_if(late.texts.begin(), late.texts.end(),
                                  [](const TextItem& t) { return t.text == "late"; });
  REQUIRE(label != late.texts.end());
  CHECK((label + 1)->text == "1");
}

TEST_CASE("render limits: the still shows the range each robot used", "[render]") {
  sim::SimLog log = limited_log();
  const Scene scene = build_summary_scene(limited_scenario(), limited_plan(), log, {});
  // From the pose samples: robot 0 used all of its 80 m, robot 1 102.3 of 120 m.
  CHECK(find_text(scene, "100%") != nullptr);
  CHECK(find_text(scene, "85%") != nullptr);
  CHECK(find_text(scene, "deadline") != nullptr);
  CHECK(find_text(scene, "35.0 s") != nullptr);
  // The bars: heights in proportion to the share used, in the robots' colours.
  auto bar = [&](const Scene& s, int robot) {
    for (const FilledPolygon* p : in_layer(s.polygons, kLayerHud + 1, robot)) {
      if (p->space == Space::kScreen) return p->points[2].y - p->points[0].y;
    }
    return -1.0;
  };
  CHECK(bar(scene, 1) / bar(scene, 0) == Approx(kRobot1Total / 120.0));
  // The simulator's own figures win over the pose samples'.
  log.summary.range_use = {0.5, 0.25};
  const Scene logged = build_summary_scene(limited_scenario(), limited_plan(), log, {});
  CHECK(find_text(logged, "50%") != nullptr);
  CHECK(find_text(logged, "25%") != nullptr);
  CHECK(bar(logged, 1) / bar(logged, 0) == Approx(0.5));
}

TEST_CASE("render limits: a scenario without limits has no zone, range or deadline items",
          "[render]") {
  Scenario plain = limited_scenario();
  plain.zone_kind = ZoneKind::kNone;
  plain.zones.clear();
  plain.range.clear();
  plain.deadline = kUnlimited;
  sim::SimLog log = limited_log();
  log.events.erase(std::remove_if(log.events.begin(), log.events.end(),
                                  [](const sim::SimEvent& e) { return e.kind == "violation"; }),
                   log.events.end());
  for (const double t : {0.0, 40.0, 50.0}) {
    const Scene scene = build_scene(plain, limited_plan(), log, t, SceneOptions{});
    CHECK(in_layer(scene.map->polygons, kLayerZones).empty());
    CHECK(in_layer(scene.map->polylines, kLayerZoneEdges).empty());
    CHECK(in_layer(scene.discs, kLayerGoalMarks).empty());
    CHECK(in_layer(scene.polylines, kLayerGoalMarks).empty());
    CHECK(in_layer(scene.polylines, kLayerBattery).empty());
    CHECK(in_layer(scene.map->polygons, kLayerCells).size() == 2);  // the relay method's cells
    for (const TextItem& text : scene.texts) {
      CHECK(text.text.find("deadline") == std::string::npos);
      CHECK(text.text.find("range") == std::string::npos);
    }
  }
  const Scene summary = build_summary_scene(plain, limited_plan(), log, {});
  CHECK(in_layer(summary.polylines, kLayerBattery).empty());
  CHECK(in_layer(summary.polylines, kLayerGoalMarks).empty());
  CHECK(find_text(summary, "100%") == nullptr);
}
