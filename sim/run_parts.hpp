#pragma once
// What the two simulation loops share (sim/simulate.cpp steps Box2D at a fixed dt, sim/event_run.cpp
// advances straight legs event to event): the time limit and the finished log.

#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/config.hpp"
#include "sim/executor.hpp"
#include "sim/limit_watch.hpp"
#include "sim/log.hpp"
#include "sim/recorder.hpp"

namespace relayfleet::sim {

/// s of simulated time after which a run stops: time_limit_factor x the plan's last planned
/// time + 600 s (docs/simulator.md).
double time_limit(const Plan& plan, const SimConfig& config);

/// The state of every robot at the end of a run that the log needs.
struct RunEnd {
  double t = 0.0;                     // s, the end of the run
  const std::vector<Vec2>* positions = nullptr;  // m, every robot at t
  const std::vector<double>* odometry = nullptr;  // m per robot
  long long steps = 0;                // Box2D steps taken
};

/// Reports what is undelivered, takes the last pose sample, flushes the recorder and builds the
/// log with its summary (hashes left 0).
SimLog finish_log(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                  Executor& executor, Recorder& recorder, const LimitWatch& watch,
                  const RunEnd& end);

/// Robot `robot` used up its range at `at` (m), time t (s): a "battery_exhausted" violation
/// with what it carries (which stays on board), and it stops for good (Executor::abandon).
void stop_out_of_range(Executor& executor, const LimitWatch& watch, int robot, Vec2 at, double t);

/// True when every travel of the plan ends where a robot can be without touching the boundary
/// wall (its robot radius inside `boundary`, the convex workspace or the hull of one that is
/// not, or less): then no leg meets that wall, as the boundary is convex. The obstacles are
/// legs_clear_of_walls' (sim/walls.hpp).
bool travels_clear_of_walls(const Scenario& scenario, const Plan& plan,
                            const std::vector<Vec2>& boundary);

}  // namespace relayfleet::sim
