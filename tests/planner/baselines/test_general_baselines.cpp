// The direct baselines and cvrp on the general form (docs/baselines.md "The general form",
// docs/cvrp.md "Mixed fleets and ends"): small hand-built scenarios with origins, sizes, ends and
// mixed fleets, checked on the timelines themselves (tests/support/general_checks).

#include <catch2/catch.hpp>

#include "planner/baselines/hungarian.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/methods/registry.hpp"
#include "tests/support/general_checks.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

Plan run(const std::string& name, const Scenario& s, ParamList given = {}) {
  const methods::MethodInfo* method = methods::find_method(name);
  REQUIRE(method != nullptr);
  std::vector<methods::ParamProblem> problems;
  const auto params = methods::resolve_params(*method, given, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(*method, s, params);
}

// Two stores, four packages, a cart (capacity 4, 2 m/s) and a courier (capacity 1, 1 m/s) that
// both end at (0, 0); package 3 (size 3) fits only the cart.
Scenario two_stores() {
  Scenario s = testing::hand_scenario(testing::rectangle(30, 30), {15, 15},
                                      {{25, 5}, {26, 6}, {5, 25}, {24, 4}}, {{2, 2}, {28, 28}}, 1,
                                      1.0, 1.0);
  s.has_depot = false;
  s.origins = {{10, 10}, {10, 10}, {20, 20}, {10, 10}};
  s.sizes = {1, 1, 1, 3};
  s.capacities = {4, 1};
  s.speeds = {2.0, 1.0};
  s.ends = {Vec2{0, 0}, Vec2{0, 0}};
  return s;
}

}  // namespace

TEST_CASE("hungarian baselines plan the general form: origins, sizes, ends, mixed fleets",
          "[hungarian][general]") {
  for (const char* name : {"hungarian", "hungarian-batched"}) {
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
      const Scenario s = testing::general_scenario(seed, seed % 2 == 0);
      REQUIRE(find_scenario_problems(s).empty());
      for (const char* ret : {"false", "true"}) {
        INFO(name << " seed " << seed << " return=" << ret);
        const Plan plan = run(name, s, {{"return", std::string(ret) == "true"}});
        CHECK(plan.status == PlanStatus::kOk);
        CHECK(plan.unserved.empty());
        CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
      }
    }
  }
}

TEST_CASE("hungarian-batched carries packages sharing an origin together, within capacity",
          "[hungarian][general]") {
  const Scenario s = two_stores();
  REQUIRE(find_scenario_problems(s).empty());
  const Plan plan = run("hungarian-batched", s);
  REQUIRE(plan.status == PlanStatus::kOk);
  CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
  // Package 3 (size 3) rides only on robot 0; the courier never carries more than one package.
  for (const Timeline& t : plan.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind != ActionKind::kPickup) continue;
      for (int k : a.packages) CHECK(s.origin_of(k) == s.origin_of(a.packages.front()));
      if (t.robot == 1) CHECK(a.packages.size() == 1);
      if (t.robot == 1) CHECK(a.packages.front() != 3);
    }
  }
  // Some pickup takes two packages at the store (10, 10): the batch.
  bool shared = false;
  for (const Action& a : plan.timelines[0].actions) {
    if (a.kind == ActionKind::kPickup && a.packages.size() > 1) shared = true;
  }
  CHECK(shared);
  // Each robot's last action is its drive to (0, 0), and the cart's times follow its 2 m/s.
  for (const Timeline& t : plan.timelines) {
    REQUIRE(!t.actions.empty());
    CHECK(t.actions.back().kind == ActionKind::kTravel);
    CHECK(t.actions.back().to == Vec2{0, 0});
  }
  const Action& first = plan.timelines[0].actions.front();
  CHECK(first.t_end == Approx(distance(s.robots[0], first.to) / 2.0));
}

TEST_CASE("a robot with an end that serves nothing drives from its start to its end",
          "[hungarian][general]") {
  Scenario s = two_stores();
  s.goals = {{25, 5}};
  s.origins = {{10, 10}};
  s.sizes = {1};
  for (const char* name : {"hungarian", "hungarian-batched"}) {
    INFO(name);
    const Plan plan = run(name, s);
    REQUIRE(plan.status == PlanStatus::kOk);
    CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
    const Timeline& idle = plan.timelines[1];  // the cart at (2, 2) is nearer the store
    REQUIRE(idle.actions.size() == 1);
    CHECK(idle.actions[0].to == Vec2{0, 0});
    CHECK(plan.predicted.robot_distance[1] == Approx(distance({28, 28}, {0, 0})));
    // The fleet distance counts both drives to the end.
    const double served = plan.predicted.robot_distance[0];
    CHECK(served == Approx(distance({2, 2}, {10, 10}) + distance({10, 10}, {25, 5}) +
                           distance({25, 5}, {0, 0})));
  }
}

TEST_CASE("hungarian baselines keep range (with the drive to the end) and deadline in the general "
          "form", "[hungarian][general][limits]") {
  int cut_short = 0;
  for (const char* name : {"hungarian", "hungarian-batched"}) {
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
      Scenario s = testing::general_scenario(seed, seed % 2 == 1);
      // Enough for the drive to the end, not always for every trip.
      for (int m = 0; m < s.fleet_size(); ++m) {
        s.range.push_back(distance(s.robots[m], *s.end_of(m)) + 60.0 + 10.0 * m);
      }
      s.deadline = seed % 3 == 0 ? 60.0 : kUnlimited;
      REQUIRE(find_scenario_problems(s).empty());
      INFO(name << " seed " << seed);
      const Plan plan = run(name, s);
      CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
      CHECK(limits::find_limit_breaches(s, plan).empty());
      for (int m = 0; m < s.fleet_size(); ++m) {
        CHECK(plan.predicted.robot_distance[m] <= s.range_of(m) + 1e-9);
      }
      if (plan.status != PlanStatus::kOk) {
        CHECK(plan.status == PlanStatus::kInfeasible);
        CHECK_FALSE(plan.unserved.empty());
        CHECK_FALSE(plan.reason.empty());
        ++cut_short;
      }
    }
  }
  CHECK(cut_short > 0);  // the limits bind somewhere
}

namespace {

// general_scenario with every package at one point: the depot, or a store without a depot.
Scenario one_origin(std::uint64_t seed) {
  Scenario s = testing::general_scenario(seed, seed % 2 == 0);
  const Vec2 at = s.has_depot ? s.depot : Vec2{8, 30};
  for (Vec2& o : s.origins) o = at;
  return s;
}

}  // namespace

TEST_CASE("cvrp plans one-origin scenarios with mixed fleets, sizes and ends", "[cvrp][general]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Scenario s = one_origin(seed);
    REQUIRE(find_scenario_problems(s).empty());
    for (const char* fleet : {"min", "all"}) {
      INFO("seed " << seed << " fleet=" << fleet);
      const Plan plan = run("cvrp", s, {{"iterations", 200LL}, {"fleet", std::string(fleet)}});
      CHECK(plan.status == PlanStatus::kOk);
      CHECK(plan.unserved.empty());
      CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
    }
  }
}

TEST_CASE("cvrp gives a trip only to a robot that can carry it and ends robots at their ends",
          "[cvrp][general]") {
  Scenario s = two_stores();
  s.origins.assign(4, Vec2{10, 10});
  const Plan plan = run("cvrp", s, {{"iterations", 200LL}, {"fleet", std::string("all")}});
  REQUIRE(plan.status == PlanStatus::kOk);
  CHECK(testing::general_form_problems(s, plan) == std::vector<std::string>{});
  for (const Timeline& t : plan.timelines) {
    REQUIRE(!t.actions.empty());
    CHECK(t.actions.back().to == Vec2{0, 0});
  }
  // The courier (capacity 1) never takes package 3 (size 3) nor two packages at once.
  for (const Action& a : plan.timelines[1].actions) {
    if (a.kind == ActionKind::kPickup) CHECK(a.packages.size() == 1);
    for (int k : a.packages) CHECK(k != 3);
  }
  // Never longer than carrying one package per trip.
  CHECK(plan.predicted.fleet_distance <= run("hungarian", s).predicted.fleet_distance + 1e-9);
}

TEST_CASE("cvrp refuses several origins and the general form under limits, naming the use",
          "[cvrp][general]") {
  Scenario s = two_stores();  // packages at (10, 10) and (20, 20)
  const Plan several = run("cvrp", s, {{"iterations", 200LL}});
  CHECK(several.status == PlanStatus::kUnsupported);
  CHECK(several.reason ==
        "cvrp needs one origin for every package: package 2 starts at (20, 20), package 0 at "
        "(10, 10)");
  CHECK(several.unserved == std::vector<int>{0, 1, 2, 3});
  s.origins.assign(4, Vec2{10, 10});
  s.deadline = 500.0;
  const Plan limited = run("cvrp", s, {{"iterations", 200LL}});
  CHECK(limited.status == PlanStatus::kUnsupported);
  CHECK(limited.reason ==
        "cvrp plans the general form only without zones, range or deadline: package 0 starts at "
        "(10, 10)");
}

TEST_CASE("cvrp plans transfer points alone as the special case, limits or not", "[cvrp][general]") {
  Scenario plain = testing::hand_scenario(testing::rectangle(30, 30), {15, 15},
                                          {{25, 5}, {26, 6}, {5, 25}, {24, 4}}, {{2, 2}, {28, 28}},
                                          2);
  plain.deadline = 400.0;
  Scenario points = plain;
  points.transfer_points = {{15, 0}};
  Plan a = run("cvrp", plain, {{"iterations", 200LL}});
  Plan b = run("cvrp", points, {{"iterations", 200LL}});
  REQUIRE(b.status == PlanStatus::kOk);
  REQUIRE(a.timelines.size() == b.timelines.size());
  for (std::size_t r = 0; r < a.timelines.size(); ++r) {
    REQUIRE(a.timelines[r].actions.size() == b.timelines[r].actions.size());
    for (std::size_t i = 0; i < a.timelines[r].actions.size(); ++i) {
      CHECK(a.timelines[r].actions[i].to == b.timelines[r].actions[i].to);
      CHECK(a.timelines[r].actions[i].t_end == b.timelines[r].actions[i].t_end);
    }
  }
}
