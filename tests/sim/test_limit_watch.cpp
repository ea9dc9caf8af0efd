// The operating limits in the simulator (sim/limit_watch.cpp, sim/executor.cpp,
// docs/simulator.md "Operating limits"): battery, zones and the deadline, against the validator.

#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::schedule::TimelineBuilder;
using relayfleet::testing::hand_plan;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::kind_count;
using relayfleet::testing::rectangle;
using relayfleet::testing::violations_text;

namespace {

std::vector<const sim::SimEvent*> violations_of(const sim::SimLog& log, const std::string& kind) {
  std::vector<const sim::SimEvent*> out;
  for (const auto& e : log.events) {
    if (e.kind == "violation" && e.violation == kind) out.push_back(&e);
  }
  return out;
}

bool has_finish(const sim::SimLog& log, int robot) {
  for (const auto& e : log.events) {
    if (e.kind == "finish" && e.robot == robot) return true;
  }
  return false;
}

const sim::CheckRow* find_row(const sim::CheckReport& r, const std::string& quantity) {
  for (const auto& row : r.rows) {
    if (row.quantity == quantity) return &row;
  }
  return nullptr;
}

std::vector<check::Violation> limit_violations(const Scenario& s, const Plan& p) {
  std::vector<check::Violation> out;
  for (auto& v : check::validate_plan(s, p)) {
    if (v.kind == "zone" || v.kind == "range" || v.kind == "late") out.push_back(v);
  }
  return out;
}

}  // namespace

TEST_CASE("sim limits: a robot out of battery stops where it is", "[sim][limits]") {
  const sim::SimConfig config;
  SECTION("mid-trip, with its package on board") {
    testing::LimitCase c = testing::direct_trip();
    c.scenario.range = {50.0};  // 10 m to the depot, then 40 of the 80 m to the goal
    const sim::SimLog log = sim::simulate(c.scenario, c.plan, config);
    INFO(violations_text(log));
    const auto dead = violations_of(log, "battery_exhausted");
    REQUIRE(dead.size() == 1);
    CHECK(dead[0]->robot == 0);
    CHECK(dead[0]->action == 2);  // the travel to the goal
    CHECK(dead[0]->packages == std::vector<int>{0});
    CHECK(dead[0]->pos.x == Approx(50.0).margin(1e-3));
    CHECK(dead[0]->pos.y == Approx(20.0).margin(1e-3));
    // 50 m at 1.5 m/s plus the pickup, to the end of the step it stops in.
    CHECK(dead[0]->t == Approx(50.0 / 1.5 + 2.0).margin(config.dt));
    // The last step is cut short: the odometer stops at the range.
    CHECK(log.summary.robot_distance[0] == Approx(50.0).margin(1e-4));
    CHECK(log.summary.delivered == 0);
    CHECK(log.summary.limits);
    CHECK(log.summary.undelivered == 1);
    CHECK(log.summary.late == 0);
    REQUIRE(log.summary.range_use.size() == 1);
    CHECK(log.summary.range_use[0] == Approx(1.0).margin(1e-5));
    CHECK(kind_count(log, "undelivered") == 1);
    CHECK_FALSE(has_finish(log, 0));
    // Nothing moves after it stops; its load stays on board.
    CHECK(log.poses.back().load[0] == 1);
    CHECK(log.poses.back().pos[0].x == Approx(50.0).margin(1e-3));
    const auto report = sim::check_run(c.plan, log.summary);
    INFO(sim::format_check_report(report));
    CHECK_FALSE(report.passed);
    REQUIRE(find_row(report, "undelivered") != nullptr);
    CHECK(find_row(report, "undelivered")->simulated == 1.0);
    CHECK_FALSE(find_row(report, "undelivered")->ok);
    REQUIRE(find_row(report, "late") != nullptr);
    CHECK(find_row(report, "late")->ok);
  }
  SECTION("at a waypoint: the range ends exactly at the depot") {
    testing::LimitCase c = testing::direct_trip();
    c.scenario.range = {10.0};
    const sim::SimLog log = sim::simulate(c.scenario, c.plan, config);
    INFO(violations_text(log));
    const auto dead = violations_of(log, "battery_exhausted");
    REQUIRE(dead.size() == 1);
    CHECK(dead[0]->action == 2);  // it picks up, then cannot leave
    CHECK(dead[0]->packages == std::vector<int>{0});
    CHECK(dead[0]->pos.x == Approx(10.0).margin(1e-3));
    CHECK(log.summary.robot_distance[0] == Approx(10.0).margin(1e-4));
    CHECK(log.summary.undelivered == 1);
  }
  SECTION("before a hand-over: the receiver's wait ends in a deadlock, not a hang") {
    Scenario s = hand_scenario(rectangle(100, 60), {10, 30}, {{90, 30}}, {{5, 30}, {60, 30}}, 2);
    s.range = {30.0, 100.0};  // robot 0 needs 5 + 40 m to reach the relay
    const Vec2 relay{50, 30};
    TimelineBuilder r0(0, s.robots[0], s.speed, s.service_time);
    r0.travel(s.depot);
    r0.service(ActionKind::kPickup, {0});
    r0.travel(relay);
    r0.service(ActionKind::kDeposit, {0}, 0);
    TimelineBuilder r1(1, s.robots[1], s.speed, s.service_time);
    r1.travel(relay);
    r1.wait_until(r0.time(), {0}, 0);
    r1.service(ActionKind::kPickup, {0}, 0);
    r1.travel(s.goals[0]);
    r1.service(ActionKind::kDeliver, {0});
    const Plan plan = hand_plan(s, {r0.take(), r1.take()}, {relay});
    const sim::SimLog log = sim::simulate(s, plan, config);
    INFO(violations_text(log));
    CHECK(kind_count(log, "battery_exhausted") == 1);
    CHECK(kind_count(log, "deadlock") == 1);
    CHECK(kind_count(log, "undelivered") == 1);
    CHECK(kind_count(log, "time-limit") == 0);
    CHECK(log.summary.undelivered == 1);
    CHECK(log.summary.robot_distance[0] == Approx(30.0).margin(1e-4));
    CHECK(log.summary.sim_seconds < 60.0);
    CHECK_FALSE(has_finish(log, 1));
  }
}

TEST_CASE("sim limits: a range exactly sufficient is no violation", "[sim][limits]") {
  SECTION("one straight trip") {
    testing::LimitCase c = testing::direct_trip();
    c.scenario.range = {90.0};
    REQUIRE(check::validate_plan(c.scenario, c.plan).empty());
    const sim::SimLog log = sim::simulate(c.scenario, c.plan, {});
    INFO(violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(log.summary.delivered == 1);
    CHECK(log.summary.undelivered == 0);
    CHECK(log.summary.range_use[0] == Approx(1.0).margin(1e-6));
    CHECK(sim::check_run(c.plan, log.summary).passed);
  }
  SECTION("many diagonal legs, the range set to the planned distance") {
    Scenario s =
        hand_scenario(rectangle(60, 40), {5, 5},
                      {{50.3, 5.7}, {49.1, 35.2}, {10.9, 34.4}, {31.7, 21.3}}, {{0.4, 0.2}}, 1);
    TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
    for (int k = 0; k < s.packages(); ++k) {
      tb.travel(s.depot);
      tb.service(ActionKind::kPickup, {k});
      tb.travel(s.goals[k]);
      tb.service(ActionKind::kDeliver, {k});
    }
    const Plan plan = hand_plan(s, {tb.take()});
    s.range = {plan.predicted.robot_distance[0]};
    REQUIRE(check::validate_plan(s, plan).empty());
    const sim::SimLog log = sim::simulate(s, plan, {});
    INFO(violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(log.summary.delivered == s.packages());
    CHECK(sim::check_run(plan, log.summary).passed);
  }
}

TEST_CASE("sim limits: a deadline met exactly passes, one missed by a little is late",
          "[sim][limits]") {
  testing::LimitCase c = testing::direct_trip();
  const double makespan = c.plan.predicted.makespan;
  REQUIRE(makespan == Approx(64.0));
  SECTION("met exactly") {
    c.scenario.deadline = makespan;
    CHECK(check::validate_plan(c.scenario, c.plan).empty());
    const sim::SimLog log = sim::simulate(c.scenario, c.plan, {});
    INFO(violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(log.summary.limits);
    CHECK(log.summary.late == 0);
    CHECK(log.summary.range_use.empty());  // no ranges
    CHECK(sim::check_run(c.plan, log.summary).passed);
  }
  SECTION("missed by half a second") {
    c.scenario.deadline = makespan - 0.5;
    const auto v = check::validate_plan(c.scenario, c.plan);
    REQUIRE(v.size() == 1);
    CHECK(v[0].kind == "late");
    CHECK(v[0].package == 0);
    CHECK(v[0].action == 3);
    CHECK_THAT(v[0].message, Catch::Contains("0.50 s after the deadline"));
    const sim::SimLog log = sim::simulate(c.scenario, c.plan, {});
    INFO(violations_text(log));
    const auto late = violations_of(log, "late");
    REQUIRE(late.size() == 1);
    CHECK(late[0]->packages == std::vector<int>{0});
    CHECK_THAT(late[0]->message, Catch::Contains("0.50 s after the deadline"));
    CHECK(log.summary.violations == 1);
    CHECK(log.summary.late == 1);
    CHECK(log.summary.delivered == 1);  // late, but delivered
    CHECK(log.summary.undelivered == 0);
    const auto report = sim::check_run(c.plan, log.summary);
    CHECK_FALSE(report.passed);
    REQUIRE(find_row(report, "late") != nullptr);
    CHECK(find_row(report, "late")->simulated == 1.0);
  }
}

TEST_CASE("sim limits: leaving the zone is one violation per excursion", "[sim][limits]") {
  for (const bool fixed_steps : {false, true}) {
    for (int detours : {0, 1, 2}) {
      INFO(detours << " detour(s), " << (fixed_steps ? "fixed steps" : "event to event"));
      const testing::LimitCase c = testing::zone_detour(detours);
      REQUIRE(find_scenario_problems(c.scenario).empty());
      const auto v = check::validate_plan(c.scenario, c.plan);
      CHECK(v.size() == static_cast<std::size_t>(detours));
      for (const auto& x : v) CHECK(x.kind == "zone");
      sim::SimConfig config;
      config.fixed_steps = fixed_steps;
      const sim::SimLog log = sim::simulate(c.scenario, c.plan, config);
      INFO(violations_text(log));
      const auto out = violations_of(log, "zone");
      REQUIRE(out.size() == static_cast<std::size_t>(detours));
      CHECK(log.summary.violations == detours);
      CHECK(log.summary.delivered == 1);  // a zone breach does not stop the robot
      for (std::size_t i = 0; i < out.size(); ++i) {
        CHECK(out[i]->robot == 0);
        CHECK(out[i]->action == 2 + 2 * static_cast<int>(i));  // the travel to (60, 20)
        CHECK(out[i]->packages == std::vector<int>{0});
        if (fixed_steps) {
          // Seen on the first step beyond the tolerance.
          CHECK(out[i]->pos.x > 50.01);
          CHECK(out[i]->pos.x < 50.01 + 1.5 * 0.05 + 1e-6);
        } else {
          // Where the straight leg crosses the zone's edge plus the tolerance, at that instant.
          CHECK(out[i]->pos.x == Approx(50.01).margin(1e-9));
          CHECK(out[i]->pos.y == Approx(20.0).margin(1e-9));
          CHECK_THAT(out[i]->message, Catch::Contains("crosses the zone's edge"));
        }
      }
      CHECK(sim::check_run(c.plan, log.summary).passed == (detours == 0));
    }
  }
}

namespace {

// Five robots in a 100 x 40 m yard; the strip x >= 80 is robot 4's zone, the rest the others'.
// Few goals, so the direct planners often leave robot 4 idle and every goal in the big zone;
// ranges and the deadline are drawn so that some plans meet them and some do not.
constexpr const char* kLimitedWorld = R"(name: limited-yard
workspace: {rectangle: {width: 100, height: 40}}
depot: {position: [5, 20]}
robots: {placement: explicit, positions: [[10, 10], [10, 30], [40, 20], [70, 20], [95, 20]]}
goals: {placement: uniform, count: 4}
capacity: 2
speed: 1.5
service_time: 2
zones:
  - {polygon: [[0, 0], [80, 0], [80, 40], [0, 40]], robots: [0, 1, 2, 3]}
  - {polygon: [[80, 0], [100, 0], [100, 40], [80, 40]], robots: [4]}
range: {min: 60, max: 200}
deadline: 110
)";

// The simulator's name for a validator limit kind.
std::string sim_kind(const std::string& validator_kind) {
  return validator_kind == "range" ? "battery_exhausted" : validator_kind;
}

}  // namespace

TEST_CASE("sim limits: plans within the limits and plans cut to them run clean, breaches show",
          "[sim][limits]") {
  const world::World w = io::load_world(io::parse_yaml(kLimitedWorld, "limited-yard.yaml"));
  int clean = 0;
  int breached = 0;
  std::map<std::string, int> plans_with;  // plans whose simulation shows each limit kind
  for (const std::string name : {"hungarian-batched", "vcst-rcp"}) {
    const methods::MethodInfo* m = methods::find_method(name);
    REQUIRE(m != nullptr);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      INFO(name << " seed " << seed);
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(s.has_limits());
      // The method's own plan, before run_method cuts it to the limits: its breaches must show.
      SearchClock clock;
      const Plan plan = m->solve(s, methods::default_params(*m), clock);
      const auto limit_v = limit_violations(s, plan);
      std::set<std::string> expected;
      for (const auto& v : limit_v) {
        UNSCOPED_INFO("validator " << v.kind << ": " << v.message);
        expected.insert(sim_kind(v.kind));
      }
      REQUIRE(check::validate_plan(s, plan).size() == limit_v.size());  // sound otherwise
      const sim::SimLog log = sim::simulate(s, plan, {});
      INFO(violations_text(log));
      CHECK(log.summary.limits);
      CHECK(log.summary.undelivered == s.packages() - log.summary.delivered);
      std::set<std::string> seen;
      for (const std::string kind : {"zone", "battery_exhausted", "late"}) {
        if (kind_count(log, kind) > 0) seen.insert(kind);
      }
      if (expected.empty()) {
        ++clean;
        CHECK(log.summary.violations == 0);
        CHECK(sim::check_run(plan, log.summary).passed);
        continue;
      }
      ++breached;
      // The first breach happens as planned, so the simulator sees at least one; it never
      // reports a limit the validator did not find (a dead robot may pre-empt later ones).
      CHECK_FALSE(seen.empty());
      for (const std::string& kind : seen) {
        CHECK(expected.count(kind) == 1);
        ++plans_with[kind];
      }
      CHECK_FALSE(sim::check_run(plan, log.summary).passed);
      // Cut to the limits, the same plan runs as predicted.
      const Plan cut = methods::run_method(*m, s, methods::default_params(*m));
      CHECK(check::validate_plan(s, cut).empty());
      const sim::SimLog cut_log = sim::simulate(s, cut, {});
      INFO(violations_text(cut_log));
      CHECK(cut_log.summary.violations == 0);
      CHECK(sim::check_run(cut, cut_log.summary).passed);
    }
  }
  WARN(clean << " plans met every limit, " << breached << " broke one; simulated: "
              << plans_with["zone"] << " zone, " << plans_with["battery_exhausted"]
              << " battery_exhausted, " << plans_with["late"] << " late");
  CHECK(clean > 0);
  CHECK(breached > 0);
  for (const char* kind : {"zone", "battery_exhausted", "late"}) CHECK(plans_with[kind] > 0);
}
