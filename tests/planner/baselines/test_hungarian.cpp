#include <catch2/catch.hpp>

#include "planner/baselines/hungarian.hpp"
#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "planner/io/plan_json.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

void require_sound(const Scenario& s, const Plan& p) {
  const auto violations = check::validate_plan(s, p);
  for (const auto& v : violations) UNSCOPED_INFO(v.kind << ": " << v.message);
  REQUIRE(violations.empty());
  const double lb = bounds::compute_lower_bounds(s).lower_bound;
  REQUIRE(p.predicted.fleet_distance >= lb * (1.0 - 1e-12));
}

}  // namespace

TEST_CASE("hungarian baselines validate and respect the bound across all worlds", "[hungarian][slow]") {
  // 7 worlds x 30 seeds = 210 scenarios per method.
  for (const Scenario& s : testing::sampled_scenarios(30)) {
    INFO(s.world << " seed " << s.seed);
    for (bool ret : {false, true}) {
      require_sound(s, baselines::plan_hungarian(s, {.return_to_depot = ret}));
      require_sound(s, baselines::plan_hungarian_batched(s, {.return_to_depot = ret}));
    }
  }
}

TEST_CASE("hungarian baselines handle the hand-written cases", "[hungarian]") {
  for (const auto& [name, s] : testing::hand_cases()) {
    INFO(name);
    require_sound(s, baselines::plan_hungarian(s, {}));
    require_sound(s, baselines::plan_hungarian_batched(s, {}));
  }
}

TEST_CASE("hungarian direct makes one round trip per package", "[hungarian]") {
  // One robot at the depot, goals 10 m and 20 m east: nearer first (cost |S-g|), then back.
  const Scenario s = hand_scenario(rectangle(30, 10), {0, 5}, {{20, 5}, {10, 5}}, {{0, 5}}, 2, 2.0, 1.0);
  const Plan p = baselines::plan_hungarian(s, {});
  CHECK(p.predicted.fleet_distance == Approx(10 + 10 + 20));
  // travel 5 s, pickup 1, deliver 1, back 5, pickup 1, out 10, deliver 1 = 24 s.
  CHECK(p.predicted.makespan == Approx(5 + 1 + 1 + 5 + 1 + 10 + 1));
  CHECK(p.predicted.handoffs == 0);
  CHECK(p.predicted.packages_per_km == Approx(2 / 0.04));
  const Plan back = baselines::plan_hungarian(s, {.return_to_depot = true});
  CHECK(back.predicted.fleet_distance == Approx(60.0));
  CHECK(back.predicted.makespan == Approx(p.predicted.makespan));  // makespan = last delivery
}

TEST_CASE("hungarian batched loads nearby goals in sequence", "[hungarian]") {
  const Scenario s = hand_scenario(rectangle(30, 10), {0, 5}, {{20, 5}, {10, 5}, {30, 5}}, {{0, 5}}, 2, 1.0, 0.0);
  const Plan p = baselines::plan_hungarian_batched(s, {});
  // Round 1: nearest 10, then nearest to it 20; back to S (20); round 2: 30.
  CHECK(p.predicted.fleet_distance == Approx(20 + 20 + 30));
  const auto& a = p.timelines[0].actions;
  REQUIRE(a.size() >= 2);
  CHECK(a[0].kind == ActionKind::kPickup);
  CHECK(a[0].packages == std::vector<int>{1, 0});
}

TEST_CASE("more robots than packages leaves idle robots idle", "[hungarian]") {
  const Scenario s = hand_scenario(rectangle(100, 100), {50, 50}, {{60, 50}},
                                   {{0, 0}, {50, 50}, {100, 100}}, 1);
  const Plan p = baselines::plan_hungarian(s, {});
  CHECK(p.timelines[0].actions.empty());
  CHECK_FALSE(p.timelines[1].actions.empty());  // the robot at the depot goes
  CHECK(p.timelines[2].actions.empty());
  CHECK(p.predicted.fleet_distance == Approx(10.0));
}

TEST_CASE("hungarian rounds: limits that bar nothing plan exactly as no limits", "[hungarian][limits]") {
  // No limits is the general case with one zone holding every robot and ranges and a deadline
  // that never bind: the same scenario with such limits written out gives the same bytes.
  int compared = 0;
  for (const Scenario& s : testing::sampled_scenarios(1)) {
    Scenario limited = s;
    limited.zone_kind = ZoneKind::kPolygons;
    limited.zones = {{s.workspace, {}}};
    for (int m = 0; m < s.fleet_size(); ++m) limited.zones[0].robots.push_back(m);
    limited.range.assign(s.robots.size(), 1e9);
    limited.deadline = 1e9;
    if (!find_scenario_problems(limited).empty()) continue;  // a workspace that is not convex
    INFO(s.world << " seed " << s.seed);
    REQUIRE(limited.has_limits());
    for (bool ret : {false, true}) {
      const baselines::HungarianParams p{.return_to_depot = ret};
      CHECK(io::plan_to_json(baselines::plan_hungarian(limited, p)) ==
            io::plan_to_json(baselines::plan_hungarian(s, p)));
      CHECK(io::plan_to_json(baselines::plan_hungarian_batched(limited, p)) ==
            io::plan_to_json(baselines::plan_hungarian_batched(s, p)));
    }
    ++compared;
  }
  CHECK(compared >= 3);
}
