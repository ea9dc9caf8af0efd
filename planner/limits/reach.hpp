#pragma once
// The direct-reach test (docs/design.md §9): a certificate that a package cannot be delivered
// by any plan without handoffs, and the numbers a person needs to act on it.

#include <string>
#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::limits {

/// What the direct-reach test says about one package.
struct PackageReach {
  bool needs_handoff = false;  // no robot can take it from the depot to its goal alone
  int best_robot = -1;         // the robot needing the least range to do it alone (-1: none may)
  double needed = 0.0;         // m, |p_m - S| + |S - g| for best_robot
  double available = 0.0;      // m, that robot's range (kUnlimited when none)
  std::string reason;          // why it needs a handoff ("" when it does not)
};

/// The test for every package: package k needs a handoff when no single zone holds both the
/// depot and its goal, or when every robot allowed to serve it would need more than its range
/// for the direct trip |p_m - S| + |S - g_k|.
std::vector<PackageReach> direct_reach(const Scenario& scenario);

/// The packages that need a handoff, increasing.
std::vector<int> packages_needing_handoff(const std::vector<PackageReach>& reach);

}  // namespace relayfleet::limits
