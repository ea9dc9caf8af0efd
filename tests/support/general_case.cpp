#include "tests/support/general_case.hpp"

#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "tests/support/scenarios.hpp"

namespace relayfleet::testing {

Scenario general_scenario() {
  Scenario s;
  s.workspace = rectangle(20.0, 20.0);
  s.has_depot = false;
  s.goals = {{15, 5}, {15, 5}, {5, 15}};
  s.origins = {{5, 5}, {5, 5}, {10, 15}};
  s.sizes = {2, 2, 1};
  s.robots = {{2, 2}, {18, 2}, {18, 18}};
  s.capacity = 3;
  s.capacities = {3, 2, 2};
  s.speed = 1.0;
  s.speeds = {1.0, 0.5, 1.0};
  s.ends = {Vec2{2, 18}, std::nullopt, Vec2{18, 18}};
  s.transfer_points = {{10, 10}, {14, 14}};
  s.service_time = 1.0;
  s.world = "general-case";
  return s;
}

Plan general_plan(const Scenario& s) {
  using K = ActionKind;
  std::vector<Timeline> skeleton(3);
  for (int m = 0; m < 3; ++m) skeleton[m].robot = m;
  skeleton[0].actions = {make_action(K::kTravel, {5, 5}),  make_action(K::kPickup, {5, 5}, {0}),
                         make_action(K::kTravel, {15, 5}), make_action(K::kDeliver, {15, 5}, {0}),
                         make_action(K::kTravel, {5, 5}),  make_action(K::kPickup, {5, 5}, {1}),
                         make_action(K::kTravel, {15, 5}), make_action(K::kDeliver, {15, 5}, {1}),
                         make_action(K::kTravel, {2, 18})};
  skeleton[1].actions = {make_action(K::kTravel, {10, 10}),
                         make_action(K::kPickup, {10, 10}, {2}, 0),
                         make_action(K::kTravel, {5, 15}), make_action(K::kDeliver, {5, 15}, {2})};
  skeleton[2].actions = {make_action(K::kTravel, {10, 15}), make_action(K::kPickup, {10, 15}, {2}),
                         make_action(K::kTravel, {10, 10}),
                         make_action(K::kDeposit, {10, 10}, {2}, 0),
                         make_action(K::kTravel, {18, 18})};
  Plan p;
  p.method = "hand";
  p.relays = {{10, 10}};
  p.timelines = schedule::retime(s, skeleton);
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

}  // namespace relayfleet::testing
