// List-scheduled timing of bare action lists (planner/schedule/retime.hpp).

#include <catch2/catch.hpp>

#include <stdexcept>

#include "planner/schedule/retime.hpp"
#include "planner/vcst/vcst.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

TEST_CASE("retime gives a timed vcst-rcp plan its own times again", "[retime]") {
  for (const Scenario& s : testing::sampled_scenarios(1, 3)) {
    const Plan plan = vcst::plan_vcst(s, vcst::Variant::kRcp, {});
    auto skeleton = plan.timelines;
    for (auto& tl : skeleton) {
      for (auto& a : tl.actions) a.t_start = a.t_end = -1.0;  // times must not be read
    }
    const auto timed = schedule::retime(s, skeleton);
    REQUIRE(timed.size() == plan.timelines.size());
    for (std::size_t r = 0; r < timed.size(); ++r) {
      INFO(s.world << " robot " << r);
      REQUIRE(timed[r].actions.size() == plan.timelines[r].actions.size());
      for (std::size_t i = 0; i < timed[r].actions.size(); ++i) {
        const Action& a = timed[r].actions[i];
        const Action& b = plan.timelines[r].actions[i];
        CHECK(a.kind == b.kind);
        CHECK(a.t_start == Approx(b.t_start).margin(1e-9));
        CHECK(a.t_end == Approx(b.t_end).margin(1e-9));
      }
    }
  }
}

TEST_CASE("retime makes a pickup wait for the deposit of another robot", "[retime]") {
  // Robot 0 brings package 0 from the depot to a relay at (10, 0); robot 1 takes it to the goal.
  Scenario s = testing::hand_scenario(testing::rectangle(30, 10), {0, 0}, {{20, 0}},
                                      {{0, 0}, {10, 0}}, 1, 1.0, 2.0);
  const Vec2 h{10, 0};
  std::vector<Timeline> sk(2);
  sk[0].robot = 0;
  sk[0].actions = {make_action(ActionKind::kPickup, {0, 0}, {0}), make_action(ActionKind::kTravel, h),
                   make_action(ActionKind::kDeposit, h, {0}, 0)};
  sk[1].robot = 1;
  sk[1].actions = {make_action(ActionKind::kWait, h, {0}, 0), make_action(ActionKind::kPickup, h, {0}, 0),
                   make_action(ActionKind::kTravel, {20, 0}), make_action(ActionKind::kDeliver, {20, 0}, {0})};
  const auto t = schedule::retime(s, sk);
  REQUIRE(t[0].actions.size() == 3);
  CHECK(t[0].actions[2].t_end == Approx(14.0));  // 2 s pickup, 10 s drive, 2 s deposit
  REQUIRE(t[1].actions.size() == 4);             // the wait is made anew
  CHECK(t[1].actions[0].kind == ActionKind::kWait);
  CHECK(t[1].actions[0].t_end == Approx(14.0));
  CHECK(t[1].actions[1].t_start == Approx(14.0));
  CHECK(t[1].actions[3].t_end == Approx(28.0));  // pickup 2 s, 10 s drive, delivery 2 s
}

TEST_CASE("retime refuses a pickup that can never be served", "[retime]") {
  Scenario s = testing::hand_scenario(testing::rectangle(30, 10), {0, 0}, {{20, 0}},
                                      {{0, 0}, {10, 0}}, 1, 1.0, 2.0);
  std::vector<Timeline> sk(2);
  sk[0].robot = 0;
  sk[1].robot = 1;
  sk[1].actions = {make_action(ActionKind::kPickup, {10, 0}, {0}, 0)};
  CHECK_THROWS_AS(schedule::retime(s, sk), std::logic_error);
}
