// Zoned plans with solid robots (docs/simulator.md "Solid robots in zones", docs/relay.md
// "Handoff points"): relay's plans on every zoned world (the limit worlds with zones and the
// paper worlds in Voronoi zones), seeds 1-3, simulated with collisions, keep every robot in its
// zone and deliver what they plan; vcst-rcp's on the paper worlds in Voronoi zones keep their
// zones too.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

struct ZonedCase {
  Scenario scenario;
  bool voronoi = false;  // a paper world given Voronoi zones
};

// Every zoned world at seeds 1-3.
std::vector<ZonedCase> zoned_cases() {
  std::vector<ZonedCase> out;
  for (const bool voronoi : {false, true}) {
    for (const std::string& file :
         voronoi ? testing::world_files() : testing::limit_world_files()) {
      world::World w = io::load_world_file(file);
      if (voronoi) w.zones.mode = world::ZoneMode::kVoronoi;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        Scenario s = world::sample_scenario(w, seed);
        if (s.has_zones()) out.push_back({std::move(s), voronoi});
      }
    }
  }
  return out;
}

// The method at its defaults but for the route solver's budget: 100 iterations without
// improvement, as configs/relays.yaml runs relay.
Plan plan_with(const char* name, const Scenario& s) {
  const methods::MethodInfo& m = *methods::find_method(name);
  ParamList given;
  if (methods::find_param(m, "iterations")) given.emplace_back("iterations", ParamValue(100LL));
  std::vector<methods::ParamProblem> problems;
  const auto params = methods::resolve_params(m, given, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(m, s, params);
}

}  // namespace

TEST_CASE("solid robots: zoned plans keep every robot in its zone, relay's deliver as planned",
          "[sim][limits][stand-off][slow]") {
  const std::vector<ZonedCase> cases = zoned_cases();
  REQUIRE(cases.size() == 3 * (1 + testing::world_files().size()));  // zoned-floors + 7 paper
  // The default settings, with solid robots.
  sim::SimConfig config;
  config.collisions = true;
  int handoffs = 0;
  for (const ZonedCase& c : cases) {
    for (const char* method : {"relay", "vcst-rcp"}) {
      // vcst-rcp keeps to Voronoi cells only.
      if (std::string(method) == "vcst-rcp" && !c.voronoi) continue;
      const Scenario& s = c.scenario;
      INFO(s.world << (c.voronoi ? " (voronoi)" : "") << " seed " << s.seed << ": " << method);
      const Plan plan = plan_with(method, s);
      REQUIRE(plan.status == PlanStatus::kOk);
      REQUIRE(plan.unserved.empty());
      handoffs += plan.predicted.handoffs;
      const sim::SimLog log = sim::simulate(s, plan, config);
      INFO(testing::violations_text(log));
      CHECK(testing::kind_count(log, "zone") == 0);
      // A relay pickup has no wait where the plan predicts its package there already; solid
      // robots' detours can upset that prediction (absent-package), which is no matter of
      // zones. vcst-rcp's plans meet it on medium-high-capacity seed 2 and large-warehouse
      // seed 3 (the latter without stand points too); relay's here must deliver everything.
      if (std::string(method) != "relay") continue;
      CHECK(log.summary.violations == 0);
      CHECK(log.summary.delivered == s.packages());
    }
  }
  CHECK(handoffs > 0);  // the sweep does hand packages over on zone edges
}
