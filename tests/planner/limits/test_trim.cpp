// Cutting a plan to the operating limits (planner/limits/trim.hpp, docs/design.md §9): hand
// plans that run out of range, deliver late or leave their zone, run_method cutting a method
// that ignores the limits, the relay methods on the limit worlds, and a trimmed plan simulated
// and checked.

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "planner/check/validator.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/limits/trim.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Contains;

namespace {

// Packages some action of the plan moves.
std::set<int> moved(const Plan& p) {
  std::set<int> out;
  for (const auto& t : p.timelines) {
    for (const auto& a : t.actions) {
      if (a.kind != ActionKind::kTravel) out.insert(a.packages.begin(), a.packages.end());
    }
  }
  return out;
}

std::string violations_text(const std::vector<check::Violation>& v) {
  std::string out;
  for (const auto& x : v) out += x.kind + ": " + x.message + "\n";
  return out;
}

// A 100 x 20 m strip, depot (0, 10), one relay at (50, 10). Robot 0 (at the depot, range 40 m)
// takes packages 0, 1, 2, delivers 2 at (20, 10) and drives 30 m on to the relay to deposit 0
// and 1: it runs out of range on the way. Robot 2 (also at the depot) brings package 3 to the
// relay. Robot 1 (at (60, 10)) takes 0, 1 and 3 there and delivers 3 at (70, 15), 0 at (80, 10)
// and 1 at (90, 10).
testing::LimitCase relay_out_of_range() {
  testing::LimitCase c;
  c.scenario = testing::hand_scenario(testing::rectangle(100, 20), {0, 10},
                                      {{80, 10}, {90, 10}, {20, 10}, {70, 15}},
                                      {{0, 10}, {60, 10}, {0, 10}}, 3);
  c.scenario.range = {40, 1000, 1000};
  const Vec2 h{50, 10};
  std::vector<Timeline> sk(3);
  for (int r = 0; r < 3; ++r) sk[r].robot = r;
  sk[0].actions = {make_action(ActionKind::kPickup, {0, 10}, {0, 1, 2}), make_action(ActionKind::kTravel, {20, 10}),
                   make_action(ActionKind::kDeliver, {20, 10}, {2}), make_action(ActionKind::kTravel, h),
                   make_action(ActionKind::kDeposit, h, {0, 1}, 0)};
  sk[2].actions = {make_action(ActionKind::kPickup, {0, 10}, {3}), make_action(ActionKind::kTravel, h),
                   make_action(ActionKind::kDeposit, h, {3}, 0)};
  sk[1].actions = {make_action(ActionKind::kTravel, h),        make_action(ActionKind::kPickup, h, {0, 1, 3}, 0),
                   make_action(ActionKind::kTravel, {70, 15}), make_action(ActionKind::kDeliver, {70, 15}, {3}),
                   make_action(ActionKind::kTravel, {80, 10}), make_action(ActionKind::kDeliver, {80, 10}, {0}),
                   make_action(ActionKind::kTravel, {90, 10}), make_action(ActionKind::kDeliver, {90, 10}, {1})};
  c.plan = testing::hand_plan(c.scenario, schedule::retime(c.scenario, sk), {h});
  return c;
}

}  // namespace

TEST_CASE("trim: a robot out of range before its deposit takes its packages out of the relay",
          "[limits][trim]") {
  auto [s, p] = relay_out_of_range();
  // Before: the plan breaks only robot 0's range.
  for (const auto& v : check::validate_plan(s, p)) CHECK(v.kind == "range");
  REQUIRE(limits::find_limit_breaches(s, p).size() == 1);

  REQUIRE(limits::trim_to_limits(s, &p));
  INFO(p.reason);
  CHECK(p.status == PlanStatus::kInfeasible);
  CHECK(p.unserved == std::vector<int>{0, 1});
  CHECK(moved(p) == std::set<int>{2, 3});
  CHECK(testing::undelivered(s, p) == p.unserved);
  const auto v = check::validate_plan(s, p);
  INFO(violations_text(v));
  CHECK(v.empty());
  CHECK(limits::find_limit_breaches(s, p).empty());
  CHECK_THAT(p.reason, Contains("robot 0") && Contains("range of 40.00 m") &&
                           Contains("leaves 2 of 4 packages unserved"));

  // Robot 0 still takes package 2 and delivers it, and stops there: no drive to the relay.
  const auto& a0 = p.timelines[0].actions;
  REQUIRE(a0.size() == 3);
  CHECK(a0[0].packages == std::vector<int>{2});
  CHECK(a0[2].kind == ActionKind::kDeliver);
  CHECK(p.predicted.robot_distance[0] == Approx(20.0));
  // Robot 1 picks up only package 3, delivers only it and stops there.
  int pickups = 0, deliveries = 0;
  for (const Action& a : p.timelines[1].actions) {
    if (a.kind == ActionKind::kPickup) {
      ++pickups;
      CHECK(a.packages == std::vector<int>{3});
    }
    if (a.kind == ActionKind::kDeliver) {
      ++deliveries;
      CHECK(a.packages == std::vector<int>{3});
    }
  }
  CHECK(pickups == 1);
  CHECK(deliveries == 1);
  CHECK(p.predicted.robot_distance[1] == Approx(10.0 + std::hypot(20.0, 5.0)));
  CHECK(p.predicted.handoffs == 1);  // robot 2's deposit of package 3
}

TEST_CASE("trim: a late delivery and everything after it are cut", "[limits][trim]") {
  // One robot takes packages 0 and 1 from the depot (10, 20), delivers 0 at (40, 20) (ends at
  // 2 + 20 + 2 = 24 s) and 1 at (90, 20) (ends at 24 + 33.3 + 2 = 59.3 s); deadline 40 s.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {10, 20}, {{40, 20}, {90, 20}},
                                      {{10, 20}}, 2);
  s.deadline = 40;
  schedule::TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.service(ActionKind::kPickup, {0, 1});
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  tb.travel(s.goals[1]);
  tb.service(ActionKind::kDeliver, {1});
  Plan p = testing::hand_plan(s, {tb.take()});
  REQUIRE(limits::find_limit_breaches(s, p).size() == 1);

  REQUIRE(limits::trim_to_limits(s, &p));
  INFO(p.reason);
  CHECK(p.status == PlanStatus::kInfeasible);
  CHECK(p.unserved == std::vector<int>{1});
  CHECK_THAT(p.reason, Contains("after the deadline of 40.00 s") && Contains("leaves 1 of 2"));
  const auto v = check::validate_plan(s, p);
  INFO(violations_text(v));
  CHECK(v.empty());
  const auto& a = p.timelines[0].actions;
  REQUIRE(a.size() == 3);  // pickup of 0, travel, delivery of 0; no drive on to goal 1
  CHECK(a[0].packages == std::vector<int>{0});
  CHECK(a[2].packages == std::vector<int>{0});
  CHECK(a[2].t_end == Approx(24.0));
  CHECK(p.predicted.makespan == Approx(24.0));
}

TEST_CASE("trim: a robot leaving its zone stops before it, and what it carries is unserved",
          "[limits][trim]") {
  auto [s, p] = testing::zone_detour(2);
  REQUIRE_FALSE(limits::find_limit_breaches(s, p).empty());
  REQUIRE(limits::trim_to_limits(s, &p));
  INFO(p.reason);
  CHECK(p.unserved == std::vector<int>{0});
  CHECK_THAT(p.reason, Contains("outside its zone 0") && Contains("leaves 1 of 1"));
  const auto v = check::validate_plan(s, p);
  INFO(violations_text(v));
  CHECK(v.empty());
  // Robot 0's pickup went with the package, and with it the drive to the depot.
  CHECK(p.timelines[0].actions.empty());
  CHECK(p.predicted.fleet_distance == 0.0);
}

TEST_CASE("trim: plans within their limits, or without any, are left as they are",
          "[limits][trim]") {
  auto [free_s, free_p] = testing::direct_trip();
  Plan a = free_p;
  CHECK_FALSE(limits::trim_to_limits(free_s, &a));
  CHECK(io::plan_to_json(a) == io::plan_to_json(free_p));
  free_s.range = {90.0};  // exactly what it needs
  free_s.deadline = 64.0;
  CHECK_FALSE(limits::trim_to_limits(free_s, &a));
  CHECK(io::plan_to_json(a) == io::plan_to_json(free_p));
}

TEST_CASE("limits: run_method cuts an ok plan that breaks a limit and marks it infeasible",
          "[limits][methods]") {
  // A method that ignores the range: one robot drives 90 m on a 50 m range.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 20), {0, 10}, {{90, 10}}, {{0, 10}}, 1);
  const methods::MethodInfo careless{"careless",
                                     "straight to the goal, whatever the limits",
                                     {},
                                     [](const Scenario& sc, const methods::ParamValues&,
                                        SearchClock&) {
                                       schedule::TimelineBuilder b(0, sc.robots[0], sc.speed,
                                                                   sc.service_time);
                                       b.service(ActionKind::kPickup, {0});
                                       b.travel(sc.goals[0]);
                                       b.service(ActionKind::kDeliver, {0});
                                       Plan p;
                                       p.timelines.push_back(b.take());
                                       p.predicted = schedule::predict(sc, p.timelines);
                                       return p;
                                     },
                                     "docs/design.md", {}, {}};
  const Plan free = methods::run_method(careless, s, methods::default_params(careless));
  CHECK(free.status == PlanStatus::kOk);
  CHECK(free.reason.empty());
  s.range = {50};
  SearchClock clock;
  const Plan raw = careless.solve(s, methods::default_params(careless), clock);
  const Plan p = methods::run_method(careless, s, methods::default_params(careless));
  CHECK(p.status == PlanStatus::kInfeasible);
  const std::string summary = limits::breach_summary(limits::find_limit_breaches(s, raw));
  CHECK_THAT(p.reason, Catch::StartsWith(summary));
  CHECK_THAT(p.reason, Contains("robot 0") && Contains("range of 50.00 m") &&
                           Contains("leaves 1 of 1 packages unserved"));
  // The robot would run out on its way with the package on board: the plan is cut before that
  // travel, and the package stays at the depot.
  CHECK(p.unserved == std::vector<int>{0});
  CHECK(p.timelines[0].actions.empty());
  CHECK(limits::find_limit_breaches(s, p).empty());
  CHECK(check::validate_plan(s, p).empty());
}

TEST_CASE("trim: vcst-rcp on the limit worlds plans within the limits", "[limits][trim]") {
  const methods::MethodInfo& rcp = *methods::find_method("vcst-rcp");
  const auto params = methods::default_params(rcp);
  int trimmed = 0;
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      INFO(w.name << " seed " << seed);
      const Plan p = methods::run_method(rcp, s, params);
      INFO(to_string(p.status) << ": " << p.reason);
      const auto v = check::validate_plan(s, p);
      INFO(violations_text(v));
      CHECK(v.empty());
      CHECK(limits::find_limit_breaches(s, p).empty());
      CHECK(p.unserved == testing::undelivered(s, p));
      // No back-to-back travel is left where services were cut out (the simulator starts each
      // travel a step after the previous one lands).
      for (const Timeline& t : p.timelines) {
        for (std::size_t i = 1; i < t.actions.size(); ++i) {
          CHECK_FALSE((t.actions[i].kind == ActionKind::kTravel &&
                       t.actions[i - 1].kind == ActionKind::kTravel));
        }
      }
      if (!p.unserved.empty()) {
        ++trimmed;
        CHECK(p.status == PlanStatus::kInfeasible);
      }
    }
  }
  CHECK(trimmed > 0);  // the worlds make it cut
}

TEST_CASE("trim: a trimmed plan simulates as predicted and passes the check",
          "[limits][trim][sim]") {
  sim::SimConfig config;
  config.dt = 0.1;
  {
    auto [s, p] = relay_out_of_range();
    REQUIRE(limits::trim_to_limits(s, &p));
    const sim::SimLog log = sim::simulate(s, p, config);
    INFO(testing::violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(log.summary.undelivered == 2);
    const auto report = sim::check_run(p, log.summary);
    INFO(sim::format_check_report(report));
    CHECK(report.passed);
  }
  {
    // vcst-rcp on long-haul: several robots run out of range; the cut plan must not.
    const world::World w = io::load_world_file(testing::limit_world_files()[1]);
    REQUIRE(w.name == "long-haul");
    const Scenario s = world::sample_scenario(w, 1);
    const methods::MethodInfo& rcp = *methods::find_method("vcst-rcp");
    const Plan p = methods::run_method(rcp, s, methods::default_params(rcp));
    REQUIRE(p.status == PlanStatus::kInfeasible);
    REQUIRE_FALSE(p.unserved.empty());
    config.dt = 0.25;
    const sim::SimLog log = sim::simulate(s, p, config);
    INFO(testing::violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(testing::kind_count(log, "battery_exhausted") == 0);
    const auto report = sim::check_run(p, log.summary);
    INFO(sim::format_check_report(report));
    CHECK(report.passed);
  }
}

namespace {

// A 50 x 10 m strip without a depot: packages 0 and 1 wait at (10, 5) for (20, 5) and (40, 5);
// robot 0 starts and ends at (0, 5) at 2 m/s, no service time. Its plan takes both and delivers
// in order: 80 m, package 1 delivered at 20 s.
Scenario strip_with_end() {
  Scenario s = testing::hand_scenario(testing::rectangle(50, 10), {25, 5}, {{20, 5}, {40, 5}},
                                      {{0, 5}}, 2, 1.0, 0.0);
  s.has_depot = false;
  s.origins = {{10, 5}, {10, 5}};
  s.speeds = {2.0};
  s.ends = {Vec2{0, 5}};
  return s;
}

Plan strip_plan(const Scenario& s) {
  schedule::TimelineBuilder b(0, s.robots[0], s.speed_of(0), s.service_time);
  b.travel({10, 5});
  b.service(ActionKind::kPickup, {0, 1});
  b.travel({20, 5});
  b.service(ActionKind::kDeliver, {0});
  b.travel({40, 5});
  b.service(ActionKind::kDeliver, {1});
  b.travel({0, 5});
  Plan plan;
  plan.timelines.push_back(b.take());
  plan.predicted = schedule::predict(s, plan.timelines);
  return plan;
}

// What the cut keeps in both cases below: package 0 from its origin, then the drive to the end.
void check_kept_to_end(const Scenario& s, const Plan& plan) {
  CHECK(plan.status == PlanStatus::kInfeasible);
  CHECK(plan.unserved == std::vector<int>{1});
  const auto& actions = plan.timelines[0].actions;
  REQUIRE(actions.size() == 5);
  CHECK(actions[1].kind == ActionKind::kPickup);
  CHECK(actions[1].packages == std::vector<int>{0});
  CHECK(actions[1].to == Vec2{10, 5});
  CHECK(actions[3].kind == ActionKind::kDeliver);
  CHECK(actions.back().kind == ActionKind::kTravel);
  CHECK(actions.back().to == Vec2{0, 5});
  CHECK(plan.predicted.fleet_distance == Approx(40.0));
  CHECK(actions[3].t_end == Approx(10.0));  // 20 m at the robot's 2 m/s
  CHECK(limits::find_limit_breaches(s, plan).empty());
}

}  // namespace

TEST_CASE("trim: a robot with an end keeps the range to drive there and still ends there",
          "[limits][trim][general]") {
  Scenario s = strip_with_end();
  s.range = {50.0};
  REQUIRE(find_scenario_problems(s).empty());
  Plan plan = strip_plan(s);
  REQUIRE_FALSE(limits::find_limit_breaches(s, plan).empty());
  // Cutting at the breach alone (before the drive home, at 40 m) would leave 40 m to the end.
  REQUIRE(limits::trim_to_limits(s, &plan));
  check_kept_to_end(s, plan);
  CHECK_THAT(plan.reason, Contains("beyond its range of 50.00 m"));
}

TEST_CASE("trim: a late delivery at the robot's own speed is cut and the robot drives to its end",
          "[limits][trim][general]") {
  Scenario s = strip_with_end();
  s.deadline = 15.0;  // package 1 arrives at 20 s at 2 m/s (it would at 40 s at the fleet's 1 m/s)
  Plan plan = strip_plan(s);
  REQUIRE(limits::trim_to_limits(s, &plan));
  check_kept_to_end(s, plan);
  CHECK_THAT(plan.reason, Contains("after the deadline"));
}

TEST_CASE("trim: a robot whose drive from start to end alone breaks its range stays in breach",
          "[limits][trim][general]") {
  Scenario s = strip_with_end();
  s.ends = {Vec2{50, 5}};
  s.range = {30.0};
  Plan plan = strip_plan(s);
  plan.timelines[0].actions.back().to = Vec2{50, 5};
  plan.timelines[0] = schedule::retime(s, plan.timelines).front();
  plan.predicted = schedule::predict(s, plan.timelines);
  REQUIRE(limits::trim_to_limits(s, &plan));  // ends: no round can help
  CHECK(plan.status == PlanStatus::kInfeasible);
  CHECK(plan.unserved == std::vector<int>{0, 1});
  REQUIRE(plan.timelines[0].actions.size() == 1);
  CHECK(plan.timelines[0].actions[0].to == Vec2{50, 5});
  CHECK_FALSE(limits::find_limit_breaches(s, plan).empty());
}
