// Methods refuse the features of the general form they do not plan (docs/design.md §1) with a
// plan of status unsupported, and keep today's plans where the general keys change nothing.

#include <catch2/catch.hpp>

#include <algorithm>

#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/methods/registry.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

Scenario base() {
  return testing::hand_scenario(testing::rectangle(20, 20), {10, 10}, {{2, 2}, {18, 3}, {4, 17}},
                                {{0, 0}, {20, 20}}, 2);
}

// One scenario per feature, with the text its first use is named by.
std::vector<std::pair<Scenario, std::string>> feature_cases() {
  std::vector<std::pair<Scenario, std::string>> cases;
  Scenario s = base();
  s.origins = {{10, 10}, {10, 10}, {12, 10}};
  cases.push_back({s, "needs one origin for every package: package 2 starts at (12, 10)"});
  s = base();
  s.has_depot = false;
  s.origins = {{10, 10}, {10, 10}, {10, 10}};
  cases.push_back({s,
                   "needs one origin for every package: package 0 starts at (10, 10) (and 1 "
                   "more: no depot)"});
  s = base();
  s.sizes = {1, 2, 1};
  cases.push_back({s, "needs every package of size 1: package 1 has size 2"});
  s = base();
  s.ends = {std::nullopt, Vec2{20, 0}};
  cases.push_back({s, "needs robots that may stop anywhere: robot 1 must end at (20, 0)"});
  s = base();
  s.capacities = {2, 3};
  cases.push_back({s, "needs one capacity for every robot: robot 1 carries 3"});
  s = base();
  s.speeds = {1.5, 1.0};
  cases.push_back({s, "needs one speed for every robot: robot 1 drives at 1 m/s"});
  s = base();
  s.transfer_points = {{10, 0}};
  cases.push_back(
      {s, "needs handoffs allowed anywhere: handoffs are limited to 1 transfer points"});
  return cases;
}

}  // namespace

TEST_CASE("every method refuses every feature of the general form it does not plan",
          "[methods][general]") {
  for (const auto& [s, text] : feature_cases()) {
    REQUIRE(find_scenario_problems(s).empty());
    for (const auto& method : methods::all_methods()) {
      INFO(method.name << ": " << text);
      // A method that plans the case's feature is tested with its own method.
      const auto& planned = method.features;
      if (std::find(planned.begin(), planned.end(), find_features(s).front().feature) !=
          planned.end()) {
        continue;
      }
      const Plan plan = methods::run_method(method, s, methods::default_params(method));
      if (methods::unsupported_reason(method, s).empty()) {
        // It plans every feature the scenario uses (tests/planner/baselines/
        // test_general_baselines.cpp checks how).
        CHECK(plan.status != PlanStatus::kUnsupported);
        continue;
      }
      CHECK(plan.status == PlanStatus::kUnsupported);
      CHECK_THAT(plan.reason, StartsWith(method.name + " "));
      CHECK_THAT(plan.reason, Contains(text));
      CHECK(methods::unsupported_reason(method, s) == plan.reason);
      CHECK(plan.reason_kind == ReasonKind::kNone);
      CHECK(plan.unserved == std::vector<int>{0, 1, 2});
      REQUIRE(plan.timelines.size() == 2);
      CHECK(plan.timelines[1].robot == 1);
      CHECK(plan.timelines[1].actions.empty());
      CHECK(plan.method == method.name);
      // The plan file keeps the status and the reason.
      const std::string text_json = io::plan_to_json(plan);
      const Plan back = io::plan_from_doc(io::parse_json(text_json, "p.json"));
      CHECK(back.status == PlanStatus::kUnsupported);
      CHECK(back.reason == plan.reason);
      CHECK(io::plan_to_json(back) == text_json);
    }
  }
}

TEST_CASE("general keys equal to today's values plan as before", "[methods][general]") {
  const Scenario plain = base();
  Scenario same = plain;
  same.origins = {plain.depot, plain.depot, plain.depot};
  same.sizes = {1, 1, 1};
  same.ends = {std::nullopt, std::nullopt};
  same.capacities = {2, 2};
  same.speeds = {1.5, 1.5};
  for (const auto& method : methods::all_methods()) {
    INFO(method.name);
    CHECK(methods::unsupported_reason(method, same).empty());
    ParamList given;
    if (methods::find_param(method, "iterations") != nullptr)
      given.emplace_back("iterations", 200LL);
    std::vector<methods::ParamProblem> problems;
    const auto params = methods::resolve_params(method, given, &problems);
    REQUIRE(problems.empty());
    Plan a = methods::run_method(method, plain, params);
    Plan b = methods::run_method(method, same, params);
    CHECK(a.status == PlanStatus::kOk);
    a.planner_seconds = b.planner_seconds = 0.0;
    CHECK(io::plan_to_json(a) == io::plan_to_json(b));
  }
}

TEST_CASE("plan JSON refuses an unknown status and names the known ones", "[io][json][general]") {
  const Plan plan =
      methods::run_method(*methods::find_method("hungarian"), base(),
                          methods::default_params(*methods::find_method("hungarian")));
  std::string text = io::plan_to_json(plan);
  const auto at = text.find("\"ok\"");
  REQUIRE(at != std::string::npos);
  text.replace(at, 4, "\"refused\"");
  try {
    io::plan_from_doc(io::parse_json(text, "p.json"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("'status'"));
    CHECK_THAT(e.what(), Contains("unsupported"));
  }
}

TEST_CASE("each method lists the features of the general form it plans", "[methods][general]") {
  const std::vector<Feature> all = {Feature::kOrigins,       Feature::kNoDepot,
                                    Feature::kSizes,         Feature::kEnds,
                                    Feature::kRobotCapacity, Feature::kRobotSpeed,
                                    Feature::kTransferPoints};
  for (const auto& method : methods::all_methods()) {
    INFO(method.name);
    if (method.name == "hungarian" || method.name == "hungarian-batched" ||
        method.name == "cvrp" || method.name == "pdp" || method.name == "relay") {
      CHECK(method.features == all);
    } else {
      CHECK(method.features.empty());
    }
  }
}
