#pragma once
// Virtual zones for the relay method (docs/relay.md, "Virtual zones"): without zones but with
// ranges, robots are grouped around sites and each group works a power cell of its site, so
// that robots work near where they start and hand packages on instead of driving to the depot.

#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::relay {

/// Groups of robots around sites: robot starts clustered into `k` groups by Lloyd's k-means,
/// seeded with the robots at evenly spaced ranks of their distance from the depot (so the result
/// depends on nothing else). Sites are the groups' mean starts; groups are never empty.
struct RobotGroups {
  std::vector<Vec2> sites;                // m
  std::vector<std::vector<int>> robots;   // per site, increasing
};
RobotGroups group_robots(const Scenario& scenario, int k);

/// The power cells of the sites with weights `weights` (m^2, one per site) clipped to the
/// workspace: the cell of site i is where |x - s_i|^2 - w_i is least; each holds its group's
/// robots. Sites whose cell is empty (or has no area) are dropped with their robots. With zero
/// weights these are the sites' Voronoi cells.
std::vector<Zone> power_zones(const Scenario& scenario, const RobotGroups& groups,
                              const std::vector<double>& weights);

/// One group per distinct robot start (robots sharing a start share a group), in robot order.
RobotGroups each_robot(const Scenario& scenario);

}  // namespace relayfleet::relay
