// The direct-reach test and the certificate built on it: hand cases whose numbers and reasons
// are worked out by hand, and the definitions checked robot by robot on the limit worlds.

#include <algorithm>
#include <catch2/catch.hpp>

#include "planner/io/world_yaml.hpp"
#include "planner/limits/certificate.hpp"
#include "planner/limits/reach.hpp"
#include "planner/world/world.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::limits::direct_reach;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

TEST_CASE("reach: a goal beyond every range needs a handoff, and the best placed robot is named",
          "[limits][bounds]") {
  // Robot 0 waits at the depot with 60 m, robot 1 starts 70 m out with 60 m. Goal 2 is 90 m
  // out: robot 0 would need 90 m (30 short), robot 1 160 m (100 short).
  Scenario s = hand_scenario(rectangle(100, 20), {0, 10}, {{10, 10}, {20, 10}, {90, 10}},
                             {{0, 10}, {70, 10}}, 1);
  s.range = {60, 60};
  REQUIRE(find_scenario_problems(s).empty());
  const auto reach = direct_reach(s);
  REQUIRE(reach.size() == 3);
  for (int k : {0, 1}) {
    CHECK(reach[k].alone);
    CHECK_FALSE(reach[k].needs_handoff);
    CHECK(reach[k].reason.empty());
    CHECK(reach[k].best_robot == 0);
  }
  CHECK(reach[2].needs_handoff);
  CHECK_FALSE(reach[2].alone);
  CHECK(reach[2].best_robot == 0);
  CHECK(reach[2].needed == Approx(90.0));
  CHECK(reach[2].available == 60.0);
  CHECK(reach[2].reason ==
        "goal 2 is 90 m from the depot; robot 0, the best placed, would need at least 90 m of its "
        "60 m range to deliver it without a handoff");
  CHECK(limits::packages_needing_handoff(reach) == std::vector<int>{2});

  const limits::LimitCertificate c = limits::certify_limits(s);
  CHECK(c.packages == 3);
  CHECK(c.needing_handoff == std::vector<int>{2});
  CHECK(c.reasons == std::vector<std::string>{reach[2].reason});
  CHECK(c.handoff_share() == Approx(1.0 / 3.0));
  CHECK(c.zone_problems.empty());
  REQUIRE(c.has_range);
  // needed 10 + 20 + 90; R = 90; carriable (60 + 90 - 0) / 2 + (60 + 90 - 70) / 2 = 115.
  CHECK(c.range_budget.needed == Approx(120.0));
  CHECK(c.range_budget.carriable == Approx(115.0));
  CHECK(limits::certify_limits(s, 0).reasons.empty());  // the count is kept, the reasons not
}

TEST_CASE("reach: the robot with the most range to spare is the best placed, not the nearest",
          "[limits][bounds]") {
  // Goal 100 m from the depot. Robot 0 at the depot has 50 m (50 short); robot 1, 30 m out,
  // has 110 m for its 130 m trip (20 short): robot 1 is named. With 130 m it delivers alone.
  Scenario s = hand_scenario(rectangle(200, 20), {50, 10}, {{150, 10}}, {{50, 10}, {20, 10}}, 1);
  s.range = {50, 110};
  auto reach = direct_reach(s);
  CHECK(reach[0].needs_handoff);
  CHECK(reach[0].best_robot == 1);
  CHECK(reach[0].needed == Approx(130.0));
  CHECK(reach[0].reason ==
        "goal 0 is 100 m from the depot; robot 1, the best placed, would need at least 130 m of "
        "its 110 m range to deliver it without a handoff");
  s.range = {50, 130};  // exactly enough
  reach = direct_reach(s);
  CHECK(reach[0].alone);
  CHECK_FALSE(reach[0].needs_handoff);
  CHECK(reach[0].reason.empty());
  CHECK_FALSE(limits::can_deliver_alone(s, 0, 0, false));
  CHECK(limits::can_deliver_alone(s, 1, 0, false));
}

TEST_CASE("reach: the drive back counts only when asked, and never as a handoff",
          "[limits][bounds]") {
  const Vec2 start{1, 2}, depot{11, 7}, goal{37, 3};
  Scenario s = hand_scenario(rectangle(40, 10), depot, {goal}, {start}, 1);
  const double one_way = distance(start, depot) + distance(depot, goal);  // 37.5 m
  s.range = {one_way};
  const auto there = direct_reach(s, false);
  CHECK(there[0].alone);
  CHECK(there[0].reason.empty());
  CHECK(limits::can_deliver_alone(s, 0, 0, false));
  const auto back = direct_reach(s, true);
  CHECK_FALSE(back[0].alone);
  CHECK_FALSE(back[0].needs_handoff);  // a handoff would not bring the robot back either
  CHECK_FALSE(limits::can_deliver_alone(s, 0, 0, true));
  // 37.5 m out plus 26.3 m back.
  CHECK(back[0].reason ==
        "goal 0 is 26 m from the depot; robot 0, the best placed, would need at least 64 m of its "
        "37 m range to deliver it and drive back to the depot");
  CHECK(limits::certify_limits(s).needing_handoff.empty());
}

TEST_CASE("reach: a deadline no robot with the range can meet, and one met exactly",
          "[limits][bounds]") {
  // One robot at the depot, goals 30 m east and west, 1.5 m/s, 2 s service: either delivery
  // alone ends at 2 + 20 + 2 = 24 s.
  Scenario s = hand_scenario(rectangle(60, 10), {30, 5}, {{60, 5}, {0, 5}}, {{30, 5}}, 1);
  s.deadline = 24.0;
  for (const auto& r : direct_reach(s)) CHECK(r.alone);
  s.deadline = 23.0;
  const auto reach = direct_reach(s);
  for (const auto& r : reach) {
    CHECK_FALSE(r.alone);
    CHECK_FALSE(r.needs_handoff);  // a handoff cannot make a package faster than its direct trip
  }
  CHECK(reach[1].reason ==
        "goal 1 is 30 m from the depot; the earliest a robot with the range for it can deliver it "
        "is 24.0 s (robot 0), after the deadline of 23.0 s");
  CHECK(limits::certify_limits(s).needing_handoff.empty());
  // The drive back is reported before the deadline: 40 m cover the 30 m out, not the way back.
  s.range = {40};
  s.deadline = 30.0;
  CHECK_FALSE(direct_reach(s, true)[0].alone);
  CHECK_THAT(direct_reach(s, true)[0].reason, Catch::Contains("drive back"));
}

TEST_CASE("reach: a goal outside every zone that holds the depot needs a handoff",
          "[limits][bounds]") {
  // Two zones split at x = 50; robots 0 and 1 share the depot's zone, robot 2 has the other.
  const Scenario s = relayfleet::testing::split_zones();
  REQUIRE(find_scenario_problems(s).empty());
  CHECK(limits::may_serve(s, 0, 0));
  CHECK(limits::may_serve(s, 1, 2));
  CHECK_FALSE(limits::may_serve(s, 0, 1));
  CHECK_FALSE(limits::may_serve(s, 2, 1));  // its zone holds the goal, not the depot
  const auto reach = direct_reach(s);
  CHECK(limits::packages_needing_handoff(reach) == std::vector<int>{1, 3});
  CHECK(reach[1].best_robot == -1);
  CHECK(reach[1].reason ==
        "goal 1 lies in no zone that also holds the depot: it needs a handoff between zones");
  CHECK(reach[0].alone);
  CHECK(reach[2].alone);
  CHECK_FALSE(limits::can_deliver_alone(s, 2, 3, false));
}

TEST_CASE("reach: without limits every package is reached, as with one zone and no range",
          "[limits][bounds]") {
  Scenario s = hand_scenario(rectangle(100, 50), {10, 25}, {{90, 40}, {50, 5}, {95, 45}},
                             {{0, 0}, {60, 30}}, 2);
  REQUIRE_FALSE(s.has_limits());
  Scenario zoned = s;
  zoned.zone_kind = ZoneKind::kPolygons;
  zoned.zones = {{s.workspace, {0, 1}}};
  zoned.range = {kUnlimited, kUnlimited};
  const auto plain = direct_reach(s, true);
  const auto general = direct_reach(zoned, true);
  REQUIRE(plain.size() == general.size());
  for (std::size_t k = 0; k < plain.size(); ++k) {
    CHECK(plain[k].alone);
    CHECK(plain[k].reason.empty());
    CHECK(plain[k].available == kUnlimited);
    CHECK(plain[k].best_robot == general[k].best_robot);
    CHECK(plain[k].needed == general[k].needed);
    CHECK(general[k].alone);
  }
  const auto c = limits::certify_limits(s);
  CHECK(c.needing_handoff.empty());
  CHECK_FALSE(c.has_range);
}

TEST_CASE("reach: a limit counts as met within its slack, and kUnlimited always",
          "[limits][bounds]") {
  CHECK(limits::within_limit(100.0, 100.0));
  CHECK(limits::within_limit(100.0 + 0.5e-7, 100.0));
  CHECK_FALSE(limits::within_limit(100.0 + 1e-6, 100.0));
  CHECK(limits::within_limit(0.5 + 0.5e-9, 0.5));  // the slack is at least kLimitSlack
  CHECK(limits::within_limit(1e300, kUnlimited));
}

TEST_CASE("reach: on the limit worlds the test matches its definition robot by robot",
          "[limits][bounds]") {
  int reached = 0, handoffs = 0, late_or_back = 0;
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    for (std::uint64_t seed : {1, 2}) {
      const Scenario s = world::sample_scenario(w, seed);
      INFO(file << " seed " << seed);
      for (bool ret : {false, true}) {
        const auto reach = direct_reach(s, ret);
        REQUIRE(static_cast<int>(reach.size()) == s.packages());
        for (int k = 0; k < s.packages(); ++k) {
          bool alone = false, one_way = false;
          for (int m = 0; m < s.fleet_size(); ++m) {
            alone = alone || limits::can_deliver_alone(s, m, k, ret);
            const double trip = distance(s.robots[m], s.depot) + distance(s.depot, s.goals[k]);
            one_way = one_way ||
                      (limits::may_serve(s, m, k) && limits::within_limit(trip, s.range_of(m)));
          }
          CHECK(reach[k].alone == alone);
          CHECK(reach[k].needs_handoff == !one_way);
          CHECK(reach[k].reason.empty() == alone);
          reached += alone;
          handoffs += !one_way;
          late_or_back += one_way && !alone;
        }
        if (ret) continue;
        const auto c = limits::certify_limits(s);
        CHECK(c.needing_handoff == limits::packages_needing_handoff(reach));
        for (std::size_t i = 0; i < c.reasons.size(); ++i) {
          CHECK(c.reasons[i] == reach[c.needing_handoff[i]].reason);
        }
      }
    }
  }
  // Every kind of answer occurs, so the comparison above is not vacuous.
  CHECK(reached > 0);
  CHECK(handoffs > 0);
  CHECK(late_or_back > 0);
}
