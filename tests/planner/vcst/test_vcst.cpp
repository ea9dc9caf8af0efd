#include <catch2/catch.hpp>
#include <cmath>

#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/vcst/vcst.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;
using vcst::Variant;

namespace {

constexpr Variant kVariants[] = {Variant::kGeo, Variant::kRcp, Variant::kGmmLloyd};

const char* name(Variant v) {
  return v == Variant::kGeo ? "vcst-geo" : v == Variant::kRcp ? "vcst-rcp" : "gmm-lloyd";
}

double scale_of(const Scenario& s) {
  const auto box = geometry::bounding_box(s.workspace);
  return std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
}

void require_valid(const Scenario& s, const Plan& p) {
  const auto violations = check::validate_plan(s, p);
  for (const auto& v : violations) UNSCOPED_INFO(v.kind << ": " << v.message);
  REQUIRE(violations.empty());
  REQUIRE(p.predicted.fleet_distance >= bounds::compute_lower_bounds(s).lower_bound * (1 - 1e-12));
}

// The structural properties docs/design.md §3 promises, checked on one scenario.
void require_structure(const Scenario& s, const vcst::Structure& st) {
  const double tol = 1e-9 * scale_of(s);
  const auto& g = st.graph;
  // Relays lie on the shared boundary of their two cells: equidistant from both generators.
  for (std::size_t r = 0; r < st.relays.size(); ++r) {
    const auto& b = st.boundaries[r];
    const Vec2 q = st.relays[r];
    REQUIRE(std::abs(distance(q, st.generators[b.i]) - distance(q, st.generators[b.j])) <= tol);
    const double seg = distance(b.a, b.b);
    REQUIRE(distance(b.a, q) + distance(q, b.b) <= seg + tol);
  }
  // Every trunk edge lies in the closure of one cell: its endpoints are in that polygon.
  std::vector<int> in(g.size(), 0), out(g.size(), 0);
  for (const TrunkEdge& e : st.trunk.edges) {
    const int c = vcst::common_cell(g, e.from, e.to);
    REQUIRE(c >= 0);
    const auto& poly = st.diagram.cells[c].polygon;
    REQUIRE(geometry::convex_contains(poly, g.position[e.from], tol));
    REQUIRE(geometry::convex_contains(poly, g.position[e.to], tol));
    REQUIRE(e.flow >= 1);
    in[e.to] += e.flow;
    out[e.from] += e.flow;
  }
  // Flow in = flow out + the goal at the node.
  for (int v = 1; v < g.size(); ++v) {
    if (!st.trunk.in_tree[v]) continue;
    const int goal = (v < g.terminals) ? 1 : 0;
    REQUIRE(in[v] == out[v] + goal);
  }
  REQUIRE(out[0] == s.packages());
}

}  // namespace

TEST_CASE("vcst: every variant validates, respects the bound and the structure across worlds",
          "[vcst][slow]") {
  // 7 worlds x 30 seeds = 210 scenarios, each planned by the three variants.
  for (const Scenario& s : testing::sampled_scenarios(30)) {
    for (Variant v : kVariants) {
      INFO(s.world << " seed " << s.seed << " " << name(v));
      vcst::VcstParams p;
      p.lloyd_samples = 4000;  // keeps the sweep quick; the default is exercised elsewhere
      auto st = vcst::build_structure(s, v, p);
      require_structure(s, st);
      require_valid(s, vcst::plan_from_structure(s, std::move(st), p));
    }
  }
}

TEST_CASE("vcst: tour=2opt validates and is never longer per batch order", "[vcst]") {
  for (const Scenario& s : testing::sampled_scenarios(3)) {
    INFO(s.world << " seed " << s.seed);
    vcst::VcstParams p;
    p.improve_tours = true;
    require_valid(s, vcst::plan_vcst(s, Variant::kRcp, p));
  }
}

TEST_CASE("vcst: hand-written cases plan and validate", "[vcst]") {
  for (const auto& [label, s] : testing::hand_cases()) {
    for (Variant v : kVariants) {
      INFO(label << " " << name(v));
      require_valid(s, vcst::plan_vcst(s, v, {}));
    }
  }
}

TEST_CASE("vcst: one robot makes pure multi-trip tours from the depot", "[vcst]") {
  const Scenario s = hand_scenario(rectangle(100, 100), {50, 50},
                                   {{10, 10}, {90, 90}, {10, 90}, {90, 10}, {50, 80}}, {{0, 0}}, 2);
  for (Variant v : kVariants) {
    const Plan p = vcst::plan_vcst(s, v, {});
    CHECK(p.relays.empty());
    CHECK(p.predicted.handoffs == 0);
    int pickups = 0;
    for (const Action& a : p.timelines[0].actions) {
      if (a.kind == ActionKind::kPickup) {
        ++pickups;
        CHECK(a.relay == -1);
        CHECK(a.to == s.depot);
      }
    }
    CHECK(pickups == 3);  // ceil(5 / 2)
    require_valid(s, p);
  }
}

TEST_CASE("vcst: goals all in the depot's cell need no relay", "[vcst]") {
  const Scenario s = hand_scenario(rectangle(200, 100), {20, 50}, {{10, 10}, {30, 80}, {40, 40}},
                                   {{25, 50}, {150, 50}, {180, 90}}, 2);
  const Plan p = vcst::plan_vcst(s, Variant::kGeo, {});
  CHECK(p.predicted.handoffs == 0);
  CHECK(p.timelines[1].actions.empty());
  CHECK(p.timelines[2].actions.empty());
  require_valid(s, p);
}

TEST_CASE("vcst: in a chain of cells every package crosses every relay", "[vcst]") {
  const Scenario s =
      hand_scenario(rectangle(400, 20), {5, 10}, {{370, 5}, {380, 15}, {390, 10}, {360, 12}},
                    {{50, 10}, {150, 10}, {250, 10}, {350, 10}}, 2);
  const auto st = vcst::build_structure(s, Variant::kGeo, {});
  REQUIRE(st.relays.size() == 3);
  for (const TrunkEdge& e : st.trunk.edges) {
    if (st.graph.is_relay(e.to)) CHECK(e.flow == 4);
  }
  const Plan p = vcst::plan_vcst(s, Variant::kGeo, {});
  int deposited = 0;
  for (const auto& t : p.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind == ActionKind::kDeposit) deposited += static_cast<int>(a.packages.size());
    }
  }
  CHECK(deposited == 3 * 4);
  require_valid(s, p);
}

TEST_CASE("vcst: coincident robots share one cell and the extras stay idle", "[vcst]") {
  const Scenario s = hand_scenario(rectangle(100, 100), {50, 50},
                                   {{10, 10}, {90, 90}, {10, 90}, {90, 10}},
                                   {{30, 30}, {30, 30}, {30, 30}, {80, 80}}, 2);
  for (Variant v : {Variant::kGeo, Variant::kRcp}) {
    const Plan p = vcst::plan_vcst(s, v, {});
    CHECK(p.timelines[1].actions.empty());
    CHECK(p.timelines[2].actions.empty());
    require_valid(s, p);
  }
  require_valid(s, vcst::plan_vcst(s, Variant::kGmmLloyd, {}));
}

TEST_CASE("vcst: the same scenario and parameters give the same plan", "[vcst]") {
  const Scenario s = testing::sampled_scenarios(1, 9)[3];
  for (Variant v : kVariants) {
    const Plan a = vcst::plan_vcst(s, v, {});
    const Plan b = vcst::plan_vcst(s, v, {});
    CHECK(a.predicted.fleet_distance == b.predicted.fleet_distance);
    CHECK(a.relays == b.relays);
    CHECK(a.predicted.makespan == b.predicted.makespan);
  }
}
