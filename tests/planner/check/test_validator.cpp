#include <catch2/catch.hpp>

#include "planner/baselines/hungarian.hpp"
#include "planner/check/validator.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

bool has(const std::vector<check::Violation>& v, const std::string& kind) {
  for (const auto& x : v) {
    if (x.kind == kind) return true;
  }
  return false;
}

// Depot (0,0), relay at (50,0), goals at (100,0) and (100,10); robot 0 at the depot carries
// both to the relay, robot 1 waits there and delivers both.
struct RelayCase {
  Scenario s = hand_scenario(rectangle(120, 20), {0, 0}, {{100, 0}, {100, 10}}, {{0, 0}, {60, 0}}, 2,
                             1.0, 2.0);
  Plan plan;
  RelayCase() {
    plan.method = "hand";
    plan.relays = {{50, 0}};
    schedule::TimelineBuilder a(0, s.robots[0], s.speed, s.service_time);
    a.service(ActionKind::kPickup, {0, 1});
    a.travel({50, 0});
    a.service(ActionKind::kDeposit, {0, 1}, 0);
    schedule::TimelineBuilder b(1, s.robots[1], s.speed, s.service_time);
    b.travel({50, 0});
    b.wait_until(a.time(), {0, 1}, 0);
    b.service(ActionKind::kPickup, {0, 1}, 0);
    b.travel(s.goals[0]);
    b.service(ActionKind::kDeliver, {0});
    b.travel(s.goals[1]);
    b.service(ActionKind::kDeliver, {1});
    plan.timelines = {a.take(), b.take()};
    plan.predicted = schedule::predict(s, plan.timelines);
  }
  std::vector<check::Violation> check() const { return check::validate_plan(s, plan); }
  Action& act(int robot, int i) { return plan.timelines[robot].actions[i]; }
};

}  // namespace

TEST_CASE("a hand relay plan is valid", "[validator]") {
  RelayCase c;
  const auto v = c.check();
  for (const auto& x : v) UNSCOPED_INFO(x.kind << ": " << x.message);
  CHECK(v.empty());
  CHECK(c.plan.predicted.handoffs == 1);
  // Robot 1 arrives at 10 s and waits for the deposit to end at 2 + 50 + 2 = 54 s.
  CHECK(c.act(1, 1).kind == ActionKind::kWait);
  CHECK(c.act(1, 1).t_end == Approx(54.0));
}

TEST_CASE("tampered plans produce the matching violation", "[validator]") {
  SECTION("over capacity") {
    RelayCase c;
    c.s.capacity = 1;  // the scenario allows less than the plan assumed
    CHECK(has(c.check(), "over-capacity"));
  }
  SECTION("wrong goal") {
    RelayCase c;
    c.act(1, 4).packages = {1};  // delivers package 1 at package 0's goal
    c.act(1, 6).packages = {0};
    CHECK(has(c.check(), "wrong-goal"));
  }
  SECTION("pickup before the deposit") {
    RelayCase c;
    auto& tl = c.plan.timelines[1].actions;
    tl.erase(tl.begin() + 1);  // drop the wait: robot 1 picks up at 10 s
    double t = 10.0;
    for (std::size_t i = 1; i < tl.size(); ++i) {
      const double d = tl[i].t_end - tl[i].t_start;
      tl[i].t_start = t;
      tl[i].t_end = t + d;
      t += d;
    }
    c.plan.predicted = schedule::predict(c.s, c.plan.timelines);
    CHECK(has(c.check(), "not-yet-available"));
  }
  SECTION("a missing delivery") {
    RelayCase c;
    c.plan.timelines[1].actions.resize(5);
    c.plan.predicted = schedule::predict(c.s, c.plan.timelines);
    CHECK(has(c.check(), "undelivered"));
  }
  SECTION("a pickup at a relay where nothing was deposited") {
    RelayCase c;
    c.act(0, 2).packages = {0};  // only package 0 is deposited
    CHECK(has(c.check(), "not-at-relay"));
  }
  SECTION("a short service") {
    RelayCase c;
    c.act(0, 0).t_end = 1.0;
    CHECK(has(c.check(), "short-service"));
  }
  SECTION("travel faster than the speed") {
    RelayCase c;
    c.s.speed = 0.5;
    CHECK(has(c.check(), "too-fast"));
  }
  SECTION("actions out of time order") {
    RelayCase c;
    c.act(0, 1).t_start = 0.5;
    CHECK(has(c.check(), "time-order"));
  }
  SECTION("a service away from the robot") {
    RelayCase c;
    c.act(1, 4).to = {0, 0};
    CHECK(has(c.check(), "off-position"));
  }
  SECTION("a wrong prediction") {
    RelayCase c;
    c.plan.predicted.fleet_distance += 1.0;
    CHECK(has(c.check(), "prediction"));
  }
  SECTION("a package delivered twice") {
    RelayCase c;
    c.plan.timelines[1].actions.push_back(c.act(1, 6));
    c.plan.timelines[1].actions.back().t_start += 10;
    c.plan.timelines[1].actions.back().t_end += 10;
    CHECK(has(c.check(), "not-carried"));
  }
  SECTION("a timeline missing") {
    RelayCase c;
    c.plan.timelines.pop_back();
    CHECK(has(c.check(), "timelines"));
  }
}

TEST_CASE("a plan that never leaves the depot fails", "[validator]") {
  const Scenario s = hand_scenario(rectangle(10, 10), {0, 0}, {{5, 5}}, {{1, 1}}, 1);
  Plan p;
  p.timelines = {Timeline{0, {}}};
  p.predicted = schedule::predict(s, p.timelines);
  const auto v = check::validate_plan(s, p);
  CHECK(has(v, "never-picked"));
  CHECK(has(v, "undelivered"));
}

TEST_CASE("validator limits: a leg outside the zone and a range overrun, with amounts",
          "[validator][limits]") {
  SECTION("zone") {
    const testing::LimitCase c = testing::zone_detour(1);
    const auto v = check::validate_plan(c.scenario, c.plan);
    REQUIRE(v.size() == 1);
    CHECK(v[0].kind == "zone");
    CHECK(v[0].robot == 0);
    CHECK(v[0].action == 2);
    CHECK(v[0].package == 0);
    CHECK_THAT(v[0].message, Catch::Contains("robot 0, action 2: travels to (60.00, 20.00)"));
    CHECK_THAT(v[0].message, Catch::Contains("carrying package(s) 0"));
    CHECK_THAT(v[0].message, Catch::Contains("10.00 m outside its zone 0"));
  }
  SECTION("a service outside the zone") {
    testing::LimitCase c = testing::zone_detour(0);
    c.scenario.goals[0] = {70, 20};  // now in zone 1: the delivery happens outside zone 0
    schedule::TimelineBuilder tb(0, c.scenario.robots[0], c.scenario.speed,
                                 c.scenario.service_time);
    tb.travel(c.scenario.depot);
    tb.service(ActionKind::kPickup, {0});
    tb.travel(c.scenario.goals[0]);
    tb.service(ActionKind::kDeliver, {0});
    schedule::TimelineBuilder idle(1, c.scenario.robots[1], c.scenario.speed,
                                   c.scenario.service_time);
    c.plan = testing::hand_plan(c.scenario, {tb.take(), idle.take()});
    const auto v = check::validate_plan(c.scenario, c.plan);
    REQUIRE(v.size() == 2);  // the travel there and the delivery
    CHECK(v[1].kind == "zone");
    CHECK(v[1].action == 3);
    CHECK_THAT(v[1].message, Catch::Contains("deliver of package(s) 0 at (70.00, 20.00)"));
  }
  SECTION("range") {
    testing::LimitCase c = testing::direct_trip();
    c.scenario.range = {80.0};
    const auto v = check::validate_plan(c.scenario, c.plan);
    REQUIRE(v.size() == 1);
    CHECK(v[0].kind == "range");
    CHECK(v[0].robot == 0);
    CHECK(v[0].action == 2);   // the travel during which it runs out
    CHECK(v[0].package == 0);  // on board then
    CHECK_THAT(v[0].message, Catch::Contains("planned to travel 90.00 m, 10.00 m beyond its range "
                                             "of 80.00 m"));
    CHECK_THAT(v[0].message, Catch::Contains("action 2"));
  }
}
