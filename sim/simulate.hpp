#pragma once
// The simulator's entry point (docs/design.md §5): a plan executed in a time-stepped Box2D world.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/config.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim {

/// Executes every robot's timeline of `plan` on `scenario` (docs/design.md §5). Capacity by size,
/// presence of packages, custody, origins, goals, service places, transfer points and robot ends
/// are enforced, and so are the
/// operating limits (§9: a robot whose odometer reaches its range stops and abandons the rest of
/// its timeline; leaving its zone and delivering late are reported): each breach is a
/// "violation" event and the run continues where it can; a deadlock or the time limit
/// (time_limit_factor x the plan's last planned time + 600 s) ends it.
///
/// How time advances (docs/simulator.md "Stepping"): with robot-robot contacts off, no
/// acceleration limit and every travel clear of the walls, robots move along straight legs at
/// their own speeds and time goes straight from one event (arrival, service end, hand-over,
/// empty battery, zone crossing, pose sample) to the next (steps_by_events); otherwise, or with
/// config.fixed_steps, Box2D is stepped every config.dt seconds while anyone travels, and time
/// jumps to the next event while no one does.
///
/// With a `sink`, events and pose samples go to it in the log's order as soon as they are final
/// and the returned log has no poses (a long mission's poses never pile up in memory); its events
/// and summary are there either way. Deterministic: the same inputs give the same log, bit for
/// bit. The log's hashes are left 0 for the caller to fill.
/// Preconditions: find_scenario_problems(scenario) is empty, config.dt > 0,
/// config.trajectory_rate > 0.
/// Where a run's wall-clock time went, for benchmarks (never part of a log).
struct SimTiming {
  double box2d_seconds = 0.0;  // s inside Box2D's b2World::Step (0 for event-driven runs)
  long long box2d_steps = 0;
};

SimLog simulate(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                LogSink* sink = nullptr, SimTiming* timing = nullptr);

/// True when simulate() advances `plan` event to event rather than stepping Box2D.
bool steps_by_events(const Scenario& scenario, const Plan& plan, const SimConfig& config);

}  // namespace relayfleet::sim
