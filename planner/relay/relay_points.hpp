#pragma once
// Internal to the relay method (docs/relay.md, "Chains"): a chain's relay points moved along the
// zone edges they lie on, to where the routes through them are shortest.

#include "planner/core/scenario.hpp"
#include "planner/pdp/solution.hpp"

namespace relayfleet::relay {

/// Moves each relay point of `problem` that robots of two zones meet at, on an edge those zones
/// share, along the part of that edge a handoff may use (handoff_span, kHandoffClearance) to the
/// point that minimises the length of the routes through it, with the solution's routes as they
/// are; a move is kept only when it shortens them and keeps each route's range and the timing
/// across robots (timed_ok). The requests that start or end there move with it. Returns the
/// number of points moved; nothing changes without zones.
int place_relay_points(const Scenario& scenario, pdp::Problem* problem, pdp::Solution* solution);

}  // namespace relayfleet::relay
