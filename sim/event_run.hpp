#pragma once
// The event-driven simulation loop (docs/simulator.md "Stepping"): with robot-robot contacts off,
// no acceleration limit and no travel that meets a wall, every robot moves along straight legs at
// its own speed, so the loop advances time straight to the next arrival, service end,
// hand-over, empty battery, zone crossing or pose sample, without an integrator.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/config.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim {

/// As simulate(), for a run that steps_by_events(): config.collisions off,
/// config.max_acceleration <= 0, every travel clear of every wall. `config` is the run's
/// (run_config: its robot_radius is the body's). `sink` may be null (poses kept in the log).
SimLog simulate_events(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                       LogSink* sink);

}  // namespace relayfleet::sim
