#pragma once
// A small scenario of the general form written by hand (docs/design.md §1), with a plan made by
// hand for it: packages waiting at their own origins (two at one point, both going to one goal),
// sizes, robots of their own capacity and speed, robot ends and fixed transfer points, one
// package handed over at a transfer point. No method plans this form yet; the validator, the
// simulator and the tampered-plan catalog test on it.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// 20 m x 20 m, no depot, three robots (capacities 3, 2, 2; speeds 1, 0.5, 1 m/s; robots 0 and
/// 2 end at (2, 18) and at their start), three packages (sizes 2, 2, 1; packages 0 and 1 wait
/// at (5, 5) and go to (15, 5)), transfer points (10, 10) and (14, 14), service time 1 s.
Scenario general_scenario();

/// A valid plan of general_scenario(): robot 0 carries packages 0 and 1 one at a time (both do
/// not fit) and drives to its end; robot 2 brings package 2 from its origin to the transfer
/// point (10, 10) and drives home; robot 1 (the slow one) takes it on to its goal. Timed by
/// schedule::retime, predictions by schedule::predict.
Plan general_plan(const Scenario& scenario);

}  // namespace relayfleet::testing
