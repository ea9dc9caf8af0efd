// The relay method's chains (docs/relay.md, "Chains"): a plan with relays read as legs linked one
// after another, searched by the leg search and turned back into a plan that keeps every rule.

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "planner/check/validator.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/pdp/pdp.hpp"
#include "planner/relay/handoff_span.hpp"
#include "planner/relay/leg_search.hpp"
#include "planner/relay/legs.hpp"
#include "planner/relay/zone_tree.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/world/world.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

constexpr int kNeighbours = 10;

// A paper world with every robot confined to its Voronoi cell.
Scenario zoned(const char* world, std::uint64_t seed) {
  world::World w =
      io::load_world_file(std::string(RELAYFLEET_SOURCE_DIR "/worlds/") + world + ".yaml");
  w.zones.mode = world::ZoneMode::kVoronoi;
  return world::sample_scenario(w, seed);
}

Plan zone_tree_plan(const Scenario& s) {
  relay::TreeOptions o;
  o.iterations = 20;
  o.handoff_weight = 1.5;
  o.handoff_clearance = relay::kHandoffClearance;
  return relay::plan_zone_tree(s, s.zones, o);
}

void require_valid(const Scenario& s, const Plan& plan) {
  const auto v = check::validate_plan(s, plan);
  for (const auto& x : v) UNSCOPED_INFO(x.kind << ": " << x.message);
  REQUIRE(v.empty());
}

// Relay pickups (a package picked up from a relay) in the plan.
int relay_pickups(const Plan& plan) {
  int n = 0;
  for (const Timeline& t : plan.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind == ActionKind::kPickup && a.relay >= 0) n += static_cast<int>(a.packages.size());
    }
  }
  return n;
}

}  // namespace

TEST_CASE("chains: a zone-tree plan read as chains is the same plan", "[relay]") {
  const Scenario s = zoned("small-dense", 1);
  const Plan tree = zone_tree_plan(s);
  REQUIRE(tree.unserved.empty());
  REQUIRE(relay_pickups(tree) > 0);
  const auto chains = relay::chains_of(s, tree, kNeighbours, {});
  REQUIRE(chains);
  const pdp::Problem& p = chains->problem;
  // One request a leg: each package's first leg plus one per relay pickup of it.
  CHECK(static_cast<int>(p.requests.size()) == s.packages() + relay_pickups(tree));
  CHECK(p.relay_points == tree.relays);
  std::set<int> firsts;
  for (int r = 0; r < static_cast<int>(p.requests.size()); ++r) {
    const pdp::Request& q = p.requests[r];
    if (q.after < 0) {
      CHECK(q.from_relay < 0);
      CHECK(q.pickup == s.origin_of(q.package));
      firsts.insert(q.package);
    } else {
      // A leg starts where the leg it waits for ends, with the same package.
      const pdp::Request& before = p.requests[q.after];
      CHECK(before.package == q.package);
      CHECK(before.to_relay == q.from_relay);
      CHECK(q.pickup == before.delivery);
    }
    if (q.to_relay < 0) CHECK(q.delivery == s.goals[q.package]);
  }
  CHECK(static_cast<int>(firsts.size()) == s.packages());
  CHECK(chains->solution.unassigned.empty());
  CHECK(relay::timed_ok(p, chains->solution));
  CHECK(chains->solution.distance == Approx(tree.predicted.fleet_distance).epsilon(1e-9));
  const Plan back = pdp::plan_of(s, p, chains->solution);
  require_valid(s, back);
  CHECK(back.unserved.empty());
  CHECK(back.predicted.fleet_distance == Approx(tree.predicted.fleet_distance).epsilon(1e-9));
  CHECK(back.predicted.handoffs == tree.predicted.handoffs);
}

TEST_CASE("chains: the leg search over chains keeps every rule and never lengthens the plan",
          "[relay]") {
  for (const char* world : {"small-dense", "medium-balanced"}) {
    const Scenario s = zoned(world, 2);
    const Plan tree = zone_tree_plan(s);
    auto chains = relay::chains_of(s, tree, kNeighbours, tree.relays);
    REQUIRE(chains);
    relay::LegSearchParams lp;
    lp.iterations = 300;
    SearchClock clock;
    const pdp::Solution found =
        relay::leg_search(chains->problem, chains->solution, lp, clock);
    INFO(world << ": " << chains->solution.distance << " m to " << found.distance << " m");
    CHECK_FALSE(pdp::better(chains->solution, found));
    CHECK(found.unassigned.size() <= chains->solution.unassigned.size());
    CHECK(relay::timed_ok(chains->problem, found));
    const Plan plan = pdp::plan_of(s, chains->problem, found);
    require_valid(s, plan);
    CHECK(plan.unserved.size() == tree.unserved.size());
    CHECK(plan.predicted.fleet_distance <= tree.predicted.fleet_distance * (1.0 + 1e-12));
    testing::check_simulates_as_planned(s, plan, 0.5);
  }
}

TEST_CASE("chains: a package with one leg left out is left out whole", "[relay]") {
  const Scenario s = zoned("small-dense", 1);
  const Plan tree = zone_tree_plan(s);
  auto chains = relay::chains_of(s, tree, kNeighbours, {});
  REQUIRE(chains);
  const pdp::Problem& p = chains->problem;
  // The second leg of some package carried in three or more.
  int leg = -1;
  for (int r = 0; r < static_cast<int>(p.requests.size()) && leg < 0; ++r) {
    if (p.requests[r].after >= 0 && p.requests[r].to_relay >= 0) leg = r;
  }
  REQUIRE(leg >= 0);
  const int k = p.requests[leg].package;
  pdp::remove(p, leg, &chains->solution);
  const Plan plan = pdp::plan_of(s, p, chains->solution);
  CHECK(plan.status == PlanStatus::kInfeasible);
  CHECK(plan.unserved == std::vector<int>{k});
  for (const Timeline& t : plan.timelines) {
    for (const Action& a : t.actions) {
      CHECK(std::find(a.packages.begin(), a.packages.end(), k) == a.packages.end());
    }
  }
  require_valid(s, plan);
}

TEST_CASE("chains: a package the plan leaves out waits in legs along the nearest chain",
          "[relay]") {
  const Scenario s = zoned("small-dense", 1);
  Plan tree = zone_tree_plan(s);
  // Leave out the package with the longest chain.
  int k = 0, most = -1;
  std::vector<int> relays_of(s.packages(), 0);
  for (const Timeline& t : tree.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind != ActionKind::kDeposit) continue;
      for (int j : a.packages) {
        if (++relays_of[j] > most) most = relays_of[j], k = j;
      }
    }
  }
  REQUIRE(most >= 1);
  for (Timeline& t : tree.timelines) {
    for (Action& a : t.actions) std::erase(a.packages, k);
    std::erase_if(t.actions, [](const Action& a) {
      return a.kind != ActionKind::kTravel && a.packages.empty();
    });
  }
  tree.unserved = {k};
  auto chains = relay::chains_of(s, tree, kNeighbours, {});
  REQUIRE(chains);
  const pdp::Problem& p = chains->problem;
  std::vector<int> legs;
  for (int r = 0; r < static_cast<int>(p.requests.size()); ++r) {
    if (p.requests[r].package == k) legs.push_back(r);
  }
  // Linked in order from its origin to its goal through relays of the plan, all left out.
  REQUIRE(legs.size() >= 2);
  CHECK(p.requests[legs.front()].pickup == s.origin_of(k));
  CHECK(p.requests[legs.back()].delivery == s.goals[k]);
  for (std::size_t i = 1; i < legs.size(); ++i) {
    CHECK(p.requests[legs[i]].after == legs[i - 1]);
    CHECK(p.requests[legs[i]].from_relay >= 0);
  }
  std::vector<int> out = chains->solution.unassigned;
  std::sort(out.begin(), out.end());
  CHECK(out == legs);
  // Put back by the search, the package is served again.
  relay::LegSearchParams lp;
  lp.iterations = 50;
  SearchClock clock;
  const pdp::Solution found = relay::leg_search(p, chains->solution, lp, clock);
  CHECK(found.unassigned.empty());
  const Plan plan = pdp::plan_of(s, p, found);
  require_valid(s, plan);
  CHECK(plan.unserved.empty());
}

TEST_CASE("chains: legs that do not chain from origin to goal are refused", "[relay]") {
  // Package 0 deposited at relay 0 and picked up from relay 1.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {5, 20}, {{90, 20}},
                                      {{5, 20}, {60, 20}}, 1);
  const std::vector<Vec2> relays = {{50, 20}, {55, 20}};
  Timeline a, b;
  a.robot = 0;
  a.actions = {make_action(ActionKind::kPickup, {5, 20}, {0}, -1),
               make_action(ActionKind::kTravel, {50, 20}),
               make_action(ActionKind::kDeposit, {50, 20}, {0}, 0)};
  b.robot = 1;
  b.actions = {make_action(ActionKind::kTravel, {55, 20}),
               make_action(ActionKind::kPickup, {55, 20}, {0}, 1),
               make_action(ActionKind::kTravel, {90, 20}),
               make_action(ActionKind::kDeliver, {90, 20}, {0}, -1)};
  Plan plan = testing::hand_plan(s, {a, b}, relays);
  CHECK_FALSE(relay::chains_of(s, plan, kNeighbours, {}));
  // Through one relay it is a chain of two legs.
  plan.timelines[1].actions[0].to = {50, 20};
  plan.timelines[1].actions[1] = make_action(ActionKind::kPickup, {50, 20}, {0}, 0);
  const auto chains = relay::chains_of(s, plan, kNeighbours, {});
  REQUIRE(chains);
  CHECK(chains->problem.requests.size() == 2);
  CHECK(chains->problem.requests[1].after == 0);
}

TEST_CASE("chains: a package passes each hub at most once", "[relay]") {
  // Package 0 from the depot (0, 20) through relay point P = (60, 20) to its goal (100, 20);
  // hub H = (30, 20). Both legs split at H: robot 0 carries depot -> H and later H -> goal,
  // robot 1 H -> P, robot 2 P -> H. Every wait has its drop before it and each robot stops at H
  // once, but the package would pass H twice: a robot waiting there could take it on its
  // first pass.
  Scenario s = testing::hand_scenario(testing::rectangle(100, 40), {0, 20}, {{100, 20}},
                                      {{0, 20}, {30, 25}, {60, 25}}, 1);
  const Vec2 point{60, 20}, hub{30, 20};
  Timeline a, b;
  a.robot = 0;
  a.actions = {make_action(ActionKind::kPickup, {0, 20}, {0}, -1),
               make_action(ActionKind::kTravel, point),
               make_action(ActionKind::kDeposit, point, {0}, 0)};
  b.robot = 1;
  b.actions = {make_action(ActionKind::kTravel, point),
               make_action(ActionKind::kPickup, point, {0}, 0),
               make_action(ActionKind::kTravel, {100, 20}),
               make_action(ActionKind::kDeliver, {100, 20}, {0}, -1)};
  Timeline c;
  c.robot = 2;
  auto chains =
      relay::chains_of(s, testing::hand_plan(s, schedule::retime(s, {a, b, c}), {point}),
                       kNeighbours, {hub});
  REQUIRE(chains);
  const pdp::Problem& p = chains->problem;
  REQUIRE(p.requests.size() == 2);
  pdp::Solution sol = chains->solution;
  CHECK(relay::timed_ok(p, sol));
  auto route = [&](int robot, std::vector<pdp::Stop> stops) {
    sol.routes[robot].stops = std::move(stops);
    pdp::refresh(p, &sol.routes[robot]);
  };
  // Request 0: depot -> P, request 1: P -> goal; legs 1 and 2 through hub 0.
  route(0, {{0, true, 1, 0}, {0, false, 1, 0}, {1, true, 2, 0}, {1, false, 2, 0}});
  route(1, {{0, true, 2, 0}, {0, false, 2, 0}});
  route(2, {{1, true, 1, 0}, {1, false, 1, 0}});
  sol.route_of = {0, 2};
  sol.second_of = {1, 0};
  pdp::update_distance(&sol);
  CHECK_FALSE(relay::timed_ok(p, sol));
  // Split once, at H, the package passes it once.
  route(0, {{0, true, 1, 0}, {0, false, 1, 0}});
  route(2, {{1, true, 0, -1}, {1, false, 0, -1}});
  sol.route_of = {0, 2};
  sol.second_of = {1, -1};
  pdp::update_distance(&sol);
  CHECK(relay::timed_ok(p, sol));
}
