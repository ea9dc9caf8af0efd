#pragma once
// Hand cases with operating limits (docs/design.md §9), shared by the validator and simulator
// tests: small scenarios written inline with the plans that break or just meet a limit.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/log.hpp"

namespace relayfleet::testing {

/// A plan named "hand" with the given timelines and relays and its predictions.
Plan hand_plan(const Scenario& s, std::vector<Timeline> timelines, std::vector<Vec2> relays = {});

/// A log event written by hand: `kind` at time t (s) after starting at t_start, by `robot`,
/// moving `packages`, at `relay` (-1 = none).
sim::SimEvent log_event(double t, double t_start, int robot, const char* kind,
                        std::vector<int> packages, int relay = -1);

/// The packages no delivery action of the plan delivers, increasing (what it must list as
/// unserved).
std::vector<int> undelivered(const Scenario& s, const Plan& p);

/// How many violations of that kind the simulation counted.
int kind_count(const sim::SimLog& log, const std::string& violation);

/// Every violation event of the log, one "kind: message" line each (for INFO).
std::string violations_text(const sim::SimLog& log);

/// Simulates the plan at fixed steps of `dt` s and checks (Catch CHECKs) that it runs with no
/// violation, delivers every package it does not list as unserved, and passes its check.
void check_simulates_as_planned(const Scenario& s, const Plan& plan, double dt);

/// A scenario and a plan for it.
struct LimitCase {
  Scenario scenario;
  Plan plan;
};

/// One robot at (0, 20) in a 100 x 40 m rectangle fetches package 0 at the depot (10, 20) and
/// takes it to (90, 20): 10 m, a 2 s pickup, 80 m, a 2 s delivery at 1.5 m/s (makespan 64 s).
/// No limits set.
LimitCase direct_trip();

/// The same rectangle cut into the halves x <= 50 (zone 0: robot 0 at (5, 5), the depot
/// (10, 20) and the goal (40, 20)) and x >= 50 (zone 1: robot 1 at (90, 20), idle). Robot 0
/// fetches the package and, on its way to the goal, goes to (60, 20) and back `detours` times:
/// each detour leaves its zone by 10 m.
LimitCase zone_detour(int detours);

/// A 100 x 20 m rectangle split into zones at x = 50: robots 0 (5, 5) and 1 (30, 18) share the
/// depot's zone 0 with goals 0 (20, 5) and 2 (40, 15); robot 2 (80, 10) has zone 1 with goals
/// 1 (70, 10) and 3 (90, 10). Capacity 2.
Scenario split_zones();

}  // namespace relayfleet::testing
