// Walls and shelves from planning to the check (docs/design.md §12): every method on hand-built
// obstacle scenarios plans around them or refuses with a reason; its plan validates, keeps every
// travel out of the grown obstacles, is no shorter than the lower bound, simulates with no
// violation and passes the check. A plan that cuts through a shelf is caught by all three.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "planner/geometry/free_space.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_plan;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A 30 x 20 m floor with two rows of three 6 x 2 m shelves, the depot at the left wall, goals
// at shelf faces on both sides of every aisle, three robots of 0.3 m and capacity 2.
Scenario shelf_floor() {
  std::vector<Vec2> goals;
  std::vector<std::vector<Vec2>> shelves;
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 3; ++col) {
      const double x = 5.0 + 8.0 * col;
      const double y = 5.0 + 8.0 * row;
      shelves.push_back(box(x, y, x + 6.0, y + 2.0));
      goals.push_back({x + 1.5 + col, y - 0.5});
      goals.push_back({x + 4.5 - row, y + 2.5});
    }
  }
  Scenario s = hand_scenario(rectangle(30, 20), {0.5, 10}, goals, {{1, 2}, {1, 18}, {29, 10}}, 2);
  s.obstacles = shelves;
  s.robot_radius = 0.3;
  s.service_time = 2.0;
  return s;
}

// An L-shaped floor (the top right quarter missing) with a wall stub; packages from origins in
// one arm to goals in the other, robot ends.
Scenario l_floor() {
  const std::vector<Vec2> l{{0, 0}, {24, 0}, {24, 10}, {10, 10}, {10, 24}, {0, 24}};
  Scenario s =
      hand_scenario(l, {2, 2}, {{20, 5}, {22, 8}, {5, 20}, {8, 22}, {18, 2}}, {{3, 3}, {4, 12}}, 2);
  s.obstacles = {box(4, 6, 8, 7), box(14, 3, 15, 9)};
  s.robot_radius = 0.25;
  s.origins = {{5, 21}, {6, 22}, {20, 4}, {21, 6}, {2, 20}};
  s.ends = {Vec2{1, 1}, std::nullopt};
  return s;
}

std::string text(const std::vector<check::Violation>& found) {
  std::string out;
  for (const auto& v : found) out += v.kind + ": " + v.message + "\n";
  return out;
}

void check_every_method(const Scenario& s) {
  REQUIRE(find_scenario_problems(s).empty());
  const paths::Metric* metric = paths::metric_of(s);
  REQUIRE(metric != nullptr);
  const double bound = bounds::compute_lower_bounds(s).lower_bound;
  for (const methods::MethodInfo& method : methods::all_methods()) {
    INFO("method " << method.name);
    ParamList given;
    if (methods::find_param(method, "iterations") != nullptr) {
      given.emplace_back("iterations", ParamValue(60LL));
    }
    std::vector<methods::ParamProblem> problems;
    const auto params = methods::resolve_params(method, given, &problems);
    REQUIRE(problems.empty());
    const Plan plan = methods::run_method(method, s, params);
    if (method.name.rfind("vcst", 0) == 0 || method.name == "gmm-lloyd") {
      CHECK(plan.status == PlanStatus::kUnsupported);
      // The general form's features are named first; in the special case, the obstacles.
      if (find_features(s).empty()) CHECK_THAT(plan.reason, Catch::Contains("obstacles"));
      continue;
    }
    if (plan.status == PlanStatus::kUnsupported) {  // a feature of the general form it lacks
      CHECK_FALSE(find_features(s).empty());
      CHECK_THAT(plan.reason, !Catch::Contains("obstacles"));
      continue;
    }
    REQUIRE(plan.status == PlanStatus::kOk);
    const auto found = check::validate_plan(s, plan);
    INFO(text(found));
    CHECK(found.empty());
    int bends = 0;
    for (const Timeline& tl : plan.timelines) {
      Vec2 at = s.robots[tl.robot];
      for (const Action& a : tl.actions) {
        if (a.kind != ActionKind::kTravel) continue;
        CHECK(metric->space().clear(at, a.to));
        at = a.to;
        ++bends;
      }
    }
    CHECK(bends > 0);
    CHECK(plan.predicted.fleet_distance >= bound - 1e-6);
    const sim::SimLog log = sim::simulate(s, plan, sim::SimConfig{});
    CHECK(log.summary.violations == 0);
    const sim::CheckReport report = sim::check_run(plan, log.summary);
    INFO(sim::format_check_report(report));
    CHECK(report.passed);
  }
}

}  // namespace

TEST_CASE("obstacles: every method plans around shelves, simulates clean and passes its check",
          "[obstacles][pipeline]") {
  check_every_method(shelf_floor());
}

TEST_CASE("obstacles: every method plans in an L-shaped floor with walls, origins and ends",
          "[obstacles][pipeline]") {
  check_every_method(l_floor());
}

TEST_CASE(
    "obstacles: the straight line is the path where nothing is in the way, and longer "
    "than it where a shelf is",
    "[obstacles][pipeline]") {
  const Scenario s = shelf_floor();
  // Along the open aisle between the shelf rows: straight.
  CHECK(paths::travel_distance(s, {1, 10}, {29, 10}) == Approx(28.0));
  // From below the first shelf to above it: around its end.
  const double around = paths::travel_distance(s, {8, 4.5}, {8, 7.5});
  CHECK(around > 3.0 + 2.0);
  const auto w = paths::metric_of(s)->path({8, 4.5}, {8, 7.5});  // the start, corners, the end
  CHECK(w.size() >= 4);
}

TEST_CASE("obstacles: the lower bound holds on random shelf scenarios for the routing methods",
          "[obstacles][pipeline][bounds]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Scenario s = shelf_floor();
    // Move the robots' starts along the left wall with the seed.
    for (int m = 0; m < s.fleet_size(); ++m)
      s.robots[m] = {0.5, 1.0 + 4.0 * m + static_cast<double>(seed)};
    const double bound = bounds::compute_lower_bounds(s).lower_bound;
    // Path distances make the bound larger than the open plane's, never larger than a plan.
    Scenario open = s;
    open.obstacles.clear();
    CHECK(bound >= bounds::compute_lower_bounds(open).lower_bound - 1e-9);
    for (const char* name : {"hungarian", "cvrp", "pdp"}) {
      const methods::MethodInfo* method = methods::find_method(name);
      REQUIRE(method != nullptr);
      ParamList given;
      if (methods::find_param(*method, "iterations") != nullptr) {
        given.emplace_back("iterations", ParamValue(40LL));
      }
      std::vector<methods::ParamProblem> problems;
      const Plan plan =
          methods::run_method(*method, s, methods::resolve_params(*method, given, &problems));
      REQUIRE(plan.status == PlanStatus::kOk);
      INFO(name << " seed " << seed);
      CHECK(plan.predicted.fleet_distance >= bound - 1e-6);
    }
  }
}

TEST_CASE(
    "obstacles: a plan cutting through a shelf is caught by the validator, the simulator "
    "and the check",
    "[obstacles][pipeline][tamper]") {
  const Scenario s = shelf_floor();
  // Robot 0 takes package 0 (goal below the first shelf) and drives straight through that shelf
  // to the goal above it.
  schedule::TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.travel(s.depot);
  tb.service(ActionKind::kPickup, {0, 1});
  tb.travel({4.0, 4.5});  // round the shelf's corner, then along its face
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  tb.travel(s.goals[1]);
  tb.service(ActionKind::kDeliver, {1});
  std::vector<Timeline> timelines{tb.take()};
  for (int m = 1; m < s.fleet_size(); ++m) timelines.push_back({m, {}});
  Plan plan = hand_plan(s, timelines);
  for (int k = 2; k < s.packages(); ++k) plan.unserved.push_back(k);
  plan.status = PlanStatus::kInfeasible;
  const auto found = check::validate_plan(s, plan);
  int obstacle = 0;
  for (const auto& v : found) {
    if (v.kind == "obstacle") {
      ++obstacle;
      CHECK_THAT(v.message, Catch::Contains("obstacle 0"));
    }
  }
  INFO(text(found));
  CHECK(obstacle == 1);
  const sim::SimLog log = sim::simulate(s, plan, sim::SimConfig{});
  CHECK(log.summary.violations > 0);
  bool contact = false;
  for (const auto& e : log.events) {
    contact = contact || (e.kind == "violation" && e.violation == "wall-contact");
  }
  CHECK(contact);
  CHECK_FALSE(sim::check_run(plan, log.summary).passed);
}
