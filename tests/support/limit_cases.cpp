#include "tests/support/limit_cases.hpp"

#include <catch2/catch.hpp>

#include "sim/check.hpp"
#include "sim/simulate.hpp"

#include "planner/schedule/timeline_builder.hpp"
#include "tests/support/scenarios.hpp"

namespace relayfleet::testing {

sim::SimEvent log_event(double t, double t_start, int robot, const char* kind,
                        std::vector<int> packages, int relay) {
  sim::SimEvent e;
  e.t = t;
  e.t_start = t_start;
  e.robot = robot;
  e.kind = kind;
  e.packages = std::move(packages);
  e.relay = relay;
  return e;
}

std::vector<int> undelivered(const Scenario& s, const Plan& p) {
  std::vector<char> done(s.goals.size(), 0);
  for (const auto& t : p.timelines) {
    for (const auto& a : t.actions) {
      if (a.kind != ActionKind::kDeliver) continue;
      for (int k : a.packages) done[k] = 1;
    }
  }
  std::vector<int> out;
  for (int k = 0; k < s.packages(); ++k) {
    if (!done[k]) out.push_back(k);
  }
  return out;
}

int kind_count(const sim::SimLog& log, const std::string& violation) {
  const auto it = log.summary.violation_kinds.find(violation);
  return it == log.summary.violation_kinds.end() ? 0 : it->second;
}

std::string violations_text(const sim::SimLog& log) {
  std::string out;
  for (const auto& e : log.events) {
    if (e.kind == "violation") out += e.violation + ": " + e.message + "\n";
  }
  return out;
}

void check_simulates_as_planned(const Scenario& s, const Plan& plan, double dt) {
  sim::SimConfig config;
  config.dt = dt;
  const sim::SimLog log = sim::simulate(s, plan, config);
  INFO(violations_text(log));
  CHECK(log.summary.violations == 0);
  CHECK(log.summary.undelivered == static_cast<int>(plan.unserved.size()));
  CHECK(sim::check_run(plan, log.summary).passed);
}

Plan hand_plan(const Scenario& s, std::vector<Timeline> timelines, std::vector<Vec2> relays) {
  Plan p;
  p.method = "hand";
  p.timelines = std::move(timelines);
  p.relays = std::move(relays);
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

LimitCase direct_trip() {
  LimitCase c;
  c.scenario = hand_scenario(rectangle(100, 40), {10, 20}, {{90, 20}}, {{0, 20}}, 1);
  const Scenario& s = c.scenario;
  schedule::TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.travel(s.depot);
  tb.service(ActionKind::kPickup, {0});
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  c.plan = hand_plan(s, {tb.take()});
  return c;
}

LimitCase zone_detour(int detours) {
  LimitCase c;
  c.scenario = hand_scenario(rectangle(100, 40), {10, 20}, {{40, 20}}, {{5, 5}, {90, 20}}, 1);
  Scenario& s = c.scenario;
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {Zone{{{0, 0}, {50, 0}, {50, 40}, {0, 40}}, {0}},
             Zone{{{50, 0}, {100, 0}, {100, 40}, {50, 40}}, {1}}};
  schedule::TimelineBuilder tb(0, s.robots[0], s.speed, s.service_time);
  tb.travel(s.depot);
  tb.service(ActionKind::kPickup, {0});
  for (int i = 0; i < detours; ++i) {
    tb.travel({60, 20});
    tb.travel({30, 20});
  }
  tb.travel(s.goals[0]);
  tb.service(ActionKind::kDeliver, {0});
  schedule::TimelineBuilder idle(1, s.robots[1], s.speed, s.service_time);
  c.plan = hand_plan(s, {tb.take(), idle.take()});
  return c;
}

Scenario split_zones() {
  Scenario s = hand_scenario(rectangle(100, 20), {10, 10}, {{20, 5}, {70, 10}, {40, 15}, {90, 10}},
                             {{5, 5}, {30, 18}, {80, 10}}, 2);
  s.zone_kind = ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 20}, {0, 20}}, {0, 1}},
             {{{50, 0}, {100, 0}, {100, 20}, {50, 20}}, {2}}};
  return s;
}

}  // namespace relayfleet::testing
