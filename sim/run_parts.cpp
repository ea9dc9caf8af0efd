#include "sim/run_parts.hpp"

#include <algorithm>

#include "planner/geometry/polygon.hpp"

namespace relayfleet::sim {
namespace {

constexpr double kLimitSlack = 600.0;  // s added to the time limit
// m a travel may end outside the workspace and still keep the robot off the wall, which Box2D
// places the robot radius plus 0.02 m outside it (sim/physics.cpp).
constexpr double kWallClearance = 0.01;

/// The plan's last planned time (s): the end of its last action.
double planned_end(const Plan& plan) {
  double end = plan.predicted.makespan;
  for (double f : plan.predicted.robot_finish) end = std::max(end, f);
  for (const Timeline& tl : plan.timelines) {
    if (!tl.actions.empty()) end = std::max(end, tl.actions.back().t_end);
  }
  return end;
}

}  // namespace

double time_limit(const Plan& plan, const SimConfig& config) {
  return config.time_limit_factor * planned_end(plan) + kLimitSlack;
}

SimLog finish_log(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                  Executor& executor, Recorder& recorder, const LimitWatch& watch,
                  const RunEnd& end) {
  executor.report_missed_ends(end.t);
  executor.report_undelivered(end.t);
  recorder.emit({end.t, end.positions, end.t, end.positions, &executor.custody().loads()}, true);
  recorder.flush_all();

  SimLog log;
  log.method = plan.method;
  log.robots = scenario.fleet_size();
  log.packages = scenario.packages();
  log.config = config;
  log.events = recorder.take_events();
  log.poses = recorder.take_poses();
  SimSummary& s = log.summary;
  s.method = plan.method;
  s.robot_distance = *end.odometry;
  for (double d : *end.odometry) s.fleet_distance += d;
  s.makespan = executor.makespan();
  s.delivered = executor.delivered();
  s.packages = scenario.packages();
  s.violations = executor.violations();
  s.violation_kinds = executor.violation_kinds();
  s.sim_seconds = end.t;
  s.steps = end.steps;
  if (scenario.has_limits()) {
    s.limits = true;
    s.late = executor.late();
    s.undelivered = s.packages - s.delivered;
    if (watch.has_ranges()) {
      for (int r = 0; r < scenario.fleet_size(); ++r) {
        s.range_use.push_back((*end.odometry)[r] / scenario.range_of(r));
      }
    }
  }
  return log;
}

void stop_out_of_range(Executor& executor, const LimitWatch& watch, int robot, Vec2 at, double t) {
  const std::vector<int> load = executor.custody().carried(robot);
  executor.violation(robot, t, "battery_exhausted",
                     watch.exhausted_message(robot, at, t, executor.run(robot).action,
                                             executor.current_action(robot), load),
                     load);
  executor.abandon(robot, t);
}

bool travels_clear_of_walls(const Scenario& scenario, const Plan& plan,
                            const std::vector<Vec2>& boundary) {
  const std::vector<Vec2> workspace = geometry::counter_clockwise(boundary);
  const double margin = kWallClearance;
  for (const Vec2& p : scenario.robots) {
    if (!geometry::convex_contains(workspace, p, margin)) return false;
  }
  for (const Timeline& tl : plan.timelines) {
    for (const Action& a : tl.actions) {
      if (a.kind == ActionKind::kTravel && !geometry::convex_contains(workspace, a.to, margin)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace relayfleet::sim
