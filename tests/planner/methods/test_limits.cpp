// Every method under zones, range and deadline: a plan is ok only within the limits; otherwise it
// is infeasible with a reason, and what it serves it serves within the limits (docs/design.md §9):
// the baselines plan so, and run_method cuts the relay methods' plans to the limits.

#include <catch2/catch.hpp>
#include <set>

#include "planner/check/validator.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/vcst/vcst.hpp"
#include "planner/world/world.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Contains;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

// A 200 m x 100 m yard with the depot in the middle, 6 robots and 30 goals anywhere; ranges of
// 250-600 m and a 500 s deadline; zones: none, a west and an east half (the depot on their shared
// edge, so both halves' robots pick up there), or each robot's Voronoi cell.
world::World limited_world(world::ZoneMode zones) {
  world::World w;
  w.name = "limits";
  w.workspace = rectangle(200, 100);
  w.depot = {world::Placement::kExplicit, {100, 50}};
  w.robots.placement = world::Placement::kUniform;
  w.robots.count = 6;
  w.goals.placement = world::Placement::kUniform;
  w.goals.count = 30;
  w.capacity = 3;
  w.speed = 1.5;
  w.service_time = 2.0;
  w.zones.mode = zones;
  if (zones == world::ZoneMode::kGrid) {
    w.zones.cols = 2;
    w.zones.rows = 1;
  }
  w.range = {250, 600};
  w.deadline = 500;
  return w;
}

struct MethodCase {
  std::string label;
  const methods::MethodInfo* method;
  methods::ParamValues params;
  bool within;  // plans within the limits (a direct baseline or relay; else it only reports breaches)
};

std::vector<MethodCase> method_cases() {
  std::vector<MethodCase> out;
  for (const std::string& name : methods::method_names()) {
    const methods::MethodInfo* m = methods::find_method(name);
    const bool direct = name == "hungarian" || name == "hungarian-batched" || name == "cvrp";
    for (bool ret : {false, true}) {
      if (ret && !direct) continue;
      ParamList given;
      if (direct) given.emplace_back("return", ret);
      if (name == "cvrp") given.emplace_back("iterations", 200LL);  // structure, not quality
      if (name == "relay") given.emplace_back("iterations", 50LL);
      if (name == "gmm-lloyd") given.emplace_back("lloyd_samples", 1000LL);
      std::vector<methods::ParamProblem> problems;
      auto params = methods::resolve_params(*m, given, &problems);
      REQUIRE(problems.empty());
      out.push_back({name + (ret ? " return" : ""), m, std::move(params), direct || name == "relay"});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("limits: every method's plan is ok within the limits or infeasible with a reason",
          "[limits][methods][slow]") {
  const auto cases = method_cases();
  int ok = 0, infeasible = 0;
  for (auto zones : {world::ZoneMode::kNone, world::ZoneMode::kGrid, world::ZoneMode::kVoronoi}) {
    const world::World w = limited_world(zones);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      for (const MethodCase& c : cases) {
        INFO("zones " << static_cast<int>(zones) << ", seed " << seed << ": " << c.label);
        const Plan p = methods::run_method(*c.method, s, c.params);
        INFO("status " << to_string(p.status) << ": " << p.reason);
        CHECK(p.unserved == testing::undelivered(s, p));
        // Every plan, ok or infeasible, validates: what it serves it serves within the limits,
        // and the packages it lists as unserved are untouched.
        for (const auto& v : check::validate_plan(s, p)) FAIL_CHECK(v.kind << ": " << v.message);
        for (const auto& b : limits::find_limit_breaches(s, p)) FAIL_CHECK(b.message);
        if (p.status == PlanStatus::kOk) {
          ++ok;
          CHECK(p.unserved.empty());
          CHECK(p.reason.empty());
          continue;
        }
        ++infeasible;
        CHECK(p.status == PlanStatus::kInfeasible);
        CHECK_FALSE(p.reason.empty());
        if (!c.within) {
          // A relay method's plan was cut before its breaches, which the reason names first.
          SearchClock clock(methods::time_limit_of(*c.method, s, c.params));
          const auto breaches = limits::find_limit_breaches(s, c.method->solve(s, c.params, clock));
          REQUIRE_FALSE(breaches.empty());
          CHECK_THAT(p.reason, Catch::StartsWith(limits::breach_summary(breaches)) &&
                                   Contains("packages unserved"));
        }
      }
    }
  }
  // The sweep sees both outcomes.
  CHECK(ok > 0);
  CHECK(infeasible > 0);
}

TEST_CASE("limits: run_method cuts an ok plan that breaks a limit and marks it infeasible",
          "[limits][methods]") {
  // A method that ignores the range: one robot drives 90 m on a 50 m range.
  Scenario s = hand_scenario(rectangle(100, 20), {0, 10}, {{90, 10}}, {{0, 10}}, 1);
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
                                     }};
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

TEST_CASE("limits: vcst plans as without limits and reports its breaches", "[limits][vcst]") {
  const Scenario limited = world::sample_scenario(limited_world(world::ZoneMode::kGrid), 3);
  Scenario free = limited;
  free.zone_kind = ZoneKind::kNone;
  free.zones.clear();
  free.range.clear();
  free.deadline = kUnlimited;
  for (auto variant : {vcst::Variant::kGeo, vcst::Variant::kRcp}) {
    const Plan a = vcst::plan_vcst(free, variant, {});
    Plan b = vcst::plan_vcst(limited, variant, {});
    CHECK(a.status == PlanStatus::kOk);
    const auto breaches = limits::find_limit_breaches(limited, b);
    REQUIRE_FALSE(breaches.empty());
    CHECK(b.status == PlanStatus::kInfeasible);
    CHECK(b.reason == limits::breach_summary(breaches));
    // The plan itself is the one made without limits.
    b.status = a.status;
    b.reason = a.reason;
    CHECK(io::plan_to_json(a) == io::plan_to_json(b));
  }
}
