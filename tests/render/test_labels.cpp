// The map's labels and the HUD's text (docs/renderer.md, "Labels"): text boxes that hold the ink
// drawn, no two labels or texts overlapping and none outside its frame, map or panel, robots'
// ids, start triangles, shades within a zone and the scale bar; on hand crowds and on the busiest
// run of every shipped world.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "render/draw.hpp"
#include "render/labels.hpp"
#include "render/scene.hpp"
#include "render/scene_parts.hpp"
#include "render/text_metrics.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using namespace relayfleet::render;

using relayfleet::testing::log_event;

namespace {

constexpr double kEps = 1e-9;  // frame units: boxes that touch after rounding do not overlap

ScreenBox shrunk(const ScreenBox& b) {
  return {b.x0 + kEps, b.y0 + kEps, b.x1 - kEps, b.y1 - kEps};
}

std::string describe(const ScreenBox& b) {
  return "[" + std::to_string(b.x0) + ", " + std::to_string(b.y0) + " .. " + std::to_string(b.x1) +
         ", " + std::to_string(b.y1) + "]";
}

// The layout rules: labels and texts inside the frame, map labels inside the map area, the HUD's
// text inside its panel, and no two labels and no two texts overlapping. Returns the number of
// broken rules (each also a failed CHECK).
int check_layout(const Scene& scene) {
  int broken = 0;
  auto rule = [&](bool ok, const std::string& what) {
    if (!ok) {
      ++broken;
      FAIL_CHECK(what);
    }
  };
  const ScreenBox frame{-kEps, -kEps, scene.aspect + kEps, 1.0 + kEps};
  const ViewFit fit = fit_view(scene.world_view, scene.map_area);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    rule(contains(frame, scene.labels[i]), "label outside the frame " + describe(scene.labels[i]));
    for (std::size_t j = i + 1; j < scene.labels.size(); ++j) {
      rule(!overlaps(shrunk(scene.labels[i]), shrunk(scene.labels[j])),
           "labels overlap " + describe(scene.labels[i]) + " " + describe(scene.labels[j]));
    }
  }
  std::vector<ScreenBox> boxes;
  for (const TextItem& t : scene.texts) boxes.push_back(text_box(t, fit));
  const ScreenBox map{scene.map_area.x0 - kEps, scene.map_area.y0 - kEps, scene.map_area.x1 + kEps,
                      scene.map_area.y1 + kEps};
  const ScreenBox panel{scene.panel.x0 - kEps, scene.panel.y0 - kEps, scene.panel.x1 + kEps,
                        scene.panel.y1 + kEps};
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TextItem& t = scene.texts[i];
    rule(contains(frame, boxes[i]), "'" + t.text + "' outside the frame " + describe(boxes[i]));
    if (t.layer == kLayerLabels) {
      rule(contains(map, boxes[i]), "'" + t.text + "' outside the map " + describe(boxes[i]));
    }
    const bool in_panel =
        scene.panel.x1 > scene.panel.x0 && t.space == Space::kScreen && t.pos.x >= scene.panel.x0;
    if (in_panel) {
      rule(contains(panel, boxes[i]), "'" + t.text + "' outside the panel " + describe(boxes[i]));
    }
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      rule(!overlaps(shrunk(boxes[i]), shrunk(boxes[j])),
           "'" + t.text + "' overlaps '" + scene.texts[j].text + "' " + describe(boxes[i]) + " " +
               describe(boxes[j]));
    }
  }
  return broken;
}

// A crowd: twelve robots within a few metres of each other next to the depot, ten relays a
// metre apart holding packages, in a 100 m x 60 m workspace.
struct Crowd {
  Scenario scenario;
  Plan plan;
  sim::SimLog log;
};

Crowd crowd() {
  Crowd c;
  Scenario& s = c.scenario;
  s.workspace = testing::rectangle(100, 60);
  s.depot = {48, 30};
  for (int k = 0; k < 20; ++k) s.goals.push_back({5.0 + 4.5 * k, k % 2 == 0 ? 8.0 : 52.0});
  for (int m = 0; m < 12; ++m) s.robots.push_back({50.0 + 1.5 * (m % 4), 28.0 + 1.5 * (m / 4)});
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.world = "crowd";
  Plan& p = c.plan;
  p.method = "vcst-rcp";
  for (int m = 0; m < 12; ++m) p.timelines.push_back({m, {}});
  for (int r = 0; r < 10; ++r) p.relays.push_back({55.0 + 1.0 * r, 33.0});
  sim::SimLog& log = c.log;
  log.method = "vcst-rcp";
  log.robots = 12;
  log.packages = 20;
  std::vector<int> load(12, 2);
  log.poses = {{0, s.robots, load}, {100, s.robots, load}};
  for (int r = 0; r < 10; ++r) log.events.push_back(log_event(10 + r, 9 + r, r, "deposit", {r}, r));
  for (int k = 10; k < 20; ++k)
    log.events.push_back(log_event(50 + k, 49 + k, k % 12, "deliver", {k}));
  log.summary.makespan = 100;
  log.summary.packages = 20;
  return c;
}

int tag_count(const Scene& scene) {
  int n = 0;
  for (const FilledPolygon& p : scene.polygons) n += p.layer == kLayerLabels ? 1 : 0;
  return n;
}

bool same_rgb(Rgba a, Rgba b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

double hue(Rgba c) {
  const double hi = std::max({c.r, c.g, c.b});
  const double lo = std::min({c.r, c.g, c.b});
  const double d = hi - lo;
  double h = hi == c.r   ? (c.g - c.b) / d
             : hi == c.g ? (c.b - c.r) / d + 2.0
                         : (c.r - c.g) / d + 4.0;
  return std::fmod(h / 6.0 + 1.0, 1.0);
}

}  // namespace

TEST_CASE("labels: the placer keeps labels apart, inside its bounds, in order of priority",
          "[render]") {
  LabelPlacer placer({0, 0, 1, 1});
  placer.add_marker({0.4, 0.4, 0.6, 0.6});
  const std::vector<ScreenBox> around = candidates_around({0.4, 0.4, 0.6, 0.6}, 0.1, 0.05, 0.01);
  REQUIRE(around.size() == 8);
  for (const ScreenBox& c : around) CHECK_FALSE(overlaps(c, {0.4, 0.4, 0.6, 0.6}));
  CHECK(placer.place(around) == 0);  // right of the marker
  CHECK(placer.place(around) == 1);  // the right one is taken: upper right
  // A candidate over the marker is taken only when nothing else is free.
  CHECK(placer.place({{0.45, 0.45, 0.55, 0.55}, {0.0, 0.0, 0.1, 0.1}}) == 1);
  CHECK(placer.place({{0.45, 0.45, 0.55, 0.55}}) == 0);
  CHECK(placer.place({{0.45, 0.45, 0.55, 0.55}}) == -1);  // a label is there now
  CHECK(placer.place({{0.95, 0.0, 1.05, 0.1}}) == -1);    // outside the bounds
  for (std::size_t i = 0; i < placer.placed().size(); ++i) {
    for (std::size_t j = i + 1; j < placer.placed().size(); ++j) {
      CHECK_FALSE(overlaps(placer.placed()[i], placer.placed()[j]));
    }
  }
}

TEST_CASE("labels: a crowd of robots and relays gets labels that do not overlap", "[render]") {
  const Crowd c = crowd();
  for (const double aspect : {16.0 / 9.0, 4.0 / 3.0, 1.0}) {
    INFO("aspect " << aspect);
    SceneOptions options;
    options.aspect = aspect;
    for (const double t : {0.0, 30.0, 100.0}) {
      INFO("t = " << t);
      const Scene scene = build_scene(c.scenario, c.plan, c.log, t, options);
      CHECK(check_layout(scene) == 0);
      CHECK(tag_count(scene) > 0);
    }
    const Scene still = build_summary_scene(c.scenario, c.plan, c.log, options);
    CHECK(check_layout(still) == 0);
    options.hud = false;
    options.title = "vcst-rcp";
    options.subtitle = "a subtitle long enough to need the whole width of a comparison panel";
    CHECK(check_layout(build_summary_scene(c.scenario, c.plan, c.log, options)) == 0);
  }
  // Relays whose diamonds touch share one label with their sum: ten relays, one package each.
  const Scene scene = build_scene(c.scenario, c.plan, c.log, 30.0, SceneOptions{});
  std::vector<std::string> counts;
  for (const TextItem& t : scene.texts) {
    if (t.layer == kLayerLabels && t.halo) counts.push_back(t.text);
  }
  CHECK(counts == std::vector<std::string>{"10"});
}

TEST_CASE("labels: every robot has its id on a tag in its colour and a start triangle",
          "[render]") {
  // Two robots far apart: nothing crowds their tags.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 60), {20, 30}, {{10, 10}, {90, 50}},
                                      {{25, 30}, {75, 30}}, 2);
  Plan plan;
  plan.method = "hungarian";
  plan.timelines = {{0, {}}, {1, {}}};
  sim::SimLog log;
  log.method = "hungarian";
  log.robots = 2;
  log.packages = 2;
  log.poses = {{0, s.robots, {0, 0}}, {10, {{30, 30}, {70, 20}}, {1, 0}}};
  const Scene scene = build_scene(s, plan, log, 10.0, SceneOptions{});
  CHECK(check_layout(scene) == 0);
  for (int m = 0; m < 2; ++m) {
    INFO("robot " << m);
    const Disc* disc = nullptr;
    for (const Disc& d : scene.discs) {
      if (d.layer == kLayerRobots && d.ref == m) disc = &d;
    }
    REQUIRE(disc != nullptr);
    const FilledPolygon* tag = nullptr;
    const FilledPolygon* start = nullptr;
    for (const FilledPolygon& p : scene.polygons) {
      if (p.layer == kLayerLabels && p.ref == m) tag = &p;
      if (p.layer == kLayerStarts && p.ref == m) start = &p;
    }
    REQUIRE(tag != nullptr);
    REQUIRE(start != nullptr);
    CHECK(same_rgb(tag->color, disc->fill));
    CHECK(same_rgb(start->color, disc->fill));
    // The tag is beside the disc (within two radii of it), the triangle round the start.
    Vec2 tag_centre;
    for (const Vec2 p : tag->points) tag_centre = tag_centre + 0.25 * p;
    CHECK(distance(tag_centre, disc->center) < 3.0 * disc->radius);
    CHECK(distance(tag_centre, disc->center) > disc->radius);
    Vec2 start_centre;
    for (const Vec2 p : start->points) start_centre = start_centre + (1.0 / 3.0) * p;
    CHECK(distance(start_centre, s.robots[m]) < 1e-9);
    const auto id = std::find_if(scene.texts.begin(), scene.texts.end(), [&](const TextItem& t) {
      return t.layer == kLayerLabels && t.ref == m && t.text == std::to_string(m);
    });
    CHECK(id != scene.texts.end());
  }
}

TEST_CASE("labels: the robots of one zone take distinct shades of its colour", "[render]") {
  world::World w = io::load_world_file(RELAYFLEET_SOURCE_DIR "/worlds/zoned-floors.yaml");
  const Scenario s = world::sample_scenario(w, 1);
  Plan plan;
  plan.method = "hungarian";
  for (int m = 0; m < s.fleet_size(); ++m) plan.timelines.push_back({m, {}});
  sim::SimLog log;
  log.method = "hungarian";
  log.robots = s.fleet_size();
  log.packages = s.packages();
  const SceneCache cache = prepare_scene(s, plan, log);
  for (std::size_t z = 0; z < s.zones.size(); ++z) {
    const Rgba zone = cache.zone_color[z];
    const std::vector<int>& robots = s.zones[z].robots;
    INFO("zone " << z << ", " << robots.size() << " robots");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Rgba a = cache.robot_color[robots[i]];
      CHECK(std::abs(hue(a) - hue(zone)) < 0.02);  // recognisably the zone's hue
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const Rgba b = cache.robot_color[robots[j]];
        // Lightness apart by a step a reader sees (0.15 of the range at five robots).
        const double la = 0.5 * (std::max({a.r, a.g, a.b}) + std::min({a.r, a.g, a.b}));
        const double lb = 0.5 * (std::max({b.r, b.g, b.b}) + std::min({b.r, b.g, b.b}));
        CHECK(std::abs(la - lb) > 0.12);
      }
    }
  }
  // A zone's only robot keeps the zone's colour.
  CHECK(same_rgb(shade(palette::kRobots[3], 0, 1), palette::kRobots[3]));
}

TEST_CASE("labels: the scale bar shows a round length under the map", "[render]") {
  for (const double width : {7.0, 120.0, 240.0, 800.0, 2000.0, 15000.0}) {
    INFO("width " << width);
    Scenario s =
        testing::hand_scenario(testing::rectangle(width, width / 2), {1, 1}, {{2, 2}}, {{3, 3}}, 1);
    Plan plan;
    plan.method = "hungarian";
    plan.timelines = {{0, {}}};
    sim::SimLog log;
    log.method = "hungarian";
    log.robots = 1;
    log.packages = 1;
    const Scene scene = build_scene(s, plan, log, 0.0, SceneOptions{});
    CHECK(check_layout(scene) == 0);
    const auto label = std::find_if(scene.texts.begin(), scene.texts.end(), [](const TextItem& t) {
      return t.text.size() > 2 && (t.text.ends_with(" m") || t.text.ends_with(" km"));
    });
    REQUIRE(label != scene.texts.end());
    const double metres = std::stod(label->text) * (label->text.ends_with(" km") ? 1000.0 : 1.0);
    const double mantissa = metres / std::pow(10.0, std::floor(std::log10(metres)));
    CHECK((std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
           std::abs(mantissa - 5.0) < 1e-9));
    CHECK(metres <= 0.25 * width);
    CHECK(metres > 0.1 * width);
    // The bar: its length is the label's at the map's scale, and it lies below the map.
    const ViewFit fit = fit_view(scene.world_view, scene.map_area);
    const auto bar = std::find_if(
        scene.polylines.begin(), scene.polylines.end(),
        [](const Polyline& l) { return l.points.size() == 4 && l.space == Space::kScreen; });
    REQUIRE(bar != scene.polylines.end());
    CHECK(bar->points[2].x - bar->points[1].x == Approx(metres * fit.scale));
    CHECK(bar->points[1].y > fit.to_frame({0, 0}).y);
  }
}

TEST_CASE("labels: text boxes hold every pixel the painter draws", "[render][gl]") {
  // One string at a time on a black frame at three sizes; the box must hold every lit pixel.
  std::vector<TextItem> items;
  int k = 0;
  for (const char* text : {"0 / 18 robots", "Hg|jy(Q)", "12", "relay: unused, sized by relayed"}) {
    for (const bool bold : {false, true}) {
      for (const bool halo : {false, true}) {
        const HAlign h = static_cast<HAlign>(k % 3);
        const VAlign v = static_cast<VAlign>((k / 3) % 3);
        items.push_back({.text = text,
                         .pos = {0.8, 0.5},
                         .size = k % 2 == 0 ? 0.0165 : 0.036,
                         .color = rgb_hex(0xFFFFFF),
                         .h_align = h,
                         .v_align = v,
                         .halo = halo,
                         .bold = bold});
        ++k;
      }
    }
  }
  for (const auto& [width, height] : {std::pair{1280, 720}, {1920, 1080}, {2560, 1440}}) {
    SceneRenderer renderer(width, height, 0);
    for (const TextItem& item : items) {
      INFO(width << "x" << height << " '" << item.text << "' size " << item.size << " bold "
                 << item.bold << " halo " << item.halo);
      Scene scene;
      scene.aspect = 16.0 / 9.0;
      scene.background = rgb_hex(0x000000);
      scene.texts = {item};
      Image image;
      renderer.draw(scene, &image);
      const ScreenBox box = text_box(item, ViewFit{});
      int lit = 0;
      int outside = 0;
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          const std::uint8_t* p = image.pixel(x, y);
          if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
          ++lit;
          const bool in = x >= std::floor(box.x0 * height) && x + 1 <= std::ceil(box.x1 * height) &&
                          y >= std::floor(box.y0 * height) && y + 1 <= std::ceil(box.y1 * height);
          outside += in ? 0 : 1;
        }
      }
      CHECK(lit > 0);
      CHECK(outside == 0);
    }
  }
}

TEST_CASE("labels: the busiest run of every shipped world lays out without overlaps",
          "[render][slow]") {
  // Per world: vcst-rcp's run, and for worlds with limits relay's as well (without limits
  // relay's best candidate is a route plan that hands nothing over, docs/relay.md); the one
  // whose log has the most deposits at relays is checked, at 25 instants of its replay and in
  // its still, in a 16:9 frame and (the still) as a comparison panel, and nearly every robot's
  // id must find a place.
  // Also the still of docs/renderer.md (small-sparse seed 3 with every limit), whose HUD holds
  // the most rows: figures, deadline, range bars, the legend of every limit and a chain.
  std::vector<std::string> files = testing::world_files();
  for (const auto& f : testing::limit_world_files()) files.push_back(f);
  for (const auto& f : testing::scale_world_files()) files.push_back(f);
  files.push_back(RELAYFLEET_SOURCE_DIR "/docs/figures/limits/scenario.json");
  sim::SimConfig config;
  config.dt = 0.25;
  for (const std::string& file : files) {
    const bool json = file.ends_with(".json");
    const Scenario s =
        json ? io::load_scenario_file(file) : world::sample_scenario(io::load_world_file(file), 1);
    const bool limited = s.has_limits();
    std::vector<std::string> methods = {"vcst-rcp"};
    if (limited) methods.push_back("relay");
    Plan best_plan;
    sim::SimLog best_log;
    long best = -1;
    for (const std::string& name : methods) {
      const methods::MethodInfo* method = methods::find_method(name);
      REQUIRE(method != nullptr);
      ParamList given;
      if (methods::find_param(*method, "iterations") != nullptr)
        given.emplace_back("iterations", 20LL);
      std::vector<methods::ParamProblem> problems;
      const methods::ParamValues params = methods::resolve_params(*method, given, &problems);
      REQUIRE(problems.empty());
      Plan plan = methods::run_method(*method, s, params);
      sim::SimLog log = sim::simulate(s, plan, config);
      const long deposits =
          std::count_if(log.events.begin(), log.events.end(),
                        [](const sim::SimEvent& e) { return e.kind == "deposit"; });
      if (deposits > best) {
        best = deposits;
        best_plan = std::move(plan);
        best_log = std::move(log);
      }
    }
    INFO(file << " with " << best_plan.method << ", " << best << " deposits");
    const SceneCache cache = prepare_scene(s, best_plan, best_log);
    SceneOptions options;
    options.trail_seconds = cache.end_time / 40.0;
    options.handoff_seconds = cache.end_time / 40.0;
    int tags = 0;  // robots' ids placed, over all frames and the still
    for (int i = 0; i <= 24; ++i) {
      const double t = cache.end_time * i / 24.0;
      INFO("t = " << t);
      const Scene scene = build_scene(s, best_plan, best_log, cache, t, options);
      CHECK(check_layout(scene) == 0);
      tags += tag_count(scene);
    }
    const Scene still = build_summary_scene(s, best_plan, best_log, options);
    CHECK(check_layout(still) == 0);
    tags += tag_count(still);
    // Crowds may leave an id out, but hardly ever (2 of about 5,000 at the time of writing).
    CHECK(tags >= 0.95 * 26 * s.fleet_size());
    SceneOptions panel;
    panel.aspect = 0.91;
    panel.hud = false;
    panel.title = best_plan.method;
    panel.subtitle = "113.10 km   makespan 17243.6 s   300/300 delivered";
    CHECK(check_layout(build_summary_scene(s, best_plan, best_log, panel)) == 0);
  }
}
