#include <catch2/catch.hpp>

#include <algorithm>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/baselines/cvrp_trips.hpp"
#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using baselines::CvrpFleet;
using baselines::CvrpMethodParams;

namespace {

void require_sound(const Scenario& s, const Plan& p) {
  const auto violations = check::validate_plan(s, p);
  for (const auto& v : violations) UNSCOPED_INFO(v.kind << ": " << v.message);
  REQUIRE(violations.empty());
  REQUIRE(p.predicted.fleet_distance >= bounds::compute_lower_bounds(s).lower_bound * (1 - 1e-12));
}

int robots_used(const Plan& p) {
  int n = 0;
  for (const auto& t : p.timelines) n += t.actions.empty() ? 0 : 1;
  return n;
}

CvrpMethodParams quick() {
  CvrpMethodParams c;
  c.iterations = 100;  // a small deterministic budget: these tests check structure, not quality
  return c;
}

}  // namespace

TEST_CASE("cvrp method: plans validate and respect the bound across the worlds", "[cvrp][slow]") {
  // 7 worlds x 3 seeds, each with open and closed trips and both fleet rules (two plans).
  for (const Scenario& s : testing::sampled_scenarios(3)) {
    INFO(s.world << " seed " << s.seed);
    CvrpMethodParams a = quick(), b = quick();
    b.return_to_depot = true;
    b.fleet = CvrpFleet::kAll;
    require_sound(s, baselines::plan_cvrp(s, a));
    require_sound(s, baselines::plan_cvrp(s, b));
  }
}

TEST_CASE("cvrp method: hand-written cases", "[cvrp]") {
  for (const auto& [name, s] : testing::hand_cases()) {
    INFO(name);
    require_sound(s, baselines::plan_cvrp(s, quick()));
  }
}

TEST_CASE("cvrp method: open last trips are never longer than closed ones", "[cvrp][slow]") {
  for (const Scenario& s : testing::sampled_scenarios(1, 11)) {
    INFO(s.world << " seed " << s.seed);
    CvrpMethodParams open = quick(), closed = quick();
    closed.return_to_depot = true;
    const Plan a = baselines::plan_cvrp(s, open);
    const Plan b = baselines::plan_cvrp(s, closed);
    CHECK(a.predicted.fleet_distance <= b.predicted.fleet_distance + 1e-9);
    for (const auto& t : b.timelines) {
      if (t.actions.empty()) continue;
      CHECK(t.actions.back().kind == ActionKind::kTravel);
      CHECK(t.actions.back().to == s.depot);  // closed: every robot ends at the depot
    }
  }
}

TEST_CASE("cvrp method: fleet=all spreads trips and max_makespan adds robots", "[cvrp]") {
  const Scenario s = testing::sampled_scenarios(1, 3)[3];  // medium-balanced
  const Plan min = baselines::plan_cvrp(s, quick());
  CvrpMethodParams all = quick();
  all.fleet = CvrpFleet::kAll;
  const Plan spread = baselines::plan_cvrp(s, all);
  CHECK(robots_used(spread) == s.fleet_size());
  CHECK(robots_used(spread) >= robots_used(min));
  CHECK(spread.predicted.fleet_distance >= min.predicted.fleet_distance - 1e-9);

  CvrpMethodParams capped = quick();
  capped.max_makespan = 0.5 * (min.predicted.makespan + spread.predicted.makespan);
  const Plan c = baselines::plan_cvrp(s, capped);
  if (c.status == PlanStatus::kOk) CHECK(c.predicted.makespan <= capped.max_makespan + 1e-9);
  require_sound(s, c);
  CvrpMethodParams impossible = quick();
  impossible.max_makespan = 1.0;  // s: nobody can deliver that fast
  const Plan d = baselines::plan_cvrp(s, impossible);
  CHECK(d.status == PlanStatus::kInfeasible);
  require_sound(s, d);
}

TEST_CASE("cvrp method: the same seed and budget give the same plan", "[cvrp]") {
  const Scenario s = testing::sampled_scenarios(1, 5)[0];
  const Plan a = baselines::plan_cvrp(s, quick());
  const Plan b = baselines::plan_cvrp(s, quick());
  CHECK(a.predicted.fleet_distance == b.predicted.fleet_distance);
  CHECK(a.predicted.makespan == b.predicted.makespan);
}

TEST_CASE("cvrp method: last trips by sorting cost what the assignment solver's cost",
          "[cvrp][budget]") {
  // Random trips and robots, with and without return, free and forced fleet sizes: the two
  // choices use as many robots and reach the same total (robot to depot minus the saving).
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Scenario s = testing::sampled_scenarios(1, seed)[seed % 7];
    std::vector<baselines::Trip> trips;
    for (int k = 0; k + 2 < s.packages(); k += 3) trips.push_back(baselines::make_trip(s, {k, k + 1, k + 2}));
    for (bool ret : {false, true}) {
      for (int used : {0, 1, 3, static_cast<int>(std::min<std::size_t>(trips.size(), s.robots.size()))}) {
        INFO("seed " << seed << " ret " << ret << " used " << used);
        const auto total = [&](const std::vector<int>& last, int* count) {
          double sum = 0.0;
          *count = 0;
          for (int r = 0; r < s.fleet_size(); ++r) {
            if (last[r] < 0) continue;
            ++*count;
            sum += distance(s.robots[r], s.depot) - (ret ? 0.0 : trips[last[r]].saving);
          }
          return sum;
        };
        const auto a = baselines::choose_last_trips_by_assignment(s, trips, ret, used);
        const auto b = baselines::choose_last_trips_sorted(s, trips, ret, used);
        int ca = 0, cb = 0;
        const double ta = total(a, &ca), tb = total(b, &cb);
        CHECK(tb == Approx(ta).margin(1e-6));
        CHECK(cb == ca);
        CHECK(cb >= 1);
        CHECK(cb >= used);
        std::vector<int> seen;
        for (int t : b) {
          if (t >= 0) seen.push_back(t);
        }
        std::sort(seen.begin(), seen.end());
        CHECK(std::adjacent_find(seen.begin(), seen.end()) == seen.end());  // each trip once
      }
    }
  }
}
