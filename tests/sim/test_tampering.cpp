// The tampered-plan catalog (tests/support/tampering.hpp, docs/simulator.md "Plans that lie"):
// every corruption of a valid plan is reported by the validator and by the simulator under the
// kinds the catalog fixes, and fails its run's check.

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/general_case.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/tampering.hpp"

using namespace relayfleet;
using relayfleet::testing::kind_count;
using relayfleet::testing::TamperNeeds;
using relayfleet::testing::violations_text;

namespace {

/// A valid plan to tamper with.
struct Base {
  std::string label;  // "method on world"
  std::string method;
  Scenario scenario;
  Plan plan;
  TamperNeeds offers = TamperNeeds::kAny;  // the limit the scenario has, or kAny
};

Plan plan_with(const std::string& method, const Scenario& s) {
  const methods::MethodInfo* m = methods::find_method(method);
  REQUIRE(m != nullptr);
  // The route solver's default budget is for quality; a small one keeps the test quick.
  const ParamList given = method == "cvrp"  ? ParamList{{"iterations", 50LL}}
                          : method == "pdp" ? ParamList{{"iterations", 500LL}}
                          : method == "relay" ? ParamList{{"iterations", 50LL}}
                                            : ParamList{};
  std::vector<methods::ParamProblem> problems;
  const auto params = methods::resolve_params(*m, given, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(*m, s, params);
}

Scenario limit_scenario(const std::string& world_name) {
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    if (w.name == world_name) return world::sample_scenario(w, 1);
  }
  FAIL("no limit world " << world_name);
  return {};
}

/// Every method's plan on a small world (vcst-geo, vcst-rcp and gmm-lloyd hand packages over
/// at relays there; relay plans them direct), plans of three methods for the zoned, ranged
/// and deadline worlds (relay hands over at the zones' borders) and a hand plan of a scenario of
/// the general form.
std::vector<Base> make_bases() {
  std::vector<Base> out;
  for (const Scenario& s : testing::sampled_scenarios(1, 1)) {
    if (s.world != "small-dense") continue;
    for (const std::string& m : methods::method_names()) {
      out.push_back({m + " on " + s.world, m, s, plan_with(m, s)});
    }
  }
  struct Limited {
    const char* world;
    TamperNeeds needs;
    std::vector<std::string> methods;  // relay plans slowly in the other two
  };
  const std::vector<Limited> limited = {
      {"zoned-floors", TamperNeeds::kZones, {"vcst-rcp", "hungarian-batched", "relay"}},
      {"tight-battery", TamperNeeds::kRanges, {"vcst-rcp", "hungarian-batched"}},
      {"deadline-rush", TamperNeeds::kDeadline, {"vcst-rcp", "hungarian-batched"}}};
  for (const Limited& l : limited) {
    const Scenario s = limit_scenario(l.world);
    for (const std::string& m : l.methods) {
      out.push_back({m + " on " + l.world, m, s, plan_with(m, s), l.needs});
    }
  }
  // The general form: no method plans it yet, so a plan made by hand.
  const Scenario general = testing::general_scenario();
  out.push_back({"hand plan on general-case", "hand", general, testing::general_plan(general),
                 TamperNeeds::kGeneral});
  return out;
}

const std::vector<Base>& bases() {
  static const std::vector<Base> all = make_bases();
  return all;
}

bool reports(const std::vector<check::Violation>& found, const std::string& kind) {
  return std::any_of(found.begin(), found.end(),
                     [&](const check::Violation& v) { return v.kind == kind; });
}

std::string kinds_text(const std::vector<check::Violation>& found) {
  std::set<std::string> kinds;
  for (const auto& v : found) kinds.insert(v.kind);
  std::string out;
  for (const auto& k : kinds) out += k + " ";
  return out;
}

/// The simulator's settings for the catalog: the default but for a coarser step, which keeps
/// the file quick (services, waits and landings keep exact times at any step).
sim::SimConfig catalog_config() {
  sim::SimConfig c;
  c.dt = 0.25;
  return c;
}

/// A check row's quantity, with the per-robot distance rows taken together.
std::string row_group(const std::string& quantity) {
  const bool per_robot =
      quantity.rfind("robot ", 0) == 0 && quantity.find("distance") != std::string::npos;
  return per_robot ? "robot N distance [m]" : quantity;
}

/// The plan with every travel stated at ten times the speed, every service at 0 s and every
/// wait a tenth of its length, each action starting when the previous one ends.
Plan hurried(const Scenario& s, Plan p) {
  for (Timeline& tl : p.timelines) {
    double t = 0.0;
    for (Action& a : tl.actions) {
      const bool timed = a.kind == ActionKind::kTravel || a.kind == ActionKind::kWait;
      const double d = timed ? (a.t_end - a.t_start) / 10.0 : 0.0;
      a.t_start = t;
      a.t_end = t + d;
      t = a.t_end;
    }
  }
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

bool same_event(const sim::SimEvent& a, const sim::SimEvent& b) {
  return a.t == b.t && a.t_start == b.t_start && a.robot == b.robot && a.kind == b.kind &&
         a.packages == b.packages && a.relay == b.relay && a.pos == b.pos && a.action == b.action;
}

}  // namespace

TEST_CASE("sim: a plan stating 0 s services and 10x the speed runs at the real pace",
          "[sim][tamper]") {
  for (const Base& b : bases()) {
    if (b.offers != TamperNeeds::kAny) continue;
    INFO(b.label);
    const Scenario& s = b.scenario;
    const Plan lie = hurried(s, b.plan);
    const sim::SimLog honest = sim::simulate(s, b.plan, {});
    const sim::SimLog fast = sim::simulate(s, lie, {});
    // Apart from the reports of the lies, the same run: events, poses, distances and times.
    std::vector<sim::SimEvent> events;
    std::copy_if(fast.events.begin(), fast.events.end(), std::back_inserter(events),
                 [](const sim::SimEvent& e) { return e.kind != "violation"; });
    REQUIRE(events.size() == honest.events.size());
    for (std::size_t i = 0; i < events.size(); ++i) CHECK(same_event(events[i], honest.events[i]));
    // The reports add pose samples at their times; every honest sample is there unchanged.
    std::size_t j = 0;
    for (const sim::PoseSample& p : honest.poses) {
      while (j < fast.poses.size() && fast.poses[j].t < p.t) ++j;
      REQUIRE(j < fast.poses.size());
      CHECK(fast.poses[j].t == p.t);
      CHECK(fast.poses[j].pos == p.pos);
      CHECK(fast.poses[j].load == p.load);
    }
    CHECK(fast.summary.makespan == honest.summary.makespan);
    CHECK(fast.summary.fleet_distance == honest.summary.fleet_distance);
    CHECK(fast.summary.delivered == s.packages());
    // Every service and every travel of some length is reported, and nothing else.
    int services = 0;
    int travels = 0;
    int long_travels = 0;
    for (const Timeline& tl : b.plan.timelines) {
      Vec2 at = s.robots[tl.robot];
      for (const Action& a : tl.actions) {
        if (a.kind == ActionKind::kTravel) {
          ++travels;
          if (distance(at, a.to) > 0.1) ++long_travels;
          at = a.to;
        } else if (a.kind != ActionKind::kWait) {
          ++services;
        }
      }
    }
    INFO(violations_text(fast));
    CHECK(kind_count(fast, "short-service") == services);
    CHECK(kind_count(fast, "too-fast") >= long_travels);
    CHECK(kind_count(fast, "too-fast") <= travels);
    CHECK(fast.summary.violations ==
          kind_count(fast, "short-service") + kind_count(fast, "too-fast"));
    // The check: the honest plan passes, the hurried one fails, on its makespan too.
    CHECK(sim::check_run(b.plan, honest.summary).passed);
    const auto report = sim::check_run(lie, fast.summary);
    CHECK_FALSE(report.passed);
    REQUIRE(report.rows[1].quantity == "makespan [s]");
    CHECK_FALSE(report.rows[1].ok);
  }
}

TEST_CASE("tampering: the catalog has at least 15 distinct corruptions", "[sim][tamper]") {
  const auto& all = testing::tamperings();
  CHECK(all.size() >= 15);
  std::set<std::string> names;
  for (const auto& t : all) {
    CHECK(names.insert(t.name).second);
    CHECK_FALSE(t.validator_kind.empty());
    CHECK_FALSE(t.sim_kind.empty());
  }
}

TEST_CASE("tampering: the plans tampered with are valid and run clean", "[sim][tamper]") {
  for (const Base& b : bases()) {
    INFO(b.label);
    CHECK(check::validate_plan(b.scenario, b.plan).empty());
    const sim::SimLog log = sim::simulate(b.scenario, b.plan, catalog_config());
    INFO(violations_text(log));
    CHECK(log.summary.violations == 0);
    const auto report = sim::check_run(b.plan, log.summary);
    INFO(sim::format_check_report(report));
    CHECK(report.passed);  // the makespan too, at its default tolerance
  }
}

TEST_CASE("tampering: every corruption is caught by the validator, the simulator and the check",
          "[sim][tamper]") {
  for (const testing::Tampering& t : testing::tamperings()) {
    DYNAMIC_SECTION(t.name) {
      INFO(t.name << ": " << t.description);
      int applied = 0;
      std::set<std::string> failed;  // check rows out of tolerance, robot rows by their prefix
      std::set<std::string> methods_applied;
      std::set<std::string> validator_kinds;  // every kind reported, for the summary line
      std::set<std::string> sim_kinds;
      for (const Base& b : bases()) {
        // Limit and general-form corruptions go to the plans of their scenarios, the others to
        // every plan of today's special case.
        const bool special = t.needs == TamperNeeds::kAny || t.needs == TamperNeeds::kRelays;
        const bool fits = special ? b.offers != TamperNeeds::kGeneral : b.offers == t.needs;
        if (!fits) continue;
        const std::optional<Plan> tampered = t.apply(b.scenario, b.plan);
        if (!tampered) continue;  // the plan lacks what the corruption changes
        ++applied;
        methods_applied.insert(b.method);
        INFO(b.label);
        const auto found = check::validate_plan(b.scenario, *tampered);
        INFO("validator: " << kinds_text(found));
        for (const auto& v : found) validator_kinds.insert(v.kind);
        CHECK(reports(found, t.validator_kind));
        const sim::SimLog log = sim::simulate(b.scenario, *tampered, catalog_config());
        INFO("simulator: " << violations_text(log));
        for (const auto& [kind, n] : log.summary.violation_kinds) sim_kinds.insert(kind);
        CHECK(kind_count(log, t.sim_kind) >= 1);
        CHECK(log.summary.violation_kinds.count(t.sim_kind) == 1);
        const auto report = sim::check_run(*tampered, log.summary);
        INFO(sim::format_check_report(report));
        CHECK_FALSE(report.passed);
        for (const auto& row : report.rows) {
          if (!row.ok) failed.insert(row_group(row.quantity));
        }
      }
      // Every corruption of the catalog is tried on at least one plan; the relay ones on plans
      // of both methods built around handoffs.
      CHECK(applied >= 1);
      if (t.needs == TamperNeeds::kRelays) {
        CHECK(methods_applied.count("vcst-rcp") == 1);
        CHECK(methods_applied.count("relay") == 1);
      }
      auto join = [](const std::set<std::string>& items) {
        std::string out;
        for (const auto& x : items) out += (out.empty() ? "" : ", ") + x;
        return out;
      };
      WARN(t.name << " on " << applied << " plans | validator: " << join(validator_kinds)
                  << " | simulator: " << join(sim_kinds) << " | check fails on: " << join(failed));
    }
  }
}

TEST_CASE("sim: an unknown package id in a wait is reported and not waited for", "[sim][tamper]") {
  const auto it = std::find_if(bases().begin(), bases().end(),
                               [](const Base& b) { return b.label == "vcst-rcp on small-dense"; });
  REQUIRE(it != bases().end());
  Plan plan = it->plan;
  bool added = false;
  for (Timeline& tl : plan.timelines) {
    for (Action& a : tl.actions) {
      if (a.kind == ActionKind::kWait && !added) {
        a.packages.push_back(it->scenario.packages());
        added = true;
      }
    }
  }
  REQUIRE(added);
  const sim::SimLog log = sim::simulate(it->scenario, plan, catalog_config());
  INFO(violations_text(log));
  CHECK(kind_count(log, "package-id") == 1);
  CHECK(log.summary.violations == 1);  // no deadlock: the wait ends when the real ones are there
  CHECK(log.summary.delivered == it->scenario.packages());
}
