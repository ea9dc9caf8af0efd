#pragma once
// Checks of the general form (docs/design.md §1) made on a plan's timelines alone, for the
// methods' tests: pickups at origins, load within each robot's capacity at every moment, each
// robot at its own speed and finishing at its end, predictions that are the sum of the legs.
// Kept apart from the validator so that a method's test holds whatever the validator checks.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// Every way `plan` breaks the general form, one line each ("robot 1 ends at (3, 4), not at its
/// end (0, 0)"); empty when it keeps it. Packages in plan.unserved must not be delivered; every
/// other package is picked up at its origin first (relay -1, at origin_of(k)) and delivered once
/// at its goal; no handoffs; the load never exceeds capacity_of(m); every action starts where
/// and when the previous one ended; a travel of d m takes at least d / speed_of(m) s; a robot
/// with an end finishes there; no robot travels beyond its range or delivers after the
/// deadline; predicted distances are the sums of the legs. With Handoffs::kAtTransferPoints a
/// package may also be deposited once at a relay (at a transfer point, when the scenario lists
/// some) and picked up there by another robot after the deposit ends.
enum class Handoffs { kNone, kAtTransferPoints };
std::vector<std::string> general_form_problems(const Scenario& scenario, const Plan& plan,
                                               Handoffs handoffs = Handoffs::kNone);

/// A small general scenario in a 40 m x 40 m square drawn from `seed`: 6-12 packages at a few
/// origins (some shared), sizes 1-3, 3-5 robots with capacities 3-6 and speeds 0.5-2 m/s, each
/// with an end, and no depot when `no_depot`.
Scenario general_scenario(std::uint64_t seed, bool no_depot);

}  // namespace relayfleet::testing
