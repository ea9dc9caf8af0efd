#pragma once
// Times a plan's actions by list scheduling (docs/design.md §3.7): every robot starts at its start
// position at time 0, travels at full speed, serves for the service time, and a pickup at a relay
// waits until every package it takes has been deposited there. Used to time plans built as bare
// action lists (the relay method) and plans trimmed to the operating limits.

#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::schedule {

/// The timelines of `skeleton` (one per robot, indexed by robot) with every action's times set:
/// travel, pickup, deposit and deliver actions are kept in order with their targets, packages
/// and relays; wait actions are dropped and made anew before relay pickups that must wait;
/// zero-length travel is dropped. A relay pickup of package k becomes ready once k's latest
/// deposit (in schedule order) was at that relay. Throws std::logic_error when some pickup can
/// never become ready (a package never deposited there, or robots waiting on each other).
std::vector<Timeline> retime(const Scenario& scenario, const std::vector<Timeline>& skeleton);

}  // namespace relayfleet::schedule
