#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>

#include "planner/check/validator.hpp"
#include "planner/io/pdpt.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/methods/registry.hpp"
#include "tests/support/general_checks.hpp"
#include "tests/support/pdp_oracle.hpp"
#include "tests/support/pdpt_data.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A general scenario in a 100 m square: origins and goals anywhere, no depot, sizes 1-2, a mixed
// fleet (capacities 2-4, speeds 1-2 m/s), every other robot with an end.
Scenario general_scenario(int packages, int robots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto point = [&rng] { return Vec2{100.0 * unit(rng), 100.0 * unit(rng)}; };
  Scenario s;
  s.workspace = testing::rectangle(100, 100);
  s.has_depot = false;
  s.service_time = 1.0;
  for (int k = 0; k < packages; ++k) {
    s.origins.push_back(point());
    s.goals.push_back(point());
    s.sizes.push_back(1 + static_cast<int>(rng() % 2));
  }
  for (int m = 0; m < robots; ++m) {
    s.robots.push_back(point());
    s.capacities.push_back(2 + static_cast<int>(rng() % 3));
    s.speeds.push_back(1.0 + unit(rng));
    s.ends.push_back(m % 2 == 0 ? std::optional<Vec2>(point()) : std::nullopt);
  }
  s.capacity = 2;
  return s;
}

Plan plan_pdp(const Scenario& s, long long iterations, long long seed = 1) {
  const methods::MethodInfo& pdp = *methods::find_method("pdp");
  std::vector<methods::ParamProblem> problems;
  const auto params =
      methods::resolve_params(pdp, {{"iterations", iterations}, {"seed", seed}}, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(pdp, s, params);
}

void require_rules_kept(const Scenario& s, const Plan& p) {
  const auto breaches = testing::general_form_problems(s, p);
  for (const auto& b : breaches) UNSCOPED_INFO(b);
  REQUIRE(breaches.empty());
}

}  // namespace

TEST_CASE("pdp finds the exact optimum of tiny general scenarios", "[pdp]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int packages = 2 + static_cast<int>(seed % 3);
    const Scenario s = general_scenario(packages, 2, seed);
    REQUIRE(find_scenario_problems(s).empty());
    INFO("seed " << seed << ", " << packages << " packages");
    const Plan p = plan_pdp(s, 400);
    REQUIRE(p.status == PlanStatus::kOk);
    require_rules_kept(s, p);
    CHECK(p.predicted.fleet_distance ==
          Approx(testing::exact_no_transfer_optimum(s).distance).epsilon(1e-9).margin(1e-6));
  }
}

TEST_CASE("pdp keeps precedence, sizes, speeds and ends on larger general scenarios", "[pdp]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = general_scenario(40, 5, seed);
    const Plan p = plan_pdp(s, 300);
    INFO("seed " << seed);
    REQUIRE(p.status == PlanStatus::kOk);
    REQUIRE(p.unserved.empty());
    require_rules_kept(s, p);
  }
}

TEST_CASE("pdp is deterministic for a seed and an iteration budget", "[pdp]") {
  const Scenario s = general_scenario(30, 4, 7);
  // The wall-clock time is the one field that differs between two runs.
  const auto bytes = [&s](long long seed) {
    Plan p = plan_pdp(s, 200, seed);
    p.planner_seconds = 0.0;
    return io::plan_to_json(p);
  };
  const std::string a = bytes(5);
  CHECK(bytes(5) == a);
  CHECK(bytes(6) != a);
}

TEST_CASE("pdp leaves out a package beyond every robot's range, with the reason", "[pdp]") {
  Scenario s = general_scenario(4, 2, 3);
  s.origins[2] = {0, 0};
  s.goals[2] = {100, 100};
  s.range = {120.0, 130.0};
  // Every other package is near robot 0 and robot 1 so that the ranges allow them.
  for (int k : {0, 1, 3}) {
    s.origins[k] = s.robots[k % 2];
    s.goals[k] = s.robots[k % 2] + Vec2{1.0 + k, 0.0};
    if (s.end_of(k % 2)) s.ends[k % 2] = s.robots[k % 2];
  }
  for (const auto& problem : find_scenario_problems(s))
    UNSCOPED_INFO(problem.key << ": " << problem.message);
  REQUIRE(find_scenario_problems(s).empty());
  const Plan p = plan_pdp(s, 100);
  CHECK(p.status == PlanStatus::kInfeasible);
  CHECK(p.unserved == std::vector<int>{2});
  CHECK(p.reason_kind == ReasonKind::kRange);
  CHECK(p.reason.find("package 2") != std::string::npos);
  require_rules_kept(s, p);
}

TEST_CASE("pdp keeps the deadline and the zones", "[pdp]") {
  Scenario s = general_scenario(20, 4, 11);
  s.deadline = 150.0;
  const Plan p = plan_pdp(s, 200);
  require_rules_kept(s, p);
  // Two zones, the left and right halves, two robots each.
  Scenario z = general_scenario(20, 4, 12);
  z.robots = {{20, 50}, {30, 50}, {70, 50}, {80, 50}};
  z.ends = {};
  z.zone_kind = ZoneKind::kPolygons;
  z.zones = {{{{0, 0}, {50, 0}, {50, 100}, {0, 100}}, {0, 1}},
             {{{50, 0}, {100, 0}, {100, 100}, {50, 100}}, {2, 3}}};
  REQUIRE(find_scenario_problems(z).empty());
  const Plan q = plan_pdp(z, 200);
  require_rules_kept(z, q);
  for (int m = 0; m < 4; ++m) {
    for (const Action& a : q.timelines[m].actions) CHECK((a.to.x <= 50.0) == (m < 2));
  }
  // Packages crossing from one half to the other are left out as zone problems.
  CHECK(q.status == PlanStatus::kInfeasible);
  CHECK(q.reason_kind == ReasonKind::kZone);
}

TEST_CASE("pdp plans a one-depot world close to cvrp and validates", "[pdp]") {
  const Scenario s = testing::sampled_scenarios(1).front();
  const Plan p = plan_pdp(s, 1500);
  const auto violations = check::validate_plan(s, p);
  for (const auto& v : violations) UNSCOPED_INFO(v.kind << ": " << v.message);
  REQUIRE(violations.empty());
  const methods::MethodInfo& cvrp = *methods::find_method("cvrp");
  std::vector<methods::ParamProblem> problems;
  const Plan c = methods::run_method(
      cvrp, s, methods::resolve_params(cvrp, {{"iterations", 500LL}}, &problems));
  INFO(s.world << ": pdp " << p.predicted.fleet_distance << " m, cvrp "
               << c.predicted.fleet_distance);
  CHECK(p.predicted.fleet_distance <= 1.03 * c.predicted.fleet_distance);
}

TEST_CASE("pdp equals the exact no-transfer optimum of every 5- and 7-request PDPT instance",
          "[pdp][pdpt]") {
  // The oracle (tests/support/pdp_oracle) decides the optimum; pdp searches at a fixed budget.
  const std::map<std::string, double> optima = testing::pdpt_no_transfer_optima();
  REQUIRE(optima.size() == 42);
  for (const auto& [name, published] : optima) {
    INFO(name);
    const io::PdptInstance inst =
        io::read_pdpt_instance(testing::pdpt_dir() + "/instances/" + name);
    const testing::PdpOptimum optimum = testing::exact_no_transfer_optimum(inst.scenario);
    REQUIRE(optimum.feasible);
    const Plan p = plan_pdp(inst.scenario, 5000);
    REQUIRE(p.status == PlanStatus::kOk);
    require_rules_kept(inst.scenario, p);
    CHECK(std::abs(p.predicted.fleet_distance - optimum.distance) <= 1e-6);
  }
}
