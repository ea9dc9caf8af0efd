#pragma once
// The simulator's entry point (docs/design.md §5): a plan executed in a time-stepped Box2D world.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/config.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim {

/// Executes every robot's timeline of `plan` on `scenario` with fixed steps of config.dt
/// seconds, jumping straight to the next event while no robot travels (docs/design.md §5). Capacity,
/// presence of packages, custody, goals and service places are enforced, and so are the
/// operating limits (§9: a robot whose odometer reaches its range stops and abandons the rest of
/// its timeline; leaving its zone and delivering late are reported): each breach is a
/// "violation" event and the run continues where it can; a deadlock or the time limit
/// (time_limit_factor x the plan's last planned time + 600 s) ends it. Deterministic: the same
/// inputs give the same log, bit for bit. The log's hashes are left 0 for the caller to fill.
/// Preconditions: find_scenario_problems(scenario) is empty, config.dt > 0,
/// config.trajectory_rate > 0.
SimLog simulate(const Scenario& scenario, const Plan& plan, const SimConfig& config);

}  // namespace relayfleet::sim
