// The operating limits on whole worlds (docs/worlds.md §4, docs/design.md §9). The shipped limit
// worlds (zoned-floors, long-haul, tight-battery, deadline-rush) sample cleanly, round-trip
// through scenario JSON version 2 and show the regimes their comments claim. On them and on a
// yard with zones, ranges and a deadline, every method plans within the limits or is infeasible
// with a reason and serves what it can within them, as the simulator confirms: the baselines plan
// so, and run_method cuts the relay methods' plans to the limits. Run with "[figures]" to print
// the direct-reach figures docs/worlds.md quotes.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/limits/certificate.hpp"
#include "planner/limits/zones.hpp"
#include "planner/methods/registry.hpp"
#include "planner/vcst/vcst.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::limits {
namespace {

using Catch::Contains;
using testing::hand_scenario;
using testing::rectangle;

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 20;
// m: tight-battery's robots this close to the depot are its bay.
constexpr double kBayRadius = 60.0;

std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The robots within kBayRadius of the depot.
std::vector<int> bay_robots(const Scenario& s) {
  std::vector<int> bay;
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (dist(s.robots[m], s.depot) <= kBayRadius) bay.push_back(m);
  }
  return bay;
}

// The scenario with only the robots farther than kBayRadius from the depot.
Scenario without_bay(const Scenario& s) {
  Scenario far = s;
  far.robots.clear();
  far.range.clear();
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (dist(s.robots[m], s.depot) <= kBayRadius) continue;
    far.robots.push_back(s.robots[m]);
    if (!s.range.empty()) far.range.push_back(s.range[m]);
  }
  return far;
}

struct Figures {
  double mean = 0.0, lo = kUnlimited, hi = -kUnlimited;  // a share over the seeds
  void add(double share, int n) {
    mean += share / n;
    lo = std::min(lo, share);
    hi = std::max(hi, share);
  }
};

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
  return buf;
}

// A 200 m x 100 m yard with the depot in the middle, 6 robots and 30 goals anywhere; ranges of
// 250-600 m and a 500 s deadline; zones: none, a west and an east half (the depot on their shared
// edge, so both halves' robots pick up there), or each robot's Voronoi cell.
world::World limited_world(world::ZoneMode zones) {
  world::World w;
  w.name = "yard";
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

// The method's parameters with small search budgets: the sweeps check structure, not quality.
methods::ParamValues quick_params(const methods::MethodInfo& m, ParamList given = {}) {
  if (m.name == "cvrp") given.emplace_back("iterations", 200LL);
  if (m.name == "relay") given.emplace_back("iterations", 50LL);
  if (m.name == "pdp") given.emplace_back("iterations", 200LL);
  if (m.name == "gmm-lloyd") given.emplace_back("lloyd_samples", 1000LL);
  std::vector<methods::ParamProblem> problems;
  auto params = methods::resolve_params(m, given, &problems);
  REQUIRE(problems.empty());
  return params;
}

struct MethodCase {
  std::string label;
  const methods::MethodInfo* method;
  methods::ParamValues params;
  bool within;  // plans within the limits (a direct baseline, relay or pdp); else it reports breaches
};

// Every method; the direct baselines also with `return`.
std::vector<MethodCase> method_cases() {
  std::vector<MethodCase> out;
  for (const std::string& name : methods::method_names()) {
    const methods::MethodInfo* m = methods::find_method(name);
    const bool direct = name == "hungarian" || name == "hungarian-batched" || name == "cvrp";
    for (bool ret : {false, true}) {
      if (ret && !direct) continue;
      ParamList given;
      if (direct) given.emplace_back("return", ret);
      out.push_back(
          {name + (ret ? " return" : ""), m, quick_params(*m, given),
                     direct || name == "relay" || name == "pdp"});
    }
  }
  return out;
}

std::string kinds_of(const sim::SimSummary& s) {
  std::string out;
  for (const auto& [k, n] : s.violation_kinds) out += k + "=" + std::to_string(n) + " ";
  return out;
}

sim::SimConfig quick_sim() {
  sim::SimConfig config;
  config.dt = 0.25;
  return config;
}

// The method's plan on a scenario with limits: ok within them, or infeasible with a reason;
// either way it validates, breaks no limit, lists as unserved exactly what it does not deliver,
// and simulates without a violation or a late delivery. Returns the plan's status.
PlanStatus check_within_limits(const Scenario& s, const MethodCase& c) {
  const Plan p = methods::run_method(*c.method, s, c.params);
  INFO("status " << to_string(p.status) << ": " << p.reason);
  CHECK(p.unserved == testing::undelivered(s, p));
  for (const auto& v : check::validate_plan(s, p)) FAIL_CHECK(v.kind << ": " << v.message);
  for (const auto& b : find_limit_breaches(s, p)) FAIL_CHECK(b.message);
  if (p.status == PlanStatus::kOk) {
    CHECK(p.unserved.empty());
    CHECK(p.reason.empty());
    CHECK(p.reason_kind == ReasonKind::kNone);
  } else {
    CHECK(p.status == PlanStatus::kInfeasible);
    CHECK_FALSE(p.reason.empty());
    CHECK(p.reason_kind != ReasonKind::kNone);  // every reason says what it is about
    if (!c.within) {
      // A relay method's plan was cut before its breaches, which the reason names first.
      SearchClock clock(methods::time_limit_of(*c.method, s, c.params));
      const auto breaches = find_limit_breaches(s, c.method->solve(s, c.params, clock));
      REQUIRE_FALSE(breaches.empty());
      CHECK_THAT(p.reason,
                 Catch::StartsWith(breach_summary(breaches)) && Contains("packages unserved"));
    }
  }
  const sim::SimLog log = sim::simulate(s, p, quick_sim());
  INFO(kinds_of(log.summary));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.delivered == s.packages() - static_cast<int>(p.unserved.size()));
  CHECK(log.summary.late == 0);
  CHECK(sim::check_run(p, log.summary).passed);
  return p.status;
}

}  // namespace

TEST_CASE("limit worlds: four ship, each with its limit", "[limits][world]") {
  std::map<std::string, world::World> worlds;
  for (const std::string& file : testing::limit_world_files())
    worlds[stem(file)] = io::load_world_file(file);
  REQUIRE(worlds.size() == 4);
  CHECK(worlds.at("zoned-floors").zones.mode == world::ZoneMode::kPolygons);
  CHECK(worlds.at("zoned-floors").zones.polygons.size() == 5);
  CHECK(worlds.at("long-haul").range.min == worlds.at("long-haul").range.max);
  CHECK(worlds.at("tight-battery").range.min < worlds.at("tight-battery").range.max);
  CHECK(worlds.at("deadline-rush").deadline < kUnlimited);
}

TEST_CASE("limit worlds: seeds 1-20 sample cleanly and round-trip through scenario JSON 2",
          "[limits][world][sampler]") {
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(find_scenario_problems(s).empty());
      REQUIRE(s.has_limits());
      REQUIRE(zone_infeasibility(s).empty());  // every world is servable with handoffs
      if (s.has_zones()) {
        for (const Zone& z : s.zones) {
          CHECK(z.robots.size() >= 2);  // zoned-floors: 2-4 robots per zone
          CHECK(z.robots.size() <= 4);
        }
      }
      const std::string text = io::scenario_to_json(s);
      REQUIRE_THAT(text, Catch::Contains("\"version\": 2"));
      const Scenario back = io::scenario_from_doc(io::parse_json(text, "s.json"));
      CHECK(back.zones.size() == s.zones.size());
      for (std::size_t z = 0; z < s.zones.size(); ++z) {
        CHECK(back.zones[z].polygon == s.zones[z].polygon);
        CHECK(back.zones[z].robots == s.zones[z].robots);
      }
      CHECK(back.range == s.range);
      CHECK(back.deadline == s.deadline);
      CHECK(back.goals == s.goals);
      CHECK(back.robots == s.robots);
      CHECK(io::scenario_to_json(back) == text);
    }
  }
}

TEST_CASE("limit worlds: direct-reach figures over seeds 1-20", "[limits][world][figures]") {
  const int n = static_cast<int>(kLastSeed - kFirstSeed + 1);
  std::map<std::string, Figures> figures;
  Figures bay, far_reach;
  std::map<std::string, Figures> budget;  // the fleet's range budget share, worlds with ranges
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    Figures& f = figures[stem(file)];
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      const LimitCertificate c = certify_limits(s);
      f.add(c.handoff_share(), n);
      if (c.has_range) budget[stem(file)].add(c.range_budget.share(), n);
      if (w.name == "tight-battery") {
        bay.add(range_budget(s, bay_robots(s)).share(), n);
        far_reach.add(certify_limits(without_bay(s)).handoff_share(), n);
      }
    }
  }
  std::cout << "direct-reach share of packages needing a handoff, seeds " << kFirstSeed << "-"
            << kLastSeed << " (mean, min, max):\n";
  for (const auto& [name, f] : figures) {
    std::cout << "  " << name << ": " << percent(f.mean) << ", " << percent(f.lo) << ", "
              << percent(f.hi) << "\n";
  }
  std::cout
      << "range budget share of the fleet (carriable / needed; below 100 % no plan exists):\n";
  for (const auto& [name, f] : budget) {
    std::cout << "  " << name << ": " << percent(f.mean) << ", " << percent(f.lo) << ", "
              << percent(f.hi) << "\n";
  }
  std::cout << "  tight-battery, the robots at the depot's bay alone: " << percent(bay.mean) << ", "
            << percent(bay.lo) << ", " << percent(bay.hi) << "\n"
            << "  tight-battery: share needing a handoff with the far robots alone: "
            << percent(far_reach.mean) << ", " << percent(far_reach.lo) << ", "
            << percent(far_reach.hi) << "\n";

  // The claims of the worlds' header comments and docs/worlds.md.
  CHECK(figures.at("zoned-floors").lo > 0.8);
  CHECK(figures.at("long-haul").lo >= 0.30);
  CHECK(figures.at("tight-battery").hi == 0.0);
  CHECK(bay.hi < 0.5);
  for (const auto& [name, f] : budget) CHECK(f.lo > 1.2);  // no world is infeasible by its ranges
  CHECK(figures.at("deadline-rush").hi == 0.0);
}

TEST_CASE("limits: on a yard with limits every method's plan is within them or says why",
          "[limits][methods][slow]") {
  const auto cases = method_cases();
  int ok = 0, infeasible = 0;
  for (auto zones : {world::ZoneMode::kNone, world::ZoneMode::kGrid, world::ZoneMode::kVoronoi}) {
    const world::World w = limited_world(zones);
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      for (const MethodCase& c : cases) {
        INFO("zones " << static_cast<int>(zones) << ", seed " << seed << ": " << c.label);
        if (check_within_limits(s, c) == PlanStatus::kOk) {
          ++ok;
        } else {
          ++infeasible;
        }
      }
    }
  }
  // The sweep sees both outcomes.
  CHECK(ok > 0);
  CHECK(infeasible > 0);
}

TEST_CASE("limit worlds: every method's plan is within the limits or says why",
          "[limits][methods][slow]") {
  const auto cases = method_cases();
  const auto files = testing::limit_world_files();
  REQUIRE(files.size() == 4);
  for (const std::string& file : files) {
    const world::World w = io::load_world_file(file);
    std::map<std::string, std::map<std::string, int>> status;  // method -> status -> count
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(s.has_limits());
      for (const MethodCase& c : cases) {
        INFO(w.name << " seed " << seed << ": " << c.label);
        ++status[c.label][to_string(check_within_limits(s, c))];
      }
    }
    for (const auto& [label, counts] : status) {
      std::string line;
      for (const auto& [st, n] : counts) line += st + " " + std::to_string(n) + "  ";
      WARN(w.name << " " << label << ": " << line);
    }
  }
}

TEST_CASE("paper worlds in Voronoi zones: vcst-rcp keeps to its cells, cvrp says why it cannot",
          "[limits][slow]") {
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
      const sim::SimLog log = sim::simulate(s, plan, quick_sim());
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
    const auto breaches = find_limit_breaches(limited, b);
    REQUIRE_FALSE(breaches.empty());
    CHECK(b.status == PlanStatus::kInfeasible);
    CHECK(b.reason == breach_summary(breaches));
    CHECK(b.reason_kind == breach_reason_kind(breaches));
    // The plan itself is the one made without limits.
    b.status = a.status;
    b.reason = a.reason;
    b.reason_kind = a.reason_kind;
    CHECK(io::plan_to_json(a) == io::plan_to_json(b));
  }
}

TEST_CASE("a scenario no method can serve is recorded as infeasible, not planned",
          "[limits][study]") {
  // Two halves; the east one holds a goal but no robot.
  Scenario s = hand_scenario(rectangle(100, 40), {10, 20}, {{20, 20}, {80, 20}}, {{5, 5}}, 2);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
             {{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {}}};
  REQUIRE(find_scenario_problems(s).empty());
  const study::Trial trial = study::make_trial("hand", 0, s);
  REQUIRE(trial.zone_problems.size() == 1);
  CHECK_THAT(trial.zone_problems[0], Contains("zones[1]"));
  study::MethodRun run{"cvrp", methods::find_method("cvrp"), {}};
  run.params = methods::default_params(*run.method);
  study::PipelineOptions options;
  options.simulate = true;
  const study::PipelineResult r = study::run_pipeline(trial, run, options);
  CHECK(r.plan.status == PlanStatus::kInfeasible);
  CHECK_THAT(r.plan.reason, Contains("zones[1] holds goals 1 but no robot"));
  CHECK(r.plan.reason_kind == ReasonKind::kZone);
  CHECK(r.plan.unserved == std::vector<int>{0, 1});
  CHECK(r.plan_violations.empty());
  CHECK(r.log.summary.undelivered == 2);
  CHECK(r.passed());
}

}  // namespace relayfleet::limits
