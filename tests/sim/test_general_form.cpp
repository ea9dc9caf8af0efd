// The general form in the validator, the simulator and the check (docs/simulator.md): packages
// picked up at their own origins, loads by size against each robot's capacity, each robot at its
// own speed, robot ends, fixed transfer points. On the hand scenario of
// tests/support/general_case.hpp; the lies about these rules are in the tampered-plan catalog.

#include <catch2/catch.hpp>
#include <string>

#include "planner/check/validator.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/general_case.hpp"
#include "tests/support/limit_cases.hpp"

using namespace relayfleet;
using relayfleet::testing::kind_count;
using relayfleet::testing::violations_text;

namespace {

std::string kinds(const std::vector<check::Violation>& found) {
  std::string out;
  for (const auto& v : found) out += v.kind + ": " + v.message + "\n";
  return out;
}

int count(const std::vector<check::Violation>& found, const std::string& kind) {
  int n = 0;
  for (const auto& v : found) n += v.kind == kind ? 1 : 0;
  return n;
}

/// The end of the robot's last service event of `kind` in the log (s), or -1.
double last_event(const sim::SimLog& log, int robot, const std::string& kind) {
  double t = -1.0;
  for (const auto& e : log.events) {
    if (e.robot == robot && e.kind == kind) t = e.t;
  }
  return t;
}

}  // namespace

TEST_CASE("general form: the hand plan validates, and its times follow each robot's speed",
          "[validator][general]") {
  const Scenario s = testing::general_scenario();
  REQUIRE(find_scenario_problems(s).empty());
  const Plan plan = testing::general_plan(s);
  const auto found = check::validate_plan(s, plan);
  INFO(kinds(found));
  CHECK(found.empty());
  // Robot 1 drives at 0.5 m/s: (18, 2) -> (10, 10) takes 2 x 11.31 s.
  const Action& first = plan.timelines[1].actions.front();
  CHECK(first.t_end - first.t_start == Approx(2.0 * std::sqrt(128.0)));
  // The drive to robot 0's end counts: 4.24 + 10 + 10 + 10 + 16.40 m.
  CHECK(plan.predicted.robot_distance[0] ==
        Approx(std::sqrt(18.0) + 30.0 + std::sqrt(13.0 * 13.0 + 13.0 * 13.0)));
}

TEST_CASE("general form: the validator reports origins, sizes, speeds, ends and transfer points",
          "[validator][general]") {
  const Scenario s = testing::general_scenario();
  const Plan honest = testing::general_plan(s);
  SECTION("sizes over the capacity, with the sizes named") {
    Scenario small = s;
    small.capacities = {1, 2, 2};  // robot 0 cannot hold a package of size 2
    small.sizes = {2, 2, 1};
    const auto found = check::validate_plan(small, honest);
    INFO(kinds(found));
    REQUIRE(count(found, "over-capacity") == 2);
    CHECK(found.front().message == "carries a load of 2 = 2 (package(s) 0), capacity is 1");
  }
  SECTION("a pickup away from the origin, though at the depot") {
    Scenario moved = s;
    moved.origins[2] = {12, 15};
    const auto found = check::validate_plan(moved, honest);
    INFO(kinds(found));
    REQUIRE(count(found, "wrong-origin") == 1);
    CHECK(found.front().message == "picks up package 2 at (10, 15), its origin is (12, 15)");
  }
  SECTION("a slower robot than the plan was timed for") {
    Scenario slow = s;
    slow.speeds = {1.0, 0.5, 0.25};
    CHECK(count(check::validate_plan(slow, honest), "too-fast") >= 1);
  }
  SECTION("an end the robot does not reach") {
    Scenario far = s;
    far.ends[1] = Vec2{18, 2};  // robot 1 stops at its last goal, not at its start
    const auto found = check::validate_plan(far, honest);
    INFO(kinds(found));
    REQUIRE(count(found, "missed-end") == 1);
    CHECK(found.front().robot == 1);
  }
  SECTION("a handoff at no transfer point") {
    Scenario other = s;
    other.transfer_points = {{14, 14}};
    const auto found = check::validate_plan(other, honest);
    INFO(kinds(found));
    CHECK(count(found, "off-transfer-point") == 2);  // the deposit and the pickup
  }
  SECTION("the range counts the drive to the end") {
    Scenario ranged = s;
    const double d0 = honest.predicted.robot_distance[0];
    ranged.range = {d0 - 1.0, 100.0, 100.0};  // enough for all but the last metre home
    const auto found = check::validate_plan(ranged, honest);
    INFO(kinds(found));
    REQUIRE(count(found, "range") == 1);
    CHECK(found.front().action == static_cast<int>(honest.timelines[0].actions.size()) - 1);
    ranged.range[0] = d0 + 1e-3;
    CHECK(check::validate_plan(ranged, honest).empty());
  }
}

TEST_CASE("general form: the simulator runs the hand plan clean at each robot's speed",
          "[sim][general]") {
  const Scenario s = testing::general_scenario();
  const Plan plan = testing::general_plan(s);
  for (const bool collisions : {false, true}) {
    for (const bool fixed : {false, true}) {
      INFO("collisions " << collisions << ", fixed steps " << fixed);
      sim::SimConfig config;
      config.collisions = collisions;
      config.fixed_steps = fixed;
      config.dt = 0.05;
      const sim::SimLog log = sim::simulate(s, plan, config);
      INFO(violations_text(log));
      CHECK(log.summary.violations == 0);
      CHECK(log.summary.delivered == 3);
      const auto report = sim::check_run(plan, log.summary);
      INFO(sim::format_check_report(report));
      CHECK(report.passed);
      // The slow robot delivers when its 0.5 m/s say, not at the fleet's 1 m/s.
      const Action& deliver = plan.timelines[1].actions.back();
      CHECK(last_event(log, 1, "deliver") == Approx(deliver.t_end).margin(collisions ? 0.5 : 0.06));
      // Robot 0 drove to its end: the odometry has the last leg.
      CHECK(log.summary.robot_distance[0] ==
            Approx(plan.predicted.robot_distance[0]).epsilon(collisions ? 1e-2 : 1e-3));
    }
  }
}

TEST_CASE("general form: the simulator holds sizes against each robot's own capacity",
          "[sim][general]") {
  Scenario s = testing::general_scenario();
  const Plan plan = testing::general_plan(s);
  s.capacities = {1, 2, 2};
  const sim::SimLog log = sim::simulate(s, plan, {});
  INFO(violations_text(log));
  CHECK(kind_count(log, "over-capacity") == 2);
  CHECK(log.summary.delivered == 1);
  bool named = false;
  for (const auto& e : log.events) {
    named = named || e.message ==
                         "robot 0 carries 0 of its capacity 1: package(s) 0 (size 2) "
                         "stay at its origin";
  }
  CHECK(named);
  CHECK_FALSE(sim::check_run(plan, log.summary).passed);
}
