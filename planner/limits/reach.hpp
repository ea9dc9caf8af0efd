#pragma once
// The direct-reach test (docs/design.md §9): which robot can deliver a package alone, straight
// from its start through the package's origin (the depot unless it has one) and on to its end
// when it has one, within its zone, capacity, range and the deadline at its own speed; a certificate
// that a package cannot be delivered by any plan without handoffs; and why, in the words every
// caller reports (the bound certificate and the direct baselines alike). A scenario without
// limits is the general case with one zone holding every robot and no range or deadline.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::limits {

/// Relative slack under which a range (m) or deadline (s) still counts as met: absorbs the
/// rounding of sums taken in different orders, far below the breach check's tolerance.
inline constexpr double kLimitSlack = 1e-9;

/// True when `used` (m or s) is within `limit` up to kLimitSlack; always true for kUnlimited.
bool within_limit(double used, double limit);

/// True when robot m may pick up package k at its origin and deliver it at its goal: both lie in
/// its zone (always true without zones) and the package's size is within its capacity.
bool may_serve(const Scenario& scenario, int robot, int package);

/// The drive (m) robot m makes from `from` after its last delivery: to its end when it has one,
/// else back to the depot when `return_to_depot` and there is a depot, else none.
double final_drive(const Scenario& scenario, int robot, Vec2 from, bool return_to_depot);

/// True when robot m, straight from its start, can deliver package k alone within its zone, its
/// capacity, its range (with its final_drive) and the deadline.
bool can_deliver_alone(const Scenario& scenario, int robot, int package, bool return_to_depot);

/// Amounts as the limit reasons write them: "90 m" (whole metres), "24.0 s" (tenths).
std::string metres_text(double m);
std::string seconds_text(double s);

/// What the direct-reach test says about one package.
struct PackageReach {
  bool needs_handoff = false;  // no robot may take it from its origin to its goal alone within
                               // its zone, capacity and range (with the drive to its end, never
                               // the drive back): no direct plan delivers it
  bool alone = false;          // some robot can_deliver_alone (zone, range, drive back, deadline)
  int best_robot = -1;         // of the robots that may serve it, the one with the most range to
                               // spare on the direct trip (-1: none may)
  double needed = 0.0;         // m, |p_m - o_k| + |o_k - g_k| (+ |g_k - e_m|) for best_robot
  double available = 0.0;      // m, that robot's range (kUnlimited when none)
  std::string reason;          // why no robot can deliver it alone ("" when one can): the
                               // handoff reason first, then the drive back, then the deadline
  ReasonKind reason_kind = ReasonKind::kNone;  // what `reason` is about: zone, range or deadline
};

/// The test for every package: package k needs a handoff when no robot may_serve it, or when
/// every robot allowed to serve it would need more than its range for the direct trip
/// |p_m - o_k| + |o_k - g_k| (+ |g_k - e_m| for a robot with an end; by the triangle inequality
/// no route of that robot through o_k and g_k is shorter). `return_to_depot` adds the drive back to
/// `alone` and `reason`, never to `needs_handoff`. Each reason names the goal, robot and amount.
std::vector<PackageReach> direct_reach(const Scenario& scenario, bool return_to_depot = false);

/// The packages that need a handoff, increasing.
std::vector<int> packages_needing_handoff(const std::vector<PackageReach>& reach);

}  // namespace relayfleet::limits
