#pragma once
// Internal to the pdp method (docs/pdp.md, "Local search"): 2-opt within one route, reversing a
// stretch of stops that holds no request's pickup and delivery both (so every pickup stays
// before its delivery), when the loads on the reversed stretch fit the capacity.

#include "planner/pdp/route.hpp"

namespace relayfleet::pdp {

/// Reverses the stretch that shortens the route most, repeatedly, until none shortens it by
/// more than 1e-9 m within the limits; stretches of at most `max_length` stops. Returns the
/// distance saved (m, >= 0).
double two_opt(const Problem& problem, int max_length, Route* route);

}  // namespace relayfleet::pdp
