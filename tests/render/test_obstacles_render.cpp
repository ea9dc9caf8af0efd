// Walls and shelves on the map (docs/renderer.md, "Obstacles" and "Layers"): obstacle pixels
// where the obstacles are, a workspace shaped like an L drawn as its outline, the layers' order,
// the triangles of polygons that are not convex, planned paths along every travel, and the map
// layer built once per replay. Small scenarios written inline.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "planner/geometry/polygon.hpp"
#include "render/draw.hpp"
#include "render/scene.hpp"
#include "tests/support/scene_queries.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
using relayfleet::testing::in_layer;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 360;

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// 100 m x 60 m with a 20 m x 20 m shelf in the middle; robot 1 stands on the shelf's centre (as
// a test of what is drawn on top, not a place a robot could be).
Scenario shelf_scenario() {
  Scenario s;
  s.workspace = rectangle(0, 0, 100, 60);
  s.obstacles = {rectangle(40, 20, 60, 40)};
  s.depot = {10, 10};
  s.goals = {{90, 50}};
  s.robots = {{10, 50}, {50, 30}};
  s.capacity = 2;
  return s;
}

Plan plan_for(const Scenario& s) {
  Plan p;
  p.method = "hungarian";
  for (int m = 0; m < s.fleet_size(); ++m) p.timelines.push_back({m, {}});
  return p;
}

sim::SimLog log_for(const Scenario& s) {
  sim::SimLog log;
  log.method = "hungarian";
  log.robots = s.fleet_size();
  log.packages = s.packages();
  log.poses = {{0, s.robots, std::vector<int>(s.robots.size(), 0)},
               {10, s.robots, std::vector<int>(s.robots.size(), 0)}};
  return log;
}

// The colour at a world point of the drawn frame, within `tolerance` per channel of `expected`.
bool pixel_is(const Image& image, const Scene& scene, Vec2 world, Rgba expected,
              int tolerance = 3) {
  const Vec2 px = world_to_pixel(scene, image.height, world);
  const int x = static_cast<int>(px.x);
  const int y = static_cast<int>(px.y);
  REQUIRE(x >= 0);
  REQUIRE(y >= 0);
  REQUIRE(x < image.width);
  REQUIRE(y < image.height);
  const std::uint8_t* p = image.pixel(x, y);
  const float want[3] = {expected.r, expected.g, expected.b};
  for (int c = 0; c < 3; ++c) {
    const int v = static_cast<int>(want[c] * 255.0F + 0.5F);
    if (std::abs(p[c] - v) > tolerance) {
      UNSCOPED_INFO("pixel (" << x << ", " << y << ") channel " << c << " is " << int{p[c]}
                              << ", expected " << v);
      return false;
    }
  }
  return true;
}

Image draw(const Scene& scene, int msaa = 0) {
  SceneRenderer renderer(kWidth, kHeight, msaa);
  Image image;
  renderer.draw(scene, &image);
  return image;
}

double triangles_area(const std::vector<Vec2>& p, const std::vector<int>& t) {
  double a = 0.0;
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    const double c = cross(p[t[i]], p[t[i + 1]], p[t[i + 2]]);
    CHECK(c > 0.0);  // every triangle counter-clockwise
    a += 0.5 * c;
  }
  return a;
}

double area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

}  // namespace

TEST_CASE("render: ear clipping covers simple polygons exactly", "[render]") {
  const std::vector<Vec2> l_shape = {{0, 0}, {100, 0}, {100, 30}, {50, 30}, {50, 60}, {0, 60}};
  const std::vector<int> l = geometry::triangulate(l_shape);
  CHECK(l.size() == 3 * 4);
  CHECK(triangles_area(l_shape, l) == Approx(area(l_shape)));
  // A comb: five teeth up from a base, clockwise as written, with a straight run on the base.
  std::vector<Vec2> comb = {{0, 0}, {0, 10}};
  for (int k = 0; k < 5; ++k) {
    comb.push_back({4.0 * k + 2, 10});
    comb.push_back({4.0 * k + 2, 2});
    comb.push_back({4.0 * k + 4, 2});
    comb.push_back({4.0 * k + 4, 10});
  }
  comb.push_back({22, 10});
  comb.push_back({22, 0});
  comb.push_back({11, 0});  // on the base's straight run
  CHECK(area(comb) < 0.0);
  CHECK(triangles_area(comb, geometry::triangulate(comb)) == Approx(-area(comb)));
  CHECK(geometry::triangulate({{0, 0}, {1, 1}, {2, 2}}).empty());  // no area
  // The L's hull adds one triangular pocket at its missing corner.
  const std::vector<std::vector<Vec2>> pockets = geometry::hull_pockets(l_shape);
  REQUIRE(pockets.size() == 1);
  CHECK(area(pockets[0]) == Approx(0.5 * 50 * 30));
  CHECK(geometry::hull_pockets(rectangle(0, 0, 4, 3)).empty());
}

TEST_CASE("render: obstacles are drawn where they are, over the workspace and under robots",
          "[render][gl]") {
  const Scenario s = shelf_scenario();
  const Plan plan = plan_for(s);
  const sim::SimLog log = log_for(s);
  const SceneCache cache = prepare_scene(s, plan, log);
  const Scene scene = build_scene(s, plan, log, cache, 0.0, SceneOptions{});
  REQUIRE(scene.map != nullptr);
  const auto shelves = in_layer(scene.map->polygons, kLayerObstacles);
  REQUIRE(shelves.size() == 1);
  CHECK(in_layer(scene.map->polylines, kLayerObstacles).size() == 1);  // its outline
  // The map's layers: workspace under obstacles, obstacles under every per-frame shape.
  for (const FilledPolygon& p : scene.map->polygons) CHECK(p.layer < kFirstDynamicLayer);
  CHECK(kLayerWorkspace < kLayerObstacles);
  CHECK(kLayerObstacles < kLayerRobots);
  for (const int msaa : {0, 4}) {
    INFO("msaa " << msaa);
    const Image image = draw(scene, msaa);
    // The shelf's fill, inside its corners; the workspace round it; the robot on top of it.
    for (const Vec2 p : {Vec2{42, 22}, Vec2{58, 38}, Vec2{42, 38}, Vec2{45, 30}}) {
      CHECK(pixel_is(image, scene, p, palette::kObstacle));
    }
    for (const Vec2 p : {Vec2{37, 30}, Vec2{63, 30}, Vec2{50, 17}, Vec2{50, 43}}) {
      CHECK(pixel_is(image, scene, p, palette::kWorkspace));
    }
    CHECK(pixel_is(image, scene, {50, 30}, cache.robot_color[1]));
  }
  // Without the obstacle the same place is plain workspace.
  Scenario open = s;
  open.obstacles.clear();
  const Scene open_scene = build_scene(open, plan, log, 0.0, SceneOptions{});
  CHECK(in_layer(open_scene.map->polygons, kLayerObstacles).empty());
  CHECK(pixel_is(draw(open_scene), open_scene, {42, 22}, palette::kWorkspace));
}

TEST_CASE("render: an L-shaped workspace leaves its missing corner undrawn", "[render][gl]") {
  Scenario s = shelf_scenario();
  s.workspace = {{0, 0}, {100, 0}, {100, 30}, {50, 30}, {50, 60}, {0, 60}};
  s.obstacles.clear();
  s.robots = {{10, 50}, {80, 10}};
  s.goals = {{90, 20}};
  const Plan plan = plan_for(s);
  const sim::SimLog log = log_for(s);
  // With the robots' Voronoi cells, cut from the hull, tinting the map as well.
  for (const CellMode cells : {CellMode::kAuto, CellMode::kAlways}) {
    SceneOptions options;
    options.cells = cells;
    const Scene scene = build_scene(s, plan, log, 0.0, options);
    REQUIRE(scene.map != nullptr);
    CHECK(in_layer(scene.map->polygons, kLayerCells).size() ==
          (cells == CellMode::kAlways ? 2U : 0U));
    const auto fill = in_layer(scene.map->polygons, kLayerWorkspace);
    REQUIRE(fill.size() == 1);
    CHECK(fill[0]->triangles.size() == 3 * 4);
    const Image image = draw(scene);
    // The missing corner is background, well inside it and near its inner corner.
    for (const Vec2 p : {Vec2{75, 45}, Vec2{55, 35}, Vec2{95, 55}}) {
      CHECK(pixel_is(image, scene, p, palette::kBackground));
    }
    if (cells == CellMode::kAuto) {  // untinted: the workspace's own white
      for (const Vec2 p : {Vec2{25, 45}, Vec2{45, 55}, Vec2{75, 20}, Vec2{95, 25}}) {
        CHECK(pixel_is(image, scene, p, palette::kWorkspace));
      }
    } else {  // tinted, so neither white nor background
      CHECK_FALSE(pixel_is(image, scene, {25, 45}, palette::kWorkspace));
      CHECK_FALSE(pixel_is(image, scene, {25, 45}, palette::kBackground));
    }
    // The outline's inner corner is drawn in ink.
    CHECK(pixel_is(image, scene, {50, 30}, palette::kInk, 40));
  }
}

TEST_CASE("render: an obstacle that is not convex is filled by its triangles", "[render][gl]") {
  Scenario s = shelf_scenario();
  // A U opening upwards: arms at x 30-40 and 60-70, a base at y 10-20, clockwise as written.
  s.obstacles = {{{30, 50}, {40, 50}, {40, 20}, {60, 20}, {60, 50}, {70, 50}, {70, 10}, {30, 10}}};
  s.robots = {{10, 50}, {90, 50}};
  const Plan plan = plan_for(s);
  const sim::SimLog log = log_for(s);
  const Scene scene = build_scene(s, plan, log, 0.0, SceneOptions{});
  const auto u = in_layer(scene.map->polygons, kLayerObstacles);
  REQUIRE(u.size() == 1);
  CHECK(triangles_area(u[0]->points, u[0]->triangles) == Approx(2 * 10 * 40 + 20 * 10));
  const Image image = draw(scene);
  for (const Vec2 p : {Vec2{35, 40}, Vec2{65, 40}, Vec2{50, 15}, Vec2{35, 15}}) {
    CHECK(pixel_is(image, scene, p, palette::kObstacle));
  }
  CHECK(pixel_is(image, scene, {50, 35}, palette::kWorkspace));  // inside the U's notch
}

TEST_CASE("render: the map layer is built once per replay and drawn once", "[render][gl]") {
  const Scenario s = shelf_scenario();
  const Plan plan = plan_for(s);
  const sim::SimLog log = log_for(s);
  SceneOptions options;
  options.trail_seconds = 5.0;
  const SceneCache cache = prepare_scene(s, plan, log, options);
  REQUIRE(cache.map != nullptr);
  SceneRenderer renderer(kWidth, kHeight, 0);
  Image frame;
  int frames = 0;
  for (int f = 0; f <= 10; ++f) {
    const Scene scene = build_scene(s, plan, log, cache, f, options);
    CHECK(scene.map == cache.map);  // shared, not rebuilt
    if (renderer.draw_next(scene, &frame)) ++frames;
  }
  if (renderer.finish(&frame)) ++frames;
  CHECK(frames == 11);
  CHECK(renderer.stats().frames == 11);
  CHECK(renderer.stats().map_tessellations == 1);
  CHECK(renderer.stats().background_draws == 1);
  // Another layout (a comparison panel's title strip) gets a map of its own, drawn anew.
  SceneOptions panel = options;
  panel.hud = false;
  panel.title = "hungarian";
  const Scene other = build_scene(s, plan, log, cache, 0.0, panel);
  REQUIRE(other.map != nullptr);
  CHECK(other.map != cache.map);
  renderer.draw(other, &frame);
  CHECK(renderer.stats().map_tessellations == 2);
  CHECK(pixel_is(frame, other, {45, 30}, palette::kObstacle));
}

TEST_CASE("render: the still draws planned paths along every travel round obstacles", "[render]") {
  const Scenario s = shelf_scenario();
  Plan plan = plan_for(s);
  // Robot 0 goes round the shelf's lower corners to the goal: three travels back to back.
  plan.timelines[0].actions = {
      make_action(ActionKind::kTravel, {38, 18}), make_action(ActionKind::kTravel, {62, 18}),
      make_action(ActionKind::kPickup, {62, 18}, {0}), make_action(ActionKind::kTravel, {90, 50}),
      make_action(ActionKind::kDeliver, {90, 50}, {0})};
  const sim::SimLog log = log_for(s);
  const Scene still = build_summary_scene(s, plan, log, SceneOptions{});
  const auto paths = in_layer(still.polylines, kLayerTrails, 0);
  REQUIRE(paths.size() == 1);
  CHECK(paths[0]->points == std::vector<Vec2>{{10, 50}, {38, 18}, {62, 18}, {90, 50}});
  // Robot 1 plans no travel: its logged path, which never moves, is left out.
  CHECK(in_layer(still.polylines, kLayerTrails, 1).empty());
  // The still shows the shelf too, and the legend explains it.
  REQUIRE(still.map != nullptr);
  CHECK(in_layer(still.map->polygons, kLayerObstacles).size() == 1);
  CHECK(relayfleet::testing::has_text(still, "wall or shelf"));
}

TEST_CASE("render: a warehouse of a thousand shelves", "[render][gl]") {
  // 25 x 40 shelves of 10 m x 2 m with 1 m aisles in a 321 m x 123 m hall.
  Scenario s;
  s.workspace = rectangle(0, 0, 321, 123);
  for (int col = 0; col < 25; ++col) {
    for (int row = 0; row < 40; ++row) {
      const double x = 23.0 + 11.0 * col;
      const double y = 2.0 + 3.0 * row;
      s.obstacles.push_back(rectangle(x, y, x + 10, y + 2));
    }
  }
  s.depot = {5, 60};
  s.goals = {{316, 60}};
  s.robots = {{5, 10}, {316, 110}};
  const Plan plan = plan_for(s);
  const sim::SimLog log = log_for(s);
  const SceneCache cache = prepare_scene(s, plan, log);
  REQUIRE(cache.map != nullptr);
  CHECK(in_layer(cache.map->polygons, kLayerObstacles).size() == 1000);
  const Scene scene = build_scene(s, plan, log, cache, 0.0, SceneOptions{});
  SceneRenderer renderer(1280, 720, 0);
  Image image;
  renderer.draw(scene, &image);
  // Shelf middles are shelf, the open ends of the hall workspace.
  for (const Vec2 p : {Vec2{28, 3}, Vec2{160, 63}, Vec2{292, 120}}) {
    CHECK(pixel_is(image, scene, p, palette::kObstacle, 12));
  }
  CHECK(pixel_is(image, scene, {12, 30}, palette::kWorkspace));
  CHECK(pixel_is(image, scene, {310, 30}, palette::kWorkspace));
}
