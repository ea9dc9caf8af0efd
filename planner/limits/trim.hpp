#pragma once
// Cuts a plan down to what it can serve within the operating limits (docs/design.md §9,
// docs/method.md "Under operating limits"): every robot stops before its first breach, the
// packages whose journey is cut are taken out of every action and listed as unserved, and the
// rest is re-timed. The simulator then executes the plan as predicted.

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::limits {

/// When `plan` breaks a limit (find_limit_breaches): cuts each breaching robot's timeline
/// before its first breaching action (a travel or service outside its zone, the travel during
/// which its planned distance passes its range, a delivery after the deadline); every package
/// on board at a cut or moved by a cut action is no longer delivered, and is removed from every
/// robot's actions (pickups, deposits, deliveries and waits left with no package are dropped;
/// travel is kept, so every distance only shrinks). The timelines are re-timed by
/// schedule::retime (times only get earlier), repeated until no breach is left; a robot that
/// lost actions drops the travel after its last remaining service. Predictions are
/// recomputed, the dropped packages merged into `unserved` (sorted), an ok status becomes
/// kInfeasible and the reason names the first original breach, how many more there were and
/// how many packages are left unserved. A robot with an end (Scenario::end_of) is cut early
/// enough that it keeps the range to drive from there to its end, and then drives there: a
/// trimmed plan still ends every such robot at its end. Packages picked up at their origins are
/// cut as any other: they stay there, unserved. Returns whether the plan was cut; a plan without
/// limits or breaches is left exactly as it is. Precondition: the plan is consistent (every
/// relay pickup has its deposit, as the validator checks).
bool trim_to_limits(const Scenario& scenario, Plan* plan);

}  // namespace relayfleet::limits
