// Handoffs in the renderer (docs/renderer.md): chains and handoff events extracted from a hand
// log, and what the frames and the still draw of them. Three robots in a 120 m x 60 m strip:
// robot 0 takes packages 0, 1, 3 from the depot to relay 0, robot 1 takes them on, delivers 1
// and leaves 0 and 3 at relay 1, where robot 2 collects them from relay 2 (the same point) and
// delivers both. Package 2 goes straight from the depot to its goal with robot 0.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "render/draw.hpp"
#include "render/handoffs.hpp"
#include "render/replay.hpp"
#include "render/scene.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scene_queries.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
using relayfleet::testing::has_text;
using relayfleet::testing::in_layer;

using relayfleet::testing::log_event;

namespace {

Scenario relay_scenario() {
  Scenario s;
  s.workspace = {{0, 0}, {120, 0}, {120, 60}, {0, 60}};
  s.depot = {10, 30};
  s.goals = {{110, 50}, {60, 55}, {20, 10}, {110, 10}};
  s.robots = {{10, 30}, {60, 30}, {100, 30}};
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.world = "relay-strip";
  return s;
}

// Relays 1 and 2 share a point; no generators, so robots keep the palette's first colours.
Plan relay_plan() {
  Plan p;
  p.method = "relay";
  p.timelines = {{0, {}}, {1, {}}, {2, {}}};
  p.relays = {{40, 30}, {80, 30}, {80, 30}};
  return p;
}

sim::SimLog relay_log() {
  sim::SimLog log;
  log.method = "relay";
  log.robots = 3;
  log.packages = 4;
  using P = sim::PoseSample;
  log.poses = {P{0, {{10, 30}, {60, 30}, {100, 30}}, {0, 0, 0}},
               P{2, {{10, 30}, {50, 30}, {100, 30}}, {4, 0, 0}},
               P{20, {{40, 30}, {42, 30}, {100, 30}}, {4, 0, 0}},
               P{22, {{40, 30}, {42, 30}, {100, 30}}, {1, 0, 0}},
               P{24, {{36, 28}, {40, 30}, {95, 30}}, {1, 0, 0}},
               P{26, {{32, 24}, {40, 30}, {90, 30}}, {1, 3, 0}},
               P{40, {{20, 10}, {60, 55}, {80, 30}}, {1, 3, 0}},
               P{42, {{20, 10}, {60, 55}, {80, 30}}, {0, 2, 0}},
               P{52, {{20, 10}, {80, 30}, {80, 30}}, {0, 2, 0}},
               P{54, {{20, 10}, {80, 30}, {80, 30}}, {0, 0, 0}},
               P{56, {{20, 10}, {75, 35}, {80, 30}}, {0, 0, 0}},
               P{58, {{20, 10}, {70, 40}, {80, 30}}, {0, 0, 2}},
               P{70, {{20, 10}, {60, 45}, {110, 50}}, {0, 0, 2}},
               P{72, {{20, 10}, {60, 45}, {110, 50}}, {0, 0, 1}},
               P{84, {{20, 10}, {60, 45}, {110, 10}}, {0, 0, 1}},
               P{86, {{20, 10}, {60, 45}, {110, 10}}, {0, 0, 0}}};
  log.events = {
      log_event(2, 0, 0, "pickup", {0, 1, 2, 3}),   log_event(22, 20, 0, "deposit", {0, 1, 3}, 0),
      log_event(26, 24, 1, "pickup", {0, 1, 3}, 0), log_event(42, 40, 0, "deliver", {2}),
      log_event(42, 40, 1, "deliver", {1}),         log_event(42, 42, 0, "finish", {}),
      log_event(54, 52, 1, "deposit", {0, 3}, 1),   log_event(54, 54, 1, "finish", {}),
      log_event(58, 56, 2, "pickup", {0, 3}, 2),    log_event(72, 70, 2, "deliver", {0}),
      log_event(86, 84, 2, "deliver", {3}),         log_event(86, 86, 2, "finish", {})};
  log.summary.fleet_distance = 400.0;
  log.summary.makespan = 86.0;
  log.summary.delivered = 4;
  log.summary.packages = 4;
  return log;
}

// The same run without a handoff: robot 0 delivers everything itself.
sim::SimLog direct_log() {
  sim::SimLog log = relay_log();
  log.events = {log_event(2, 0, 0, "pickup", {0, 1, 2, 3}), log_event(40, 38, 0, "deliver", {2}),
                log_event(60, 58, 0, "deliver", {1}), log_event(80, 78, 0, "deliver", {0}),
                log_event(86, 84, 0, "deliver", {3})};
  return log;
}

bool same_colour(Rgba a, Rgba b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Half diagonal of relay r's diamond: its polygon's first point is (c.x + h, c.y).
double diamond_half(const Scene& scene, const Plan& plan, int r) {
  for (const FilledPolygon* p : in_layer(scene.polygons, kLayerRelays)) {
    if (p->ref == r) return p->points[0].x - plan.relays[r].x;
  }
  return -1.0;
}

}  // namespace

TEST_CASE("render handoffs: a package's chain lists its legs, robots and handoff points",
          "[render]") {
  const Scenario s = relay_scenario();
  const std::vector<PackageChain> chains = extract_chains(s, relay_plan(), relay_log());
  REQUIRE(chains.size() == 4);
  const PackageChain& c0 = chains[0];
  CHECK(c0.package == 0);
  REQUIRE(c0.legs.size() == 3);
  CHECK(c0.legs[0].robot == 0);
  CHECK(c0.legs[1].robot == 1);
  CHECK(c0.legs[2].robot == 2);
  CHECK(c0.legs[0].from.kind == StopKind::kOrigin);
  CHECK(c0.legs[0].from.pos == s.depot);
  CHECK(c0.legs[0].from.t == 0.0);
  CHECK(c0.legs[0].to.kind == StopKind::kRelay);
  CHECK(c0.legs[0].to.relay == 0);
  CHECK(c0.legs[0].to.t == 22.0);
  CHECK(c0.legs[1].from.relay == 0);
  CHECK(c0.legs[1].from.t == 24.0);
  CHECK(c0.legs[1].to.relay == 1);
  CHECK(c0.legs[2].from.relay == 2);  // picked up from the other relay at the same point
  CHECK(c0.legs[2].from.pos == Vec2{80, 30});
  CHECK(c0.legs[2].to.kind == StopKind::kGoal);
  CHECK(c0.legs[2].to.pos == s.goals[0]);
  CHECK(c0.legs[2].to.t == 72.0);
  CHECK(c0.delivered());
  CHECK(chains[1].legs.size() == 2);
  CHECK(chains[1].legs[1].to.kind == StopKind::kGoal);
  CHECK(chains[2].legs.size() == 1);
  CHECK(chains[3].legs.size() == 3);
  CHECK(describe_chain(c0) == "package 0: 3 legs, robots 0 -> 1 -> 2");
  CHECK(describe_chain(chains[2]) == "package 2: 1 leg, robot 0");
  CHECK(chain_caption(c0, 26) ==
        std::vector<std::string>{"package 0: 3 legs", "robots 0 -> 1 -> 2"});
  CHECK(chain_caption(c0, 13) ==
        std::vector<std::string>{"package 0: 3 legs", "robots 0 -> 1", "-> 2"});
}

TEST_CASE("render handoffs: the highlighted chain has the most legs, ties to the lowest id",
          "[render]") {
  const Scenario s = relay_scenario();
  // Packages 0 and 3 both have three legs.
  CHECK(pick_chain(extract_chains(s, relay_plan(), relay_log())) == 0);
  auto chain = [](int package, int legs) {
    PackageChain c{package, {}};
    for (int i = 0; i < legs; ++i) c.legs.push_back({i, {}, {StopKind::kGoal, -1, {}, 0.0}});
    return c;
  };
  CHECK(pick_chain({chain(0, 1), chain(1, 3), chain(2, 2), chain(3, 3)}) == 1);
  CHECK(pick_chain({chain(0, 2), chain(1, 4), chain(2, 4)}) == 1);
  CHECK(pick_chain({chain(0, 1), chain(1, 1)}) == -1);  // nobody hands anything over
  CHECK(pick_chain({}) == -1);
}

TEST_CASE("render handoffs: a run without handoffs has no chain and no handoff events",
          "[render]") {
  const Scenario s = relay_scenario();
  const sim::SimLog log = direct_log();
  const std::vector<PackageChain> chains = extract_chains(s, relay_plan(), log);
  for (const PackageChain& c : chains) CHECK(c.legs.size() == 1);
  CHECK(pick_chain(chains) == -1);
  CHECK(extract_handoffs(relay_plan(), log).empty());
  const Scene summary = build_summary_scene(s, relay_plan(), log, {});
  CHECK(in_layer(summary.polylines, kLayerChain).empty());
  CHECK(in_layer(summary.texts, kLayerChain).empty());
  const Scene frame = build_scene(s, relay_plan(), log, 30.0, {});
  CHECK(in_layer(frame.discs, kLayerHandoffs).empty());
  CHECK(in_layer(frame.polygons, kLayerHandoffs + 1).empty());
  CHECK(in_layer(frame.polylines, kLayerHandoffLinks).empty());
}

TEST_CASE("render handoffs: a package still on board ends its chain at the carrier", "[render]") {
  sim::SimLog log = relay_log();
  log.events.erase(log.events.begin() + 10);  // robot 2 never delivers package 3
  const std::vector<PackageChain> chains = extract_chains(relay_scenario(), relay_plan(), log);
  const PackageChain& c3 = chains[3];
  REQUIRE(c3.legs.size() == 3);
  CHECK(c3.legs[2].to.kind == StopKind::kOnBoard);
  CHECK(c3.legs[2].to.pos == Vec2{110, 10});  // robot 2's last pose
  CHECK_FALSE(c3.delivered());
  CHECK(describe_chain(c3) == "package 3: 3 legs, robots 0 -> 1 -> 2, not delivered");
}

TEST_CASE("render handoffs: deposits and pickups at relays over time", "[render]") {
  const Plan plan = relay_plan();
  CHECK(relay_points(plan.relays) == std::vector<int>{0, 1, 1});
  const std::vector<HandoffEvent> h = extract_handoffs(plan, relay_log());
  REQUIRE(h.size() == 4);  // the depot pickup and the deliveries are no handoffs
  CHECK(h[0].kind == HandoffKind::kDeposit);
  CHECK(h[0].robot == 0);
  CHECK(h[0].relay == 0);
  CHECK(h[0].packages == std::vector<int>{0, 1, 3});
  CHECK(h[0].at() == 22.0);  // the packages wait from the end of the deposit
  CHECK(h[0].event == 1);
  CHECK(h[1].kind == HandoffKind::kPickup);
  CHECK(h[1].robot == 1);
  CHECK(h[1].at() == 24.0);  // and are taken at the start of the pickup
  CHECK(h[1].t == 26.0);
  CHECK(h[2].kind == HandoffKind::kDeposit);
  CHECK(h[2].relay == 1);
  CHECK(h[2].point == 1);
  CHECK(h[3].kind == HandoffKind::kPickup);
  CHECK(h[3].robot == 2);
  CHECK(h[3].relay == 2);
  CHECK(h[3].point == 1);  // relay 2 is relay 1's point
  CHECK(h[3].at() == 56.0);
  CHECK(relay_throughput(plan, h) == std::vector<int>{3, 2, 2});
}

TEST_CASE("render handoffs: a handoff rings its point and links it to the robot, then fades",
          "[render]") {
  const Scenario s = relay_scenario();
  const Plan plan = relay_plan();
  const sim::SimLog log = relay_log();
  const SceneCache cache = prepare_scene(s, plan, log);
  SceneOptions options;
  options.handoff_seconds = 10.0;
  auto rings = [&](double t) {
    return in_layer(build_scene(s, plan, log, cache, t, options).discs, kLayerHandoffs).size();
  };
  CHECK(rings(21.0) == 0);  // the deposit is still in service
  const Scene early = build_scene(s, plan, log, cache, 22.5, options);
  const auto ring = in_layer(early.discs, kLayerHandoffs);
  REQUIRE(ring.size() == 1);
  CHECK(ring[0]->ref == 1);  // the deposit's log event
  CHECK(ring[0]->center == plan.relays[0]);
  CHECK_FALSE(same_colour(ring[0]->outline, cache.robot_color[0]));  // darkened
  CHECK(ring[0]->outline.b <= cache.robot_color[0].b);
  // Robot 0 is still at the relay at 22.5 s: no link yet. At 25 s it has left and robot 1's
  // pickup (started at 24 s) shows as well.
  CHECK(in_layer(early.polylines, kLayerHandoffLinks).empty());
  const Scene later = build_scene(s, plan, log, cache, 25.0, options);
  const auto later_rings = in_layer(later.discs, kLayerHandoffs);
  REQUIRE(later_rings.size() == 2);
  CHECK(later_rings[0]->radius > ring[0]->radius);  // the ring widens as it fades
  CHECK(later_rings[0]->outline.a < ring[0]->outline.a);
  const auto links = in_layer(later.polylines, kLayerHandoffLinks);
  REQUIRE(links.size() == 1);  // robot 1 is still picking up on the point
  CHECK(links[0]->ref == 1);
  CHECK(links[0]->points.front() == plan.relays[0]);
  CHECK(links[0]->points.back().x == Approx(34.0));  // robot 0 between (36, 28) and (32, 24)
  CHECK(links[0]->points.back().y == Approx(26.0));
  CHECK(rings(35.0) == 0);  // over 10 s after both
  options.handoff_seconds = 0.0;
  CHECK(rings(22.5) == 0);
}

TEST_CASE("render handoffs: packages waiting at a point stack in their depositors' colours",
          "[render]") {
  const Scenario s = relay_scenario();
  const Plan plan = relay_plan();
  // Robots 0 and 1 leave a package each at the shared point (relays 1 and 2); robot 2 takes
  // robot 0's.
  sim::SimLog log = relay_log();
  log.events = {log_event(30, 28, 0, "deposit", {2}, 1), log_event(32, 30, 1, "deposit", {1}, 2),
                log_event(42, 40, 2, "pickup", {2}, 1)};
  const SceneCache cache = prepare_scene(s, plan, log);
  // The stack's squares at t, copied out of the frame's draw list.
  auto stack = [&](double t) {
    std::vector<FilledPolygon> out;
    for (const FilledPolygon& p : build_scene(s, plan, log, cache, t, {}).polygons) {
      if (p.layer == kLayerHandoffs + 1) out.push_back(p);
    }
    return out;
  };
  CHECK(stack(29.0).empty());
  const auto both = stack(35.0);
  REQUIRE(both.size() == 2);
  CHECK(both[0].ref == 1);  // one marker for the point, named by relay 1
  CHECK(same_colour(both[0].color, cache.robot_color[0]));
  CHECK(same_colour(both[1].color, cache.robot_color[1]));
  CHECK(both[1].points[0].x > both[0].points[0].x);  // side by side, the earlier on the left
  CHECK(both[0].points[0].y > plan.relays[1].y);     // above the point's diamond
  const auto one = stack(41.0);
  REQUIRE(one.size() == 1);
  CHECK(same_colour(one[0].color, cache.robot_color[1]));
  // The point's count label agrees with its stack.
  const Scene frame = build_scene(s, plan, log, cache, 35.0, {});
  CHECK(has_text(frame, "2"));
}

TEST_CASE("render handoffs: points grow with the packages through them", "[render]") {
  const Scenario s = relay_scenario();
  const Plan plan = relay_plan();
  const Scene with = build_summary_scene(s, plan, relay_log(), {});
  const Scene without = build_summary_scene(s, plan, direct_log(), {});
  const double busiest = diamond_half(with, plan, 0);  // 3 packages
  const double second = diamond_half(with, plan, 1);   // 2 packages
  const double idle = diamond_half(without, plan, 0);
  CHECK(busiest > second);
  CHECK(second > idle);
  CHECK(diamond_half(without, plan, 1) == Approx(idle));
  CHECK(diamond_half(with, plan, 2) < 0.0);  // relay 2 is drawn as relay 1's marker
}

TEST_CASE("render handoffs: the still draws the chain with the most legs in its carriers' colours",
          "[render]") {
  const Scenario s = relay_scenario();
  const Plan plan = relay_plan();
  const sim::SimLog log = relay_log();
  const SceneCache cache = prepare_scene(s, plan, log);
  const Scene scene = build_summary_scene(s, plan, log, {});
  const auto lines = in_layer(scene.polylines, kLayerChain);
  REQUIRE(lines.size() == 9);  // three legs, each over a dark edge and a white casing
  const std::vector<Vec2> stops = {s.depot, plan.relays[0], plan.relays[1], s.goals[0]};
  for (int i = 0; i < 3; ++i) {
    const Polyline* core = lines[6 + i];
    INFO("leg " << i);
    CHECK(core->ref == i);
    CHECK(core->points == std::vector<Vec2>{stops[i], stops[i + 1]});
    CHECK(same_colour(core->color, cache.robot_color[i]));
    CHECK(core->color.a == 1.0F);
    CHECK(lines[3 + i]->width > core->width);  // the casing under it
  }
  CHECK(has_text(scene, "package 0: 3 legs"));
  CHECK(has_text(scene, "robots 0 -> 1 -> 2"));
  const auto ring = in_layer(scene.discs, kLayerChain);
  REQUIRE(ring.size() == 1);
  CHECK(ring[0]->center == s.goals[0]);
  // The replay's frames draw no chain.
  CHECK(in_layer(build_scene(s, plan, log, 86.0, {}).polylines, kLayerChain).empty());
}

TEST_CASE(
    "render handoffs: the still's pixels show each leg in its carrier's colour, same bytes "
    "every time",
    "[render][gl]") {
  const Scenario s = relay_scenario();
  const Plan plan = relay_plan();
  const sim::SimLog log = relay_log();
  const SceneCache cache = prepare_scene(s, plan, log);
  RenderOptions options;  // 1280 x 720, 4x MSAA
  const Image image = render_summary_image(s, plan, log, options);
  const Scene scene = build_summary_scene(s, plan, log, {});
  // Leg midpoints, clear of markers: depot -> relay 0, relay 0 -> relay 1, relay 1 -> goal 0.
  const std::vector<Vec2> middles = {{25, 30}, {60, 30}, {95, 40}};
  for (int i = 0; i < 3; ++i) {
    const Vec2 px = world_to_pixel(scene, image.height, middles[i]);
    const std::uint8_t* p = image.pixel(static_cast<int>(px.x), static_cast<int>(px.y));
    const Rgba want = cache.robot_color[i];
    INFO("leg " << i << " at pixel " << px.x << ", " << px.y);
    CHECK(std::abs(p[0] - static_cast<int>(std::lround(want.r * 255.0F))) <= 3);
    CHECK(std::abs(p[1] - static_cast<int>(std::lround(want.g * 255.0F))) <= 3);
    CHECK(std::abs(p[2] - static_cast<int>(std::lround(want.b * 255.0F))) <= 3);
  }
  // Off the chain, beside leg 1, the map shows no carrier colour.
  const Vec2 beside = world_to_pixel(scene, image.height, {60, 20});
  const std::uint8_t* q = image.pixel(static_cast<int>(beside.x), static_cast<int>(beside.y));
  CHECK(q[0] == 255);
  CHECK(q[1] == 255);
  CHECK(q[2] == 255);
  CHECK(render_summary_image(s, plan, log, options).rgb == image.rgb);
}
