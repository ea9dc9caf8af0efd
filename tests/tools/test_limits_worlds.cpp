// The worlds where the operating limits bind (docs/worlds.md): every method either plans within
// the limits or says why it cannot and serves what it can within them, and every plan runs in
// the simulator as predicted.

#include <catch2/catch.hpp>

#include "planner/check/validator.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/scenarios.hpp"
#include "tools/study/pipeline.hpp"

using namespace relayfleet;

namespace {

methods::ParamValues quick_params(const methods::MethodInfo& m) {
  // The route solver's default budget is for quality; a small one keeps the sweep quick.
  ParamList given;
  if (m.name == "cvrp") given = {{"iterations", 200LL}};
  std::vector<methods::ParamProblem> problems;
  auto params = methods::resolve_params(m, given, &problems);
  REQUIRE(problems.empty());
  return params;
}

std::string kinds_of(const sim::SimSummary& s) {
  std::string out;
  for (const auto& [k, n] : s.violation_kinds) out += k + "=" + std::to_string(n) + " ";
  return out;
}

}  // namespace

TEST_CASE("limit worlds: every plan is within its limits or says why it is not",
          "[limits][slow]") {
  sim::SimConfig config;
  config.dt = 0.25;
  const auto files = testing::limit_world_files();
  REQUIRE(files.size() == 4);
  for (const std::string& file : files) {
    const world::World w = io::load_world_file(file);
    const std::string& name = w.name;
    std::map<std::string, std::map<std::string, int>> status;  // method -> status -> count
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(s.has_limits());
      for (const methods::MethodInfo& m : methods::all_methods()) {
        INFO(name << " seed " << seed << " " << m.name);
        const Plan plan = methods::run_method(m, s, quick_params(m));
        ++status[m.name][to_string(plan.status)];
        const auto breaches = limits::find_limit_breaches(s, plan);
        if (plan.status != PlanStatus::kOk) CHECK_FALSE(plan.reason.empty());
        INFO(plan.reason);
        // Every plan, ok or infeasible, breaks no limit, validates, and simulates without any
        // violation, delivering all but what it lists as unserved.
        INFO(limits::breach_summary(breaches));
        REQUIRE(breaches.empty());
        REQUIRE(check::validate_plan(s, plan).empty());
        const sim::SimLog log = sim::simulate(s, plan, config);
        INFO(kinds_of(log.summary));
        CHECK(log.summary.violations == 0);
        CHECK(log.summary.delivered == s.packages() - static_cast<int>(plan.unserved.size()));
        CHECK(log.summary.late == 0);
        CHECK(sim::check_run(plan, log.summary).passed);
      }
    }
    for (const auto& [method, counts] : status) {
      std::string line;
      for (const auto& [st, n] : counts) line += st + " " + std::to_string(n) + "  ";
      WARN(name << " " << method << ": " << line);
    }
  }
}

TEST_CASE("paper worlds in Voronoi zones: vcst-rcp keeps to its cells, cvrp says why it cannot",
          "[limits][slow]") {
  sim::SimConfig config;
  config.dt = 0.25;
  const methods::MethodInfo& rcp = *methods::find_method("vcst-rcp");
  const methods::MethodInfo& cvrp = *methods::find_method("cvrp");
  for (const std::string& file : testing::world_files()) {
    world::World w = io::load_world_file(file);
    w.zones.mode = world::ZoneMode::kVoronoi;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      INFO(w.name << " seed " << seed);
      const Plan plan = methods::run_method(rcp, s, quick_params(rcp));
      CHECK(plan.status == PlanStatus::kOk);
      CHECK(check::validate_plan(s, plan).empty());
      const sim::SimLog log = sim::simulate(s, plan, config);
      INFO(kinds_of(log.summary));
      CHECK(log.summary.violations == 0);
      CHECK(log.summary.delivered == s.packages());
      const Plan direct = methods::run_method(cvrp, s, quick_params(cvrp));
      CHECK(direct.status == PlanStatus::kInfeasible);
      CHECK_FALSE(direct.reason.empty());
      CHECK_FALSE(direct.unserved.empty());
    }
  }
}

TEST_CASE("a scenario no method can serve is recorded as infeasible, not planned",
          "[limits][study]") {
  // Two halves; the east one holds a goal but no robot.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {10, 20}, {{20, 20}, {80, 20}},
                                      {{5, 5}}, 2);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
             {{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {}}};
  REQUIRE(find_scenario_problems(s).empty());
  const study::Trial trial = study::make_trial("hand", 0, s);
  REQUIRE(trial.zone_problems.size() == 1);
  CHECK_THAT(trial.zone_problems[0], Catch::Matchers::Contains("zones[1]"));
  study::MethodRun run{"cvrp", methods::find_method("cvrp"), {}};
  run.params = methods::default_params(*run.method);
  study::PipelineOptions options;
  options.simulate = true;
  const study::PipelineResult r = study::run_pipeline(trial, run, options);
  CHECK(r.plan.status == PlanStatus::kInfeasible);
  CHECK_THAT(r.plan.reason, Catch::Matchers::Contains("zones[1] holds goals 1 but no robot"));
  CHECK(r.plan.unserved == std::vector<int>{0, 1});
  CHECK(r.plan_violations.empty());
  CHECK(r.log.summary.undelivered == 2);
  CHECK(r.passed());
}
