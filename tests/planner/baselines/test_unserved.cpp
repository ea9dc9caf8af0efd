// The direct baselines under zones, range and deadline: hand cases whose answer is known, down to
// the status, unserved list and reason of a plan that cannot serve everything (unserved.cpp).
// Which robot can deliver a package alone is tested in tests/planner/limits/test_reach.cpp.

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/baselines/hungarian.hpp"
#include "planner/check/validator.hpp"
#include "planner/limits/breaches.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Contains;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

struct Direct {
  const char* name;
  Plan (*plan)(const Scenario&, bool ret);
};

const std::vector<Direct>& direct_methods() {
  static const std::vector<Direct> kMethods = {
      {"hungarian",
       [](const Scenario& s, bool ret) { return baselines::plan_hungarian(s, {ret}); }},
      {"hungarian-batched",
       [](const Scenario& s, bool ret) { return baselines::plan_hungarian_batched(s, {ret}); }},
      {"cvrp",
       [](const Scenario& s, bool ret) {
         baselines::CvrpMethodParams p;
         p.return_to_depot = ret;
         p.iterations = 100;  // tiny instances: structure, not quality
         return baselines::plan_cvrp(s, p);
       }},
  };
  return kMethods;
}

std::set<int> delivered(const Plan& p) {
  std::set<int> out;
  for (const auto& t : p.timelines) {
    for (const auto& a : t.actions) {
      if (a.kind == ActionKind::kDeliver) out.insert(a.packages.begin(), a.packages.end());
    }
  }
  return out;
}

// The served part is sound and within the limits; the only complaint of the validator is that
// the unserved packages stay at the depot.
void require_served_part_sound(const Scenario& s, const Plan& p) {
  const std::set<int> unserved(p.unserved.begin(), p.unserved.end());
  for (const auto& v : check::validate_plan(s, p)) {
    INFO(v.kind << ": " << v.message);
    CHECK(
        ((v.kind == "undelivered" || v.kind == "never-picked") && unserved.count(v.package) == 1));
  }
  for (const auto& b : limits::find_limit_breaches(s, p)) FAIL_CHECK(b.message);
  for (int k = 0; k < s.packages(); ++k) CHECK(delivered(p).count(k) + unserved.count(k) == 1);
}

}  // namespace

TEST_CASE("direct limits: a goal only a handoff reaches is unserved, the rest served",
          "[limits][baselines]") {
  // Robot 0 waits at the depot with 60 m, robot 1 starts 70 m out with 60 m. Goal 2, 90 m out,
  // needs a handoff (robot 0 to x = 50, robot 1 from there); goals 0 and 1 robot 0 can serve.
  Scenario s = hand_scenario(rectangle(100, 20), {0, 10}, {{10, 10}, {20, 10}, {90, 10}},
                             {{0, 10}, {70, 10}}, 1);
  s.range = {60, 60};
  REQUIRE(find_scenario_problems(s).empty());
  for (const auto& m : direct_methods()) {
    INFO(m.name);
    const Plan p = m.plan(s, false);
    CHECK(p.status == PlanStatus::kInfeasible);
    CHECK(p.unserved == std::vector<int>{2});
    CHECK_THAT(p.reason, Contains("goal 2") && Contains("robot 0") && Contains("90 m") &&
                             Contains("60 m range") && Contains("handoff"));
    CHECK(delivered(p) == std::set<int>{0, 1});
    require_served_part_sound(s, p);
  }
}

TEST_CASE("direct limits: a range exactly sufficient is ok, the drive back is counted",
          "[limits][baselines]") {
  const Vec2 start{1, 2}, depot{11, 7}, goal{37, 3};
  Scenario s = hand_scenario(rectangle(40, 10), depot, {goal}, {start}, 1);
  s.range = {distance(start, depot) + distance(depot, goal)};
  for (const auto& m : direct_methods()) {
    INFO(m.name);
    const Plan p = m.plan(s, false);
    CHECK(p.status == PlanStatus::kOk);
    CHECK(p.reason.empty());
    CHECK(p.unserved.empty());
    require_served_part_sound(s, p);
    // With return=true the same range no longer covers the drive back.
    const Plan back = m.plan(s, true);
    CHECK(back.status == PlanStatus::kInfeasible);
    CHECK(back.unserved == std::vector<int>{0});
    CHECK_THAT(back.reason, Contains("goal 0") && Contains("robot 0") && Contains("drive back"));
    require_served_part_sound(s, back);
  }
}

TEST_CASE("direct limits: a deadline exactly met is ok, one too early is not",
          "[limits][baselines]") {
  // One robot at the depot, goals 30 m east and west, 1.5 m/s, 2 s service: deliveries end at
  // 2 + 20 + 2 = 24 s and 24 + 20 + 2 + 20 + 2 = 68 s.
  Scenario s = hand_scenario(rectangle(60, 10), {30, 5}, {{60, 5}, {0, 5}}, {{30, 5}}, 1);
  s.deadline = 68.0;
  for (const auto& m : direct_methods()) {
    INFO(m.name);
    const Plan p = m.plan(s, false);
    CHECK(p.status == PlanStatus::kOk);
    CHECK(p.predicted.makespan == Approx(68.0));
    require_served_part_sound(s, p);
  }
  s.deadline = 67.5;  // the second delivery is late: one package stays
  for (const auto& m : direct_methods()) {
    INFO(m.name);
    const Plan p = m.plan(s, false);
    CHECK(p.status == PlanStatus::kInfeasible);
    CHECK(p.unserved.size() == 1);
    CHECK_THAT(p.reason, Contains("left undelivered") && Contains("68.0 s") && Contains("67.5 s"));
    require_served_part_sound(s, p);
  }
  s.deadline = 23.0;  // not even the first delivery is in time
  for (const auto& m : direct_methods()) {
    INFO(m.name);
    const Plan p = m.plan(s, false);
    CHECK(p.status == PlanStatus::kInfeasible);
    CHECK(p.unserved == std::vector<int>{0, 1});
    CHECK_THAT(p.reason, Contains("goal 0") && Contains("24.0 s") &&
                             Contains("deadline of 23.0 s") && Contains("1 more package unserved"));
    require_served_part_sound(s, p);
  }
}

TEST_CASE("direct limits: the depot zone's robots serve only their own zone's goals",
          "[limits][baselines]") {
  // Two zones split at x = 50; robots 0 and 1 share the depot's zone, robot 2 has the other.
  const Scenario s = relayfleet::testing::split_zones();
  REQUIRE(find_scenario_problems(s).empty());
  for (const auto& m : direct_methods()) {
    for (bool ret : {false, true}) {
      INFO(m.name << " return " << ret);
      const Plan p = m.plan(s, ret);
      CHECK(p.status == PlanStatus::kInfeasible);
      CHECK(p.unserved == std::vector<int>{1, 3});
      CHECK_THAT(p.reason, Contains("goal 1") && Contains("no zone that also holds the depot") &&
                               Contains("1 more package unserved"));
      CHECK(delivered(p) == std::set<int>{0, 2});
      CHECK(p.timelines[2].actions.empty());  // robot 2 may not pick up at the depot
      require_served_part_sound(s, p);
    }
  }
}

TEST_CASE("direct limits: cvrp moves a trip to a robot with the range for it", "[limits][cvrp]") {
  // Robot 0 starts at the depot with 30 m; robot 1 starts 10 m away with 200 m. The cheapest
  // assignment gives the one 80 m trip to robot 0, which cannot drive it: the repair hands it
  // to robot 1.
  Scenario s =
      hand_scenario(rectangle(100, 20), {10, 10}, {{50, 10}, {50, 12}}, {{10, 10}, {0, 10}}, 2);
  s.range = {30, 200};
  baselines::CvrpMethodParams p;
  p.iterations = 100;
  const Plan plan = baselines::plan_cvrp(s, p);
  CHECK(plan.status == PlanStatus::kOk);
  CHECK(plan.timelines[0].actions.empty());
  CHECK(delivered(plan) == std::set<int>{0, 1});
  require_served_part_sound(s, plan);
}

TEST_CASE("direct limits: cvrp splits a trip no robot can drive whole", "[limits][cvrp]") {
  // Goals 40 m and 44.7 m from the depot, 20 m apart, capacity 2: one trip, 60 m open. Two
  // robots at the depot with 45 m each can take one goal each, so the repair splits the trip.
  Scenario s =
      hand_scenario(rectangle(100, 40), {50, 10}, {{90, 10}, {90, 30}}, {{50, 10}, {50, 10}}, 2);
  s.range = {45, 45};
  baselines::CvrpMethodParams p;
  p.iterations = 100;
  const Plan plan = baselines::plan_cvrp(s, p);
  CHECK(plan.status == PlanStatus::kOk);
  CHECK(delivered(plan) == std::set<int>{0, 1});
  CHECK(plan.predicted.robot_distance[0] == Approx(40.0));
  CHECK(plan.predicted.robot_distance[1] == Approx(std::sqrt(40.0 * 40.0 + 20.0 * 20.0)));
  require_served_part_sound(s, plan);
}
