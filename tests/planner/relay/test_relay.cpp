// The relay method (planner/relay/relay.hpp, docs/relay.md): its guarantees against cvrp and
// vcst-rcp, its plans under zones, determinism, and the power cells of its virtual zones.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"
#include "planner/methods/registry.hpp"
#include "planner/relay/relay.hpp"
#include "planner/relay/virtual_zones.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

std::string text(const std::vector<check::Violation>& v) {
  std::string out;
  for (const auto& x : v) out += x.kind + ": " + x.message + "\n";
  return out;
}

bool feasible(const Scenario& s, const Plan& p) {
  return p.status == PlanStatus::kOk && p.unserved.empty() &&
         limits::find_limit_breaches(s, p).empty();
}

Plan run(const char* method, const Scenario& s, long long iterations) {
  const methods::MethodInfo& m = *methods::find_method(method);
  ParamList given;
  if (methods::find_param(m, "iterations")) given.emplace_back("iterations", ParamValue(iterations));
  std::vector<methods::ParamProblem> problems;
  const auto params = methods::resolve_params(m, given, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(m, s, params);
}

// Relay against cvrp, pdp, hungarian-batched and vcst-rcp at the same seed and the matching
// budget (pdp's iterations are relay::kPdpIterationsPer times relay's, as relay runs its pdp
// candidate): feasible whenever one of them is, never longer than the shortest feasible one,
// sound, and never below the lower bound.
void check_guarantees(const Scenario& s, long long iterations) {
  const Plan cvrp = run("cvrp", s, iterations);
  const Plan rcp = run("vcst-rcp", s, iterations);
  const Plan pdp = run("pdp", s, relay::kPdpIterationsPer * iterations);
  const Plan batched = run("hungarian-batched", s, iterations);
  const Plan relay = run("relay", s, iterations);
  INFO(s.world << " seed " << s.seed << ": relay " << to_string(relay.status) << " "
               << relay.reason);
  const auto v = check::validate_plan(s, relay);
  INFO(text(v));
  CHECK(v.empty());
  CHECK(limits::find_limit_breaches(s, relay).empty());
  const double lb = bounds::compute_lower_bounds(s).lower_bound;
  double best = kUnlimited;
  for (const Plan* p : {&cvrp, &rcp, &pdp, &batched}) {
    INFO(p->method << " " << p->predicted.fleet_distance << " m, relay "
                   << relay.predicted.fleet_distance << " m");
    if (feasible(s, *p)) best = std::min(best, p->predicted.fleet_distance);
    if (feasible(s, *p)) CHECK(relay.predicted.fleet_distance <= p->predicted.fleet_distance * (1.0 + 1e-12));
  }
  if (best < kUnlimited) {
    REQUIRE(feasible(s, relay));
    CHECK(relay.predicted.fleet_distance <= best * (1.0 + 1e-12));
  }
  if (feasible(s, relay)) CHECK(relay.predicted.fleet_distance >= lb * (1.0 - 1e-9));
}

Scenario sample(const std::string& file, std::uint64_t seed, bool voronoi) {
  world::World w = io::load_world_file(file);
  if (voronoi) w.zones.mode = world::ZoneMode::kVoronoi;
  return world::sample_scenario(w, seed);
}

double area(const std::vector<Vec2>& polygon) {
  return std::abs(geometry::signed_area2(polygon)) / 2.0;
}

}  // namespace

TEST_CASE("relay: never worse than cvrp or vcst-rcp, sound, above the bound (limit worlds)",
          "[relay]") {
  for (const std::string& file : testing::limit_world_files()) {
    check_guarantees(sample(file, 1, false), 20);
  }
}

TEST_CASE("relay: never worse than cvrp or vcst-rcp on the paper worlds, with and without zones",
          "[relay]") {
  for (const std::string& file : testing::world_files()) {
    const std::string name = file.substr(file.find_last_of('/') + 1);
    if (name.rfind("small", 0) != 0 && name.rfind("medium-balanced", 0) != 0) continue;
    check_guarantees(sample(file, 2, false), 20);
    check_guarantees(sample(file, 2, true), 20);
  }
}

TEST_CASE("relay: the guarantees on more seeds of every world", "[relay][slow]") {
  for (std::uint64_t seed = 3; seed <= 5; ++seed) {
    for (const std::string& file : testing::limit_world_files()) check_guarantees(sample(file, seed, false), 50);
    for (const std::string& file : testing::world_files()) {
      check_guarantees(sample(file, seed, false), 50);
      check_guarantees(sample(file, seed, true), 50);
    }
  }
}

TEST_CASE("relay: zones force handoffs on the shared edge, and relay plans them", "[relay]") {
  // Two zones side by side; the depot and robot 0 in the west one, robot 1 and the goals east.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {5, 20},
                                      {{70, 10}, {80, 30}, {95, 20}, {60, 35}},
                                      {{20, 20}, {75, 20}}, 2);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
             {{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {1}}};
  REQUIRE(find_scenario_problems(s).empty());
  const Plan cvrp = run("cvrp", s, 50);
  CHECK(cvrp.status == PlanStatus::kInfeasible);
  CHECK(cvrp.unserved.size() == 4);
  const Plan relay = run("relay", s, 50);
  INFO(relay.reason);
  REQUIRE(feasible(s, relay));
  INFO(text(check::validate_plan(s, relay)));
  CHECK(check::validate_plan(s, relay).empty());
  REQUIRE_FALSE(relay.relays.empty());
  for (const Vec2& h : relay.relays) CHECK(h.x == Approx(50.0));  // on the shared wall
  CHECK(relay.predicted.handoffs >= 2);                            // 4 packages, capacity 2
  // Robot 0 never leaves the west zone, robot 1 never the east one.
  for (const Action& a : relay.timelines[0].actions) CHECK(a.to.x <= 50.0 + 1e-9);
  for (const Action& a : relay.timelines[1].actions) CHECK(a.to.x >= 50.0 - 1e-9);
  // Simulated, it delivers everything as planned.
  REQUIRE(relay.unserved.empty());
  testing::check_simulates_as_planned(s, relay, 0.1);
}

// The defaults promise (README, docs/relay.md): relay at its defaults is never longer than cvrp,
// pdp or vcst-rcp at theirs. It rests on facts each tested without depending on the machine's
// speed: relay's defaults are cvrp's for every parameter they share, its pdp candidate runs pdp's
// default iterations (a static_assert in relay.cpp), its `auto` time limit is three of theirs (a
// third for cvrp, half the rest for pdp), and at the matching budget relay is never longer than
// any of them (check_guarantees).
TEST_CASE("relay: its defaults are cvrp's for every parameter the two share", "[relay]") {
  const methods::MethodInfo& relay = *methods::find_method("relay");
  const methods::MethodInfo& cvrp = *methods::find_method("cvrp");
  int shared = 0;
  for (const auto& spec : relay.params) {
    const methods::ParamSpec* other = methods::find_param(cvrp, spec.name);
    if (other == nullptr) continue;
    INFO(spec.name);
    CHECK(spec.default_value == other->default_value);
    ++shared;
  }
  CHECK(shared == 3);  // seed, iterations, time_limit
}

TEST_CASE("relay: never longer than cvrp, pdp, hungarian-batched or vcst-rcp (every shipped world, 3 seeds)",
          "[relay][slow]") {
  const std::vector<std::string> files = testing::shipped_world_files();
  REQUIRE(files.size() >= 13);
  for (const std::string& file : files) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) check_guarantees(sample(file, seed, false), 50);
  }
}

TEST_CASE("relay: same seed and budget, the same plan", "[relay]") {
  const Scenario s = sample(testing::world_files().front(), 4, true);
  const Plan a = run("relay", s, 20);
  const Plan b = run("relay", s, 20);
  REQUIRE(a.timelines.size() == b.timelines.size());
  CHECK(a.predicted.fleet_distance == b.predicted.fleet_distance);
  CHECK(a.relays == b.relays);
  for (std::size_t r = 0; r < a.timelines.size(); ++r) {
    REQUIRE(a.timelines[r].actions.size() == b.timelines[r].actions.size());
    for (std::size_t i = 0; i < a.timelines[r].actions.size(); ++i) {
      CHECK(a.timelines[r].actions[i].to == b.timelines[r].actions[i].to);
      CHECK(a.timelines[r].actions[i].t_end == b.timelines[r].actions[i].t_end);
    }
  }
}

TEST_CASE("relay: power cells are the Voronoi cells at zero weight and move with the weights",
          "[relay]") {
  Scenario s = testing::hand_scenario(testing::rectangle(100, 50), {5, 25}, {{90, 25}},
                                      {{25, 25}, {75, 25}, {50, 10}}, 2);
  const auto power = relay::power_zones(s, relay::each_robot(s), {0.0, 0.0, 0.0});
  const auto voronoi = limits::voronoi_zones(s.robots, s.workspace);
  REQUIRE(power.size() == voronoi.size());
  for (std::size_t z = 0; z < power.size(); ++z) {
    CHECK(power[z].robots == voronoi[z].robots);
    CHECK(area(power[z].polygon) == Approx(area(voronoi[z].polygon)));
  }
  // A larger weight for robot 0 moves its edge with robot 1 (at x = 50) towards robot 1:
  // |x - p0|^2 - w0 = |x - p1|^2 on the line x = 50 + w0 / (2 * 50) when w0 = 1000: x = 60.
  Scenario two = testing::hand_scenario(testing::rectangle(100, 50), {5, 25}, {{90, 25}},
                                        {{25, 25}, {75, 25}}, 2);
  const auto moved = relay::power_zones(two, relay::each_robot(two), {1000.0, 0.0});
  REQUIRE(moved.size() == 2);
  CHECK(area(moved[0].polygon) == Approx(60.0 * 50.0));
  CHECK(area(moved[1].polygon) == Approx(40.0 * 50.0));
}

TEST_CASE("relay: on long-haul it relays what no robot can deliver alone, within every range",
          "[relay]") {
  const std::string file = testing::limit_world_files()[1];
  REQUIRE(file.find("long-haul") != std::string::npos);
  const Scenario s = sample(file, 1, false);
  const auto reach = limits::direct_reach(s);
  const auto needing = limits::packages_needing_handoff(reach);
  REQUIRE_FALSE(needing.empty());
  const Plan cvrp = run("cvrp", s, 100);
  CHECK(cvrp.status == PlanStatus::kInfeasible);
  for (int k : needing) {
    CHECK(std::binary_search(cvrp.unserved.begin(), cvrp.unserved.end(), k));
  }
  const Plan relay = run("relay", s, 100);
  INFO(relay.reason);
  REQUIRE(feasible(s, relay));
  CHECK(relay.predicted.handoffs > 0);
  for (int m = 0; m < s.fleet_size(); ++m) {
    CHECK(relay.predicted.robot_distance[m] <= s.range_of(m));
  }
  CHECK(check::validate_plan(s, relay).empty());
}

TEST_CASE("relay: under a deadline, cvrp's trips repacked onto fewer robots", "[relay]") {
  const std::string file = testing::limit_world_files()[0];
  REQUIRE(file.find("deadline-rush") != std::string::npos);
  int shorter = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = sample(file, seed, false);
    const Plan cvrp = run("cvrp", s, 100);
    const Plan relay = run("relay", s, 100);
    INFO("seed " << seed);
    REQUIRE(feasible(s, cvrp));
    REQUIRE(feasible(s, relay));
    CHECK(relay.predicted.makespan <= s.deadline);
    CHECK(relay.predicted.fleet_distance <= cvrp.predicted.fleet_distance);
    if (relay.predicted.fleet_distance < cvrp.predicted.fleet_distance - 1.0) ++shorter;
  }
  CHECK(shorter >= 1);  // seeds 2 and 5 when this was written
}

TEST_CASE("relay: the hand cases, with and without zones and ranges", "[relay]") {
  for (auto [name, s] : testing::hand_cases()) {
    INFO(name);
    check_guarantees(s, 20);
    // The same scenario with every robot in its Voronoi cell, and with tight equal ranges.
    Scenario zoned = s;
    zoned.zone_kind = ZoneKind::kVoronoi;
    zoned.zones = limits::voronoi_zones(s.robots, s.workspace);
    if (find_scenario_problems(zoned).empty()) check_guarantees(zoned, 20);
    Scenario ranged = s;
    ranged.range.assign(s.robots.size(), 150.0);
    if (find_scenario_problems(ranged).empty()) check_guarantees(ranged, 20);
  }
  // No packages at all.
  Scenario empty = testing::hand_scenario(testing::rectangle(50, 50), {5, 5}, {}, {{10, 10}}, 2);
  empty.range = {100.0};
  const Plan p = run("relay", empty, 20);
  CHECK(p.status == PlanStatus::kOk);
  CHECK(p.predicted.fleet_distance == 0.0);
}

TEST_CASE("relay: handoff points of different zone entries stay distinct relays where they meet",
          "[relay]") {
  // capacity-constrained seed 32 with Voronoi zones: two entries' handoff points fall on one
  // corner of three cells. Shared as one relay, the next zone's robot took the packages as
  // "available" before the middle zone's robot had carried them out, and missed them.
  std::string file;
  for (const std::string& f : testing::world_files()) {
    if (f.find("capacity-constrained") != std::string::npos) file = f;
  }
  REQUIRE_FALSE(file.empty());
  const Scenario s = sample(file, 32, true);
  const Plan relay = run("relay", s, 100);
  REQUIRE(feasible(s, relay));
  // No package is deposited twice at one relay.
  std::set<std::pair<int, int>> deposited;  // (relay, package)
  for (const Timeline& t : relay.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind != ActionKind::kDeposit) continue;
      for (int k : a.packages) CHECK(deposited.insert({a.relay, k}).second);
    }
  }
  sim::SimConfig config;
  config.dt = 0.5;
  const sim::SimLog log = sim::simulate(s, relay, config);
  INFO(testing::violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(sim::check_run(relay, log.summary).passed);
}
