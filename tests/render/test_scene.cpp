// The GL-free scene builder: a hand scenario, plan and log written inline (two robots, one
// relay, four goals), and the draw list they must produce at chosen instants.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/io/hashes.hpp"
#include "render/replay.hpp"
#include "render/scene.hpp"
#include "sim/io/log_jsonl.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scene_queries.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
using relayfleet::testing::has_text;
using relayfleet::testing::in_layer;

using relayfleet::testing::log_event;

namespace {

// 100 m x 60 m; the depot and goals 0, 1 in robot 0's (left) cell, goals 2, 3 in robot 1's.
Scenario hand_scenario() {
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  s.depot = {20, 30};
  s.goals = {{10, 10}, {30, 50}, {80, 10}, {90, 50}};
  s.robots = {{25, 30}, {75, 30}};
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.world = "hand";
  return s;
}

// Node ids: 0 depot, 1..4 goals 0..3, 5 relay 0. Packages 2 and 3 cross the relay.
Plan hand_plan() {
  Plan p;
  p.method = "vcst-rcp";
  p.timelines = {{0, {}}, {1, {}}};
  p.relays = {{50, 30}};
  p.trunk = {{0, 1, 1}, {0, 2, 1}, {0, 5, 2}, {5, 3, 1}, {5, 4, 1}};
  p.generators = {{25, 30}, {75, 30}};
  p.cell_robot = {0, 1};
  p.predicted.fleet_distance = 190.0;
  return p;
}

sim::SimLog hand_log() {
  sim::SimLog log;
  log.method = "vcst-rcp";
  log.robots = 2;
  log.packages = 4;
  // Poses every 10 s: robot 0 fetches all four packages, drops 2 and 3 at the relay and
  // delivers 1 then 0; robot 1 collects 2 and 3 at the relay and delivers them.
  log.poses = {{0, {{25, 30}, {75, 30}}, {0, 0}},  {10, {{20, 30}, {75, 30}}, {4, 0}},
               {20, {{50, 30}, {60, 30}}, {2, 0}}, {30, {{30, 50}, {50, 30}}, {1, 2}},
               {40, {{10, 10}, {80, 10}}, {0, 1}}, {50, {{10, 10}, {90, 50}}, {0, 0}}};
  log.events = {
      log_event(10, 8, 0, "pickup", {0, 1, 2, 3}), log_event(20, 18, 0, "deposit", {2, 3}, 0),
      log_event(30, 28, 1, "pickup", {2, 3}, 0),   log_event(30, 28, 0, "deliver", {1}),
      log_event(40, 38, 0, "deliver", {0}),        log_event(40, 38, 1, "deliver", {2}),
      log_event(40, 40, 0, "finish", {}),          log_event(50, 48, 1, "deliver", {3}),
      log_event(50, 50, 1, "finish", {})};
  log.summary.fleet_distance = 191.0;
  log.summary.makespan = 50.0;
  log.summary.delivered = 4;
  log.summary.packages = 4;
  return log;
}

const Disc* goal_disc(const Scene& scene, int goal) {
  for (const Disc* d : in_layer(scene.discs, kLayerGoals)) {
    if (d->ref == goal) return d;
  }
  return nullptr;
}

bool same_colour(Rgba a, Rgba b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }

// The count label of relay 0 ("" when there is none): world text with a halo, in the labels
// layer (robot loads have no halo).
std::string relay_label(const Scene& s) {
  for (const TextItem* t : in_layer(s.texts, kLayerLabels)) {
    if (t->ref == 0 && t->space == Space::kWorld && t->halo) return t->text;
  }
  return "";
}

// Every item of a draw list as text, numbers to 9 significant digits, hashed: two scenes with the
// same fingerprint draw the same frame. Shapes are taken in the order the drawer draws them (by
// layer, then polygons, polylines, discs, then as listed), so that building the same shapes in
// another order keeps the fingerprint; text is drawn as listed.
std::uint64_t fingerprint(const Scene& s) {
  std::string text;
  auto num = [&](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g ", v);
    text += buf;
  };
  auto point = [&](Vec2 p) {
    num(p.x);
    num(p.y);
  };
  auto colour = [&](Rgba c) {
    for (const float v : {c.r, c.g, c.b, c.a}) num(v);
  };
  auto head = [&](char kind, int layer, int ref, Space space) {
    text += kind;
    num(layer);
    num(ref);
    num(space == Space::kWorld ? 0 : 1);
  };
  for (const Vec2 p : {s.world_view.lo, s.world_view.hi}) point(p);
  for (const double v : {s.map_area.x0, s.map_area.y0, s.map_area.x1, s.map_area.y1, s.aspect}) {
    num(v);
  }
  colour(s.background);
  struct Shape {
    int layer, kind;
    const void* item;
  };
  std::vector<Shape> shapes;
  auto collect = [&](const std::vector<FilledPolygon>& polygons,
                     const std::vector<Polyline>& polylines, const std::vector<Disc>& discs) {
    for (const FilledPolygon& p : polygons) shapes.push_back({p.layer, 0, &p});
    for (const Polyline& l : polylines) shapes.push_back({l.layer, 1, &l});
    for (const Disc& d : discs) shapes.push_back({d.layer, 2, &d});
  };
  if (s.map != nullptr) collect(s.map->polygons, s.map->polylines, s.map->discs);
  collect(s.polygons, s.polylines, s.discs);
  std::stable_sort(shapes.begin(), shapes.end(), [](const Shape& a, const Shape& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.kind < b.kind;
  });
  for (const Shape& shape : shapes) {
    if (shape.kind == 0) {
      const auto& p = *static_cast<const FilledPolygon*>(shape.item);
      head('P', p.layer, p.ref, p.space);
      for (const Vec2 q : p.points) point(q);
      colour(p.color);
    } else if (shape.kind == 1) {
      const auto& l = *static_cast<const Polyline*>(shape.item);
      head('L', l.layer, l.ref, l.space);
      for (const Vec2 q : l.points) point(q);
      for (const float a : l.alpha) num(a);
      num(l.width);
      num(l.closed ? 1 : 0);
      colour(l.color);
    } else {
      const auto& d = *static_cast<const Disc*>(shape.item);
      head('D', d.layer, d.ref, d.space);
      point(d.center);
      num(d.radius);
      num(d.outline_width);
      colour(d.fill);
      colour(d.outline);
    }
  }
  for (const TextItem& t : s.texts) {
    head('T', t.layer, t.ref, t.space);
    text += t.text + "|";
    point(t.pos);
    num(t.size);
    num(static_cast<int>(t.h_align) * 10 + static_cast<int>(t.v_align));
    num((t.halo ? 1 : 0) + (t.bold ? 2 : 0));
    colour(t.color);
  }
  return io::fnv1a64(text);
}

Scene scene_at(double t, const Plan& plan = hand_plan()) {
  return build_scene(hand_scenario(), plan, hand_log(), t, SceneOptions{});
}

}  // namespace

TEST_CASE("render: one disc per robot and per goal, and a depot marker", "[render]") {
  const Scene scene = scene_at(0.0);
  const auto robots = in_layer(scene.discs, kLayerRobots);
  REQUIRE(robots.size() == 2);
  CHECK(robots[0]->center == Vec2{25, 30});
  CHECK(robots[1]->center == Vec2{75, 30});
  CHECK(in_layer(scene.discs, kLayerGoals).size() == 4);
  const auto depot = in_layer(scene.polygons, kLayerDepot);
  REQUIRE(depot.size() == 1);
  Vec2 centre;
  for (Vec2 p : depot[0]->points) centre = centre + 0.25 * p;
  CHECK(centre.x == Approx(20.0));
  CHECK(centre.y == Approx(30.0));
  // One relay diamond; the workspace is drawn and the map fits inside the frame.
  CHECK(in_layer(scene.polygons, kLayerRelays).size() == 1);
  CHECK(in_layer(scene.map->polygons, kLayerWorkspace).size() == 1);
  CHECK(scene.map_area.x1 <= scene.aspect);
}

TEST_CASE("render: trunk edge width grows with flow", "[render]") {
  const Scene scene = scene_at(0.0);
  const auto edges = in_layer(scene.map->polylines, kLayerTrunk);
  REQUIRE(edges.size() == 5);
  auto width = [&](int ref) {
    for (const Polyline* e : edges) {
      if (e->ref == ref) return e->width;
    }
    return -1.0;
  };
  CHECK(width(2) > width(0));           // depot -> relay carries 2, depot -> goal 0 carries 1
  CHECK(width(0) == Approx(width(3)));  // equal flows, equal widths
  CHECK(width(0) > 0.0);
  // The relay edge runs from the depot to the relay.
  CHECK(edges[2]->points.front() == Vec2{20, 30});
  CHECK(edges[2]->points.back() == Vec2{50, 30});
}

TEST_CASE("render: relay label counts the packages waiting at time t", "[render]") {
  CHECK(relay_label(scene_at(19.0)).empty());  // the deposit is still in service
  CHECK(relay_label(scene_at(20.0)) == "2");
  CHECK(relay_label(scene_at(25.0)) == "2");
  CHECK(relay_label(scene_at(29.0)).empty());  // robot 1's pickup started at 28 s
  const Scene busy_scene = scene_at(25.0);
  const Scene idle_scene = scene_at(5.0);
  const auto busy = in_layer(busy_scene.polygons, kLayerRelays);
  const auto idle = in_layer(idle_scene.polygons, kLayerRelays);
  CHECK_FALSE(same_colour(busy[0]->color, idle[0]->color));
}

TEST_CASE("render: a goal changes colour after its deliver event", "[render]") {
  const Scene before = scene_at(39.0);
  const Scene after = scene_at(41.0);
  const Disc* robot1 = in_layer(after.discs, kLayerRobots)[1];
  CHECK(same_colour(goal_disc(before, 2)->fill, goal_disc(before, 3)->fill));  // both pending
  CHECK_FALSE(same_colour(goal_disc(after, 2)->fill, goal_disc(before, 2)->fill));
  CHECK(same_colour(goal_disc(after, 2)->fill, robot1->fill));  // the deliverer's colour
  CHECK(same_colour(goal_disc(after, 3)->fill, goal_disc(before, 3)->fill));  // still pending
}

TEST_CASE("render: robots move between pose samples and show their load", "[render]") {
  const Scene scene = scene_at(15.0);
  const Disc* r0 = in_layer(scene.discs, kLayerRobots)[0];
  CHECK(r0->center.x == Approx(35.0));  // halfway from (20, 30) to (50, 30)
  CHECK(r0->center.y == Approx(30.0));
  // Loads sit on the discs' centres (ids sit on tags beside them).
  std::vector<std::string> loads;
  for (const TextItem* t : in_layer(scene.texts, kLayerLabels)) {
    const Disc* under = in_layer(scene.discs, kLayerRobots)[std::max(t->ref, 0)];
    if (!t->halo && t->pos == under->center) loads.push_back(t->text);
  }
  CHECK(loads == std::vector<std::string>{"4"});  // robot 0 carries 4, robot 1 nothing
}

TEST_CASE("render: HUD shows time, distance so far, delivered count and method", "[render]") {
  const Scene scene = scene_at(20.0);
  CHECK(has_text(scene, "vcst-rcp"));
  CHECK(has_text(scene, "20.0 s"));
  CHECK(has_text(scene, "50 m"));  // robot 0: 5 + 30 m, robot 1: 15 m
  CHECK(has_text(scene, "0 / 4"));
  CHECK(has_text(scene_at(45.0), "3 / 4"));
  for (const TextItem& t : scene.texts) {
    if (t.layer == kLayerHud) CHECK(t.space == Space::kScreen);
  }
}

TEST_CASE("render: trails fade over the last seconds", "[render]") {
  SceneOptions options;
  options.trail_seconds = 10.0;
  const Scene scene = build_scene(hand_scenario(), hand_plan(), hand_log(), 25.0, options);
  const auto trails = in_layer(scene.polylines, kLayerTrails);
  REQUIRE(trails.size() == 2);
  const Polyline* t0 = trails[0];
  CHECK(t0->points.front().x == Approx(35.0));  // at 15 s
  CHECK(t0->points.back().x == Approx(40.0));   // at 25 s, halfway to (30, 50)
  CHECK(t0->alpha.front() < 0.5F * t0->alpha.back());
  CHECK(std::is_sorted(t0->alpha.begin(), t0->alpha.end()));
  options.trail_seconds = 0.0;
  const Scene none = build_scene(hand_scenario(), hand_plan(), hand_log(), 25.0, options);
  CHECK(in_layer(none.polylines, kLayerTrails).empty());
}

TEST_CASE("render: Voronoi cells are drawn for relay methods only", "[render]") {
  CHECK(in_layer(scene_at(0.0).map->polygons, kLayerCells).size() == 2);
  Plan baseline = hand_plan();
  baseline.method = "hungarian";
  baseline.generators.clear();
  baseline.cell_robot.clear();
  baseline.relays.clear();
  baseline.trunk.clear();
  sim::SimLog log = hand_log();
  log.method = "hungarian";
  for (sim::SimEvent& e : log.events) e.relay = -1;
  const Scene scene = build_scene(hand_scenario(), baseline, log, 0.0, SceneOptions{});
  CHECK(in_layer(scene.map->polygons, kLayerCells).empty());
  CHECK(in_layer(scene.map->polylines, kLayerTrunk).empty());
  SceneOptions always;
  always.cells = CellMode::kAlways;
  CHECK(
      in_layer(build_scene(hand_scenario(), baseline, log, 0.0, always).map->polygons, kLayerCells)
          .size() == 2);
}

TEST_CASE("render: summary scene shows whole paths and relayed totals", "[render]") {
  const Scene scene = build_summary_scene(hand_scenario(), hand_plan(), hand_log(), {});
  const auto paths = in_layer(scene.polylines, kLayerTrails);
  REQUIRE(paths.size() == 2);
  CHECK(paths[0]->points.size() == 5);  // (25,30) (20,30) (50,30) (30,50) (10,10)
  CHECK(has_text(scene, "191 m"));      // the simulator's odometry
  CHECK(has_text(scene, "4 / 4"));
  CHECK(relay_label(scene) == "2");  // two packages passed relay 0 in all
  for (const Disc* g : in_layer(scene.discs, kLayerGoals)) {
    CHECK_FALSE(same_colour(g->fill, goal_disc(scene_at(0.0), g->ref)->fill));
  }
}

TEST_CASE("render: check_log_matches refuses a log of another run", "[render]") {
  const Scenario scenario = hand_scenario();
  const Plan plan = hand_plan();
  CHECK_NOTHROW(check_log_matches(scenario, plan, hand_log()));
  sim::SimLog log = hand_log();
  log.robots = 3;
  CHECK_THROWS_WITH(check_log_matches(scenario, plan, log),
                    Catch::Contains("3 robots") && Catch::Contains("scenario has 2"));
  log = hand_log();
  log.packages = 5;
  CHECK_THROWS_AS(check_log_matches(scenario, plan, log), InputError);
  log = hand_log();
  log.method = "cvrp";
  CHECK_THROWS_WITH(check_log_matches(scenario, plan, log), Catch::Contains("'cvrp'"));
  log = hand_log();
  log.scenario_hash = 0x1234;
  CHECK_NOTHROW(check_log_matches(scenario, plan, log));  // nothing expected: not compared
  CHECK_NOTHROW(check_log_matches(scenario, plan, log, {.scenario_hash = 0x1234}));
  CHECK_THROWS_WITH(check_log_matches(scenario, plan, log,
                                      {.scenario_hash = 0x9999, .log_file = "run/log.jsonl"}),
                    Catch::Contains("run/log.jsonl") && Catch::Contains("scenario_hash"));
  log = hand_log();
  log.plan_hash = 7;
  CHECK_THROWS_AS(check_log_matches(scenario, plan, log, {.plan_hash = 8}), InputError);
  log = hand_log();
  log.poses[2].pos.pop_back();
  CHECK_THROWS_WITH(check_log_matches(scenario, plan, log), Catch::Contains("poses[2]"));
  log = hand_log();
  log.events[1].relay = 4;
  CHECK_THROWS_WITH(check_log_matches(scenario, plan, log), Catch::Contains("relay 4"));
}

TEST_CASE("render: the draw list of a run without limits is pinned", "[render]") {
  // Golden fingerprints of the hand run's frames and summary: a change to how unlimited runs
  // look must be deliberate, and say so where these numbers change. Changed when handoffs were
  // drawn: the hand run hands packages 2 and 3 over at relay 0 (stack, ring, link line, the
  // relay's size, the still's chain and caption); runs without handoffs are pinned below.
  // Changed again, with those below, when labels were placed (robots' ids and start triangles,
  // the scale bar and its strip under the map, relay counts placed round their markers, HUD
  // text fitted to its column or panel, a legend row for ids, starts drawn on the path's row).
  // Recomputed, for the same scenes, when the fingerprint came to hash shapes in draw order.
  SceneOptions options;
  options.trail_seconds = 10.0;
  const Scene frame = build_scene(hand_scenario(), hand_plan(), hand_log(), 25.0, options);
  const Scene end = build_scene(hand_scenario(), hand_plan(), hand_log(), 60.0, options);
  const Scene summary = build_summary_scene(hand_scenario(), hand_plan(), hand_log(), {});
  CHECK(fingerprint(frame) == 0x26bf8a65af8c34d5ULL);
  CHECK(fingerprint(end) == 0x50f3d09463e13f9fULL);
  CHECK(fingerprint(summary) == 0xd3f1f7e8aec7f727ULL);
}

TEST_CASE("render: the draw list of a run without handoffs is pinned", "[render]") {
  // A plan with relays whose log never hands a package over (robot 0 delivers all four), and
  // the same run planned without relays: both must draw as they did before handoffs were drawn.
  sim::SimLog log = hand_log();
  log.events = {log_event(10, 8, 0, "pickup", {0, 1, 2, 3}), log_event(20, 18, 0, "deliver", {1}),
                log_event(30, 28, 0, "deliver", {0}),        log_event(40, 38, 0, "deliver", {2}),
                log_event(50, 48, 0, "deliver", {3}),        log_event(50, 50, 0, "finish", {})};
  Plan baseline = hand_plan();
  baseline.method = "hungarian";
  baseline.generators.clear();
  baseline.cell_robot.clear();
  baseline.relays.clear();
  baseline.trunk.clear();
  sim::SimLog baseline_log = log;
  baseline_log.method = "hungarian";
  SceneOptions options;
  options.trail_seconds = 10.0;
  const Scenario s = hand_scenario();
  CHECK(fingerprint(build_scene(s, hand_plan(), log, 25.0, options)) == 0xe4dcb322110208dcULL);
  CHECK(fingerprint(build_summary_scene(s, hand_plan(), log, {})) == 0x26c0c919d7ffae93ULL);
  CHECK(fingerprint(build_scene(s, baseline, baseline_log, 25.0, options)) ==
        0x4e2bc23923a9e7ddULL);
  CHECK(fingerprint(build_summary_scene(s, baseline, baseline_log, {})) == 0x488358e2ba1f7460ULL);
  SceneOptions panel;
  panel.hud = false;
  panel.title = "vcst-rcp";
  CHECK(fingerprint(build_summary_scene(s, hand_plan(), log, panel)) == 0x3b8d80eb5db134e7ULL);
}
