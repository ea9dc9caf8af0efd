// Coincident points are legal (docs/design.md §1): two packages may go to one point, as two
// deliveries of a PDPT instance do. Every method plans such a scenario, and its plan validates
// and simulates without a violation: nothing tells packages apart by their goals.

#include <catch2/catch.hpp>
#include <set>

#include "planner/check/validator.hpp"
#include "planner/methods/registry.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

TEST_CASE("every method plans two packages for one goal, validated and simulated clean",
          "[methods][general]") {
  // Goals 0 and 3 coincide, and so do goals 1, 4 and 5; one goal sits on the depot's column.
  const Scenario s =
      testing::hand_scenario(testing::rectangle(40, 30), {20, 15},
                             {{5, 5}, {35, 25}, {20, 28}, {5, 5}, {35, 25}, {35, 25}, {8, 22}},
                             {{0, 0}, {40, 30}, {40, 0}}, 2);
  REQUIRE(find_scenario_problems(s).empty());
  for (const auto& method : methods::all_methods()) {
    INFO(method.name);
    ParamList given;
    for (const auto& spec : method.params) {
      // Small budgets keep the sweep quick and deterministic.
      if (spec.name == "iterations") given.push_back({"iterations", 30LL});
      if (spec.name == "lloyd_samples") given.push_back({"lloyd_samples", 500LL});
    }
    std::vector<methods::ParamProblem> problems;
    const auto params = methods::resolve_params(method, given, &problems);
    REQUIRE(problems.empty());
    const Plan plan = methods::run_method(method, s, params);
    CHECK(plan.status == PlanStatus::kOk);
    CHECK(plan.unserved.empty());
    const auto found = check::validate_plan(s, plan);
    for (const auto& v : found) UNSCOPED_INFO(v.kind << ": " << v.message);
    CHECK(found.empty());
    const sim::SimLog log = sim::simulate(s, plan, {});
    INFO(testing::violations_text(log));
    CHECK(log.summary.violations == 0);
    CHECK(log.summary.delivered == s.packages());
  }
}
