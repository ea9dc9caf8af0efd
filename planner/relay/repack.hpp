#pragma once
// Direct trips packed onto fewer robots (docs/relay.md, "Repacked trips"): under a deadline or
// ranges, every robot called in costs its drive to the depot; packing the same trips tighter
// can meet the limits with fewer robots.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::relay {

/// The trips of a direct plan (every robot's timeline a sequence of depot pickups each followed
/// by its deliveries) packed onto u robots, for every u: the u robots nearest the depot, trips
/// spread longest first onto the robot that is free earliest, then single moves and swaps of
/// trips that lower the latest finish, each robot's trip with the longest return leg last
/// (open). Returns the shortest packing within the deadline and every range, or the plan
/// unchanged when it is not direct or no packing is shorter.
Plan repack_trips(const Scenario& scenario, const Plan& direct);

}  // namespace relayfleet::relay
