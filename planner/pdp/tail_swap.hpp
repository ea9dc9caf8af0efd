#pragma once
// Internal to the pdp method (docs/pdp.md, "Local search"): 2-opt* between two routes at points
// where both robots are empty. Route a keeps its stops up to its cut and takes b's after b's cut,
// and the other way round; each part keeps its pickups before its deliveries. With an empty
// route this hands a robot's last trips to a robot that was idle, the move that trades a drive
// back to a shared origin for another robot's drive there.

#include "planner/pdp/solution.hpp"

namespace relayfleet::pdp {

/// Applies the best tail swap between route a and route b (a != b) that shortens the plan by
/// more than 1e-9 m within every limit: capacities, zones, ranges and the deadline. Returns the
/// distance saved (m), 0 when no swap helps.
double tail_swap(const Problem& problem, int a, int b, Solution* solution);

}  // namespace relayfleet::pdp
