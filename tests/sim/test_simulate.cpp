#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "planner/baselines/hungarian.hpp"
#include "planner/io/hashes.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/vcst/vcst.hpp"
#include "sim/check.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/physics.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::schedule::TimelineBuilder;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::hand_plan;
using relayfleet::testing::kind_count;
using relayfleet::testing::rectangle;
using relayfleet::testing::violations_text;

namespace {

const sim::SimEvent* find_event(const sim::SimLog& log, int robot, const std::string& kind) {
  for (const auto& e : log.events) {
    if (e.robot == robot && e.kind == kind) return &e;
  }
  return nullptr;
}

// A hand-over at a relay: robot 0 brings package 0 from the depot to the relay at (50, 30),
// robot 1 arrives there first, waits for the deposit, and delivers to (90, 30).
struct RelayCase {
  Scenario scenario;
  Plan plan;
  double predicted_wait = 0.0;  // s
};

RelayCase relay_case(bool with_wait = true) {
  RelayCase c;
  c.scenario = hand_scenario(rectangle(100, 60), {10, 30}, {{90, 30}}, {{5, 30}, {60, 30}}, 2);
  const Scenario& s = c.scenario;
  const Vec2 relay{50, 30};
  TimelineBuilder r0(0, s.robots[0], s.speed, s.service_time);
  r0.travel(s.depot);
  r0.service(ActionKind::kPickup, {0});
  r0.travel(relay);
  r0.service(ActionKind::kDeposit, {0}, 0);
  TimelineBuilder r1(1, s.robots[1], s.speed, s.service_time);
  r1.travel(relay);
  c.predicted_wait = r0.time() - r1.time();
  if (with_wait) r1.wait_until(r0.time(), {0}, 0);
  r1.service(ActionKind::kPickup, {0}, 0);
  r1.travel(s.goals[0]);
  r1.service(ActionKind::kDeliver, {0});
  c.plan = hand_plan(s, {r0.take(), r1.take()}, {relay});
  return c;
}

// One robot collecting every package at the depot in one or more pickups, then delivering
// them in order.
Plan collect_and_deliver(const Scenario& s, const std::vector<std::vector<int>>& pickups,
                         const std::vector<int>& order) {
  TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.travel(s.depot);
  for (const auto& p : pickups) tb.service(ActionKind::kPickup, p);
  for (int k : order) {
    tb.travel(s.goals[k]);
    tb.service(ActionKind::kDeliver, {k});
  }
  return hand_plan(s, {tb.take()});
}

Scenario three_goals(int capacity) {
  return hand_scenario(rectangle(60, 40), {5, 5}, {{50, 5}, {50, 35}, {10, 35}}, {{0, 0}},
                       capacity);
}

void require_fails_with(const Plan& plan, const sim::SimLog& log, const std::string& violation) {
  INFO(violations_text(log));
  CHECK(kind_count(log, violation) >= 1);
  CHECK(log.summary.violations >= 1);
  CHECK_FALSE(sim::check_run(plan, log.summary).passed);
}

}  // namespace

TEST_CASE("sim: a direct plan is executed as predicted", "[sim]") {
  const Scenario s = three_goals(3);
  const Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
  const sim::SimLog log = sim::simulate(s, plan, {});
  INFO(violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.delivered == 3);
  CHECK(log.summary.fleet_distance == Approx(plan.predicted.fleet_distance).epsilon(1e-5));
  CHECK(log.summary.makespan == Approx(plan.predicted.makespan).margin(0.05));
  CHECK(sim::check_run(plan, log.summary).passed);
  // A finish event per robot; every event and pose in time order; poses at every event time.
  REQUIRE(find_event(log, 0, "finish") != nullptr);
  CHECK(std::is_sorted(log.events.begin(), log.events.end(),
                       [](const auto& a, const auto& b) { return a.t < b.t; }));
  CHECK(std::is_sorted(log.poses.begin(), log.poses.end(),
                       [](const auto& a, const auto& b) { return a.t < b.t; }));
  for (const auto& e : log.events) {
    const bool sampled =
        std::any_of(log.poses.begin(), log.poses.end(), [&](const auto& p) { return p.t == e.t; });
    CHECK(sampled);
  }
  // The load after the pickup is 3 and drops to 0 with the last delivery.
  const sim::SimEvent* pickup = find_event(log, 0, "pickup");
  REQUIRE(pickup != nullptr);
  for (const auto& p : log.poses) {
    if (p.t == pickup->t) CHECK(p.load[0] == 3);
  }
  CHECK(log.poses.back().load[0] == 0);
}

TEST_CASE("sim: the receiver at a relay waits for the deposit, as predicted", "[sim]") {
  const RelayCase c = relay_case();
  const sim::SimConfig config;
  const sim::SimLog log = sim::simulate(c.scenario, c.plan, config);
  INFO(violations_text(log));
  REQUIRE(log.summary.violations == 0);
  const sim::SimEvent* wait = find_event(log, 1, "wait");
  REQUIRE(wait != nullptr);
  REQUIRE(c.predicted_wait > 20.0);
  CHECK(std::abs((wait->t - wait->t_start) - c.predicted_wait) <= config.dt);
  CHECK(std::abs(log.summary.makespan / c.plan.predicted.makespan - 1.0) < 0.01);
  CHECK(std::abs(log.summary.fleet_distance / c.plan.predicted.fleet_distance - 1.0) < 0.01);
  CHECK(sim::check_run(c.plan, log.summary).passed);
  // The wait ends exactly when the deposit does (both are event times, not step ends).
  const sim::SimEvent* deposit = find_event(log, 0, "deposit");
  REQUIRE(deposit != nullptr);
  CHECK(wait->t == deposit->t);
}

TEST_CASE("sim: a wait whose packages are already there ends at once", "[sim]") {
  // Robot 1 starts late enough (far away) that the package is at the relay when it arrives.
  Scenario s = hand_scenario(rectangle(100, 60), {10, 30}, {{90, 30}}, {{12, 30}, {100, 60}}, 2);
  const Vec2 relay{20, 30};
  TimelineBuilder r0(0, s.robots[0], s.speed, s.service_time);
  r0.travel(s.depot);
  r0.service(ActionKind::kPickup, {0});
  r0.travel(relay);
  r0.service(ActionKind::kDeposit, {0}, 0);
  TimelineBuilder r1(1, s.robots[1], s.speed, s.service_time);
  r1.travel(relay);
  // A planned wait that the simulation does not need (zero duration there).
  Timeline t1 = r1.take();
  Action wait;
  wait.kind = ActionKind::kWait;
  wait.to = relay;
  wait.packages = {0};
  wait.relay = 0;
  wait.t_start = wait.t_end = t1.actions.back().t_end;
  t1.actions.push_back(wait);
  TimelineBuilder rest(1, relay, s.speed, s.service_time);
  rest.service(ActionKind::kPickup, {0}, 0);
  rest.travel(s.goals[0]);
  rest.service(ActionKind::kDeliver, {0});
  // The rest of the timeline goes on from the wait's end (the simulator reports times that
  // run backwards).
  for (Action a : rest.take().actions) {
    a.t_start += wait.t_end;
    a.t_end += wait.t_end;
    t1.actions.push_back(a);
  }
  const Plan plan = hand_plan(s, {r0.take(), t1}, {relay});
  const sim::SimLog log = sim::simulate(s, plan, {});
  INFO(violations_text(log));
  REQUIRE(log.summary.violations == 0);
  const sim::SimEvent* w = find_event(log, 1, "wait");
  REQUIRE(w != nullptr);
  CHECK(w->t == w->t_start);
}

TEST_CASE("sim: time jumps skip steps while nobody travels", "[sim]") {
  // Long services: stepping would take (travel + 4 x 100 s) / dt steps.
  Scenario s = three_goals(3);
  s.service_time = 100.0;
  const Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
  sim::SimConfig config;
  config.fixed_steps = true;  // event to event takes no steps at all
  const sim::SimLog log = sim::simulate(s, plan, config);
  REQUIRE(log.summary.violations == 0);
  const double travel_time = plan.predicted.fleet_distance / s.speed;
  CHECK(log.summary.steps > 0);
  CHECK(static_cast<double>(log.summary.steps) < travel_time / config.dt + 10);
  CHECK(log.summary.sim_seconds > 400.0);
  // Trajectory samples still cover the services at the trajectory rate.
  CHECK(static_cast<double>(log.poses.size()) >= log.summary.sim_seconds * config.trajectory_rate);
}

TEST_CASE("sim: an acceleration limit still arrives, a little later", "[sim]") {
  const Scenario s = three_goals(3);
  const Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
  sim::SimConfig config;
  config.max_acceleration = 0.5;
  const sim::SimLog log = sim::simulate(s, plan, config);
  INFO(violations_text(log));
  REQUIRE(log.summary.violations == 0);
  CHECK(log.summary.fleet_distance == Approx(plan.predicted.fleet_distance).epsilon(1e-3));
  // Four legs, each losing about v / a = 3 s to speeding up and slowing down.
  CHECK(log.summary.makespan > plan.predicted.makespan + 4.0);
}

TEST_CASE("sim: tampered plans are caught", "[sim]") {
  SECTION("two pickups exceeding the capacity") {
    const Scenario s = three_goals(2);
    const Plan plan = collect_and_deliver(s, {{0, 1}, {2}}, {0, 1, 2});
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "over-capacity");
    CHECK(kind_count(log, "not-carried") == 1);  // package 2 stayed at the depot
    CHECK(kind_count(log, "undelivered") == 1);
    CHECK(log.summary.delivered == 2);
  }
  SECTION("a delivery at another package's goal") {
    const Scenario s = three_goals(3);
    Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
    // Deliver package 1 at goal 0 and package 0 at goal 1.
    for (Action& a : plan.timelines[0].actions) {
      if (a.kind == ActionKind::kDeliver && a.packages[0] <= 1) a.packages[0] = 1 - a.packages[0];
    }
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "wrong-goal");
    CHECK(kind_count(log, "wrong-goal") == 2);
    CHECK(kind_count(log, "undelivered") == 2);
    CHECK(log.summary.delivered == 1);
  }
  SECTION("a pickup at a relay before the deposit (the wait dropped)") {
    const RelayCase c = relay_case(false);
    const auto log = sim::simulate(c.scenario, c.plan, {});
    require_fails_with(c.plan, log, "absent-package");
    CHECK(kind_count(log, "not-carried") == 1);
    CHECK(kind_count(log, "undelivered") == 1);
  }
  SECTION("a missing delivery") {
    const Scenario s = three_goals(3);
    Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
    plan.timelines[0].actions.pop_back();
    plan.predicted = schedule::predict(s, plan.timelines);
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "undelivered");
    CHECK(log.summary.delivered == 2);
  }
  SECTION("a scenario with less capacity than the plan assumed") {
    Scenario s = testing::hand_cases()[0].second;  // one robot, capacity 2
    const Plan plan = baselines::plan_hungarian_batched(s, {});
    s.capacity = 1;
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "over-capacity");
    CHECK(log.summary.delivered < s.packages());
  }
  SECTION("a pickup away from the depot") {
    const Scenario s = three_goals(3);
    Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
    plan.timelines[0].actions.erase(plan.timelines[0].actions.begin());  // no trip to the depot
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "off-location");
    CHECK(log.summary.delivered == 0);
    CHECK(kind_count(log, "undelivered") == 3);
  }
  SECTION("a wait for a package that nobody deposits") {
    RelayCase c = relay_case();
    // Robot 0 delivers the package itself instead of handing it over.
    auto& a0 = c.plan.timelines[0].actions;
    a0.back().kind = ActionKind::kDeliver;
    a0[a0.size() - 2].to = c.scenario.goals[0];
    const auto log = sim::simulate(c.scenario, c.plan, {});
    require_fails_with(c.plan, log, "deadlock");
    CHECK(kind_count(log, "deadlock") == 1);
    CHECK(log.summary.delivered == 1);
    CHECK(find_event(log, 1, "finish") == nullptr);
  }
  SECTION("a package delivered twice") {
    const Scenario s = three_goals(3);
    Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2, 2});
    const auto log = sim::simulate(s, plan, {});
    require_fails_with(plan, log, "delivered-twice");
    CHECK(kind_count(log, "not-carried") == 0);
    CHECK(log.summary.delivered == 3);
  }
}

TEST_CASE("sim: a plan that never ends hits the time limit", "[sim]") {
  const Scenario s = three_goals(3);
  Plan plan = collect_and_deliver(s, {{0, 1, 2}}, {0, 1, 2});
  // A waypoint outside the workspace: the wall stops the robot short of it forever.
  Action out;
  out.kind = ActionKind::kTravel;
  out.to = {30, -50};
  plan.timelines[0].actions.insert(plan.timelines[0].actions.begin() + 2, out);
  sim::SimConfig config;
  config.time_limit_factor = 1.0;
  const auto log = sim::simulate(s, plan, config);
  require_fails_with(plan, log, "time-limit");
  CHECK(log.summary.sim_seconds <= plan.predicted.makespan + 600.0 + 2 * config.dt);
}

TEST_CASE("sim: the wall keeps robot centres inside the workspace", "[sim]") {
  const auto box = rectangle(10, 10);
  sim::Physics physics(box, {{5, 5}}, {});
  physics.set_resting(0, false);
  for (int i = 0; i < 200; ++i) {
    physics.set_velocity(0, {1.5, 0.0});
    physics.step(0.05);
  }
  const Vec2 p = physics.position(0);
  CHECK(p.x == Approx(10.0).margin(0.02));  // centres reach the boundary, not beyond
  CHECK(p.y == Approx(5.0).margin(1e-4));
  const auto grown = sim::grow_convex_polygon(box, 1.0);
  REQUIRE(grown.size() == 4);
  CHECK(grown[0].x == Approx(-1.0));
  CHECK(grown[0].y == Approx(-1.0));
  CHECK(grown[2].x == Approx(11.0));
}

TEST_CASE("sim: robots pass through each other unless collisions are on", "[sim]") {
  const auto box = rectangle(20, 10);
  for (bool collide : {false, true}) {
    sim::PhysicsOptions options;
    options.robot_collisions = collide;
    sim::Physics physics(box, {{5, 5}, {15, 5}}, options);
    physics.set_resting(0, false);
    physics.set_resting(1, false);
    for (int i = 0; i < 100; ++i) {
      physics.set_velocity(0, {1.5, 0.0});
      physics.set_velocity(1, {-1.5, 0.0});
      physics.step(0.05);
    }
    // 7.5 m each: they would swap sides without contacts.
    CHECK((physics.position(0).x > physics.position(1).x) == !collide);
  }
}

TEST_CASE("sim: same inputs give the same bytes, and the golden log hash", "[sim]") {
  const RelayCase c = relay_case();
  REQUIRE(sim::steps_by_events(c.scenario, c.plan, {}));
  const std::string a = sim::io::log_to_jsonl(sim::simulate(c.scenario, c.plan, {}));
  const std::string b = sim::io::log_to_jsonl(sim::simulate(c.scenario, c.plan, {}));
  CHECK(a == b);
  // Change only on purpose (simulator semantics or log format); say so in the commit.
  CHECK(io::fnv1a64(a) == 0x56beb7adc371cf8eULL);
  // Fixed steps of Box2D, the schedule of every release before event-driven stepping: the
  // same bytes as then, but for the header's "fixed_steps" key.
  sim::SimConfig fixed;
  fixed.fixed_steps = true;
  sim::SimLog f = sim::simulate(c.scenario, c.plan, fixed);
  f.config.fixed_steps = false;
  CHECK(io::fnv1a64(sim::io::log_to_jsonl(f)) == 0x3fab6ae94c904d77ULL);

  const Scenario s = testing::sampled_scenarios(1, 4)[3];  // medium-balanced
  const methods::MethodInfo* m = methods::find_method("vcst-rcp");
  REQUIRE(m != nullptr);
  const Plan plan = methods::run_method(*m, s, methods::default_params(*m));
  sim::SimConfig config;
  config.collisions = true;
  const auto x = sim::simulate(s, plan, config);
  const auto y = sim::simulate(s, plan, config);
  CHECK(sim::io::log_to_jsonl(x) == sim::io::log_to_jsonl(y));
}

TEST_CASE("sim: solid robots on crossing paths still finish", "[sim]") {
  // Four robots meet at the depot in the middle, then cross it towards the opposite side.
  const Scenario s =
      hand_scenario(rectangle(100, 100), {50, 50}, {{50, 90}, {10, 50}, {50, 10}, {90, 50}},
                    {{50, 15}, {85, 50}, {50, 85}, {15, 50}}, 1);
  std::vector<Timeline> tls;
  for (int r = 0; r < 4; ++r) {
    TimelineBuilder tb(r, s.robots[r], s.speed, s.service_time);
    tb.travel(s.depot);
    tb.service(ActionKind::kPickup, {r});
    tb.travel(s.goals[r]);
    tb.service(ActionKind::kDeliver, {r});
    tls.push_back(tb.take());
  }
  const Plan plan = hand_plan(s, tls);
  sim::SimConfig config;
  config.collisions = true;
  const auto log = sim::simulate(s, plan, config);
  INFO(violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.delivered == 4);
  for (int r = 0; r < 4; ++r) CHECK(find_event(log, r, "finish") != nullptr);
  // Pushing and swerving cost distance and time: the check shows it honestly.
  const auto report = sim::check_run(plan, log.summary);
  INFO(sim::format_check_report(report));
  REQUIRE(report.rows[0].quantity == "fleet distance [m]");
  // Measured: about +0.7% distance and +3% makespan: the distance passes at 1%, the makespan
  // only with a looser tolerance.
  CHECK(report.rows[0].difference_pct > 0.1);
  CHECK(report.rows[0].difference_pct < 1.0);
  REQUIRE(report.rows[1].quantity == "makespan [s]");
  CHECK(report.rows[1].difference_pct > 1.0);
  CHECK_FALSE(report.passed);
  sim::CheckTolerances loose;
  loose.makespan = 0.05;
  CHECK(sim::check_run(plan, log.summary, loose).passed);
  CHECK(log.summary.makespan > plan.predicted.makespan);
  // The same plan without collisions matches the prediction.
  const auto free_log = sim::simulate(s, plan, {});
  CHECK(sim::check_run(plan, free_log.summary).passed);
}

TEST_CASE("sim: solid robots finish a sampled plan", "[sim]") {
  const Scenario s = testing::sampled_scenarios(1, 2)[6];  // small-sparse: 5 robots
  const Plan plan = baselines::plan_hungarian_batched(s, {});
  sim::SimConfig config;
  config.collisions = true;
  const auto log = sim::simulate(s, plan, config);
  INFO(violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.delivered == s.packages());
  const auto report = sim::check_run(plan, log.summary);
  INFO(sim::format_check_report(report));
  CHECK(log.summary.fleet_distance >= plan.predicted.fleet_distance * 0.999);
}

TEST_CASE("sim: every method's plans simulate cleanly across the worlds", "[sim][slow]") {
  // 7 worlds x 15 seeds = 105 scenarios per method, simulated event to event (the default; the
  // stepping tests compare it with fixed Box2D steps).
  const auto scenarios = testing::sampled_scenarios(15, 1);
  const sim::SimConfig config;
  for (const std::string& name : methods::method_names()) {
    const methods::MethodInfo* m = methods::find_method(name);
    REQUIRE(m != nullptr);
    std::vector<methods::ParamProblem> problems;
    // The route solvers' default budgets are for quality; small ones keep the sweep quick.
    const ParamList given =
        name == "cvrp"  ? ParamList{{"iterations", 50LL}, {"fleet", std::string("all")}}
        : name == "pdp" ? ParamList{{"iterations", 500LL}}
        : name == "relay" ? ParamList{{"iterations", 50LL}}
                        : ParamList{};
    const auto params = methods::resolve_params(*m, given, &problems);
    REQUIRE(problems.empty());
    double worst = 0.0;
    double worst_makespan = 0.0;
    std::string worst_at;
    for (const Scenario& s : scenarios) {
      INFO(name << " on " << s.world << " seed " << s.seed);
      const Plan plan = methods::run_method(*m, s, params);
      const sim::SimLog log = sim::simulate(s, plan, config);
      INFO(violations_text(log));
      REQUIRE(log.summary.violations == 0);
      REQUIRE(log.summary.delivered == s.packages());
      const auto report = sim::check_run(plan, log.summary);
      INFO(sim::format_check_report(report));
      REQUIRE(report.passed);
      const double rel = std::abs(log.summary.fleet_distance / plan.predicted.fleet_distance - 1.0);
      worst_makespan =
          std::max(worst_makespan, std::abs(log.summary.makespan / plan.predicted.makespan - 1.0));
      if (rel > worst) {
        worst = rel;
        worst_at = s.world + " seed " + std::to_string(s.seed);
      }
    }
    INFO(name << ": worst relative fleet distance difference " << worst << " (" << worst_at
              << "), makespan " << worst_makespan << ", over " << scenarios.size() << " scenarios");
    WARN(name << ": worst relative differences: fleet distance " << worst << " (" << worst_at
              << "), makespan " << worst_makespan);
    // Far inside the 1% the check allows: a regression guard on the executor's timing.
    CHECK(worst < 1e-5);
    CHECK(worst_makespan < 1e-4);
  }
}
