#pragma once
// An exact solver of pickup and delivery without transfers, for tests of small instances: the
// least fleet distance over every assignment of packages to robots and every robot's order of
// pickups and deliveries (each package picked up at its origin and delivered to its goal by one
// robot; the sum of sizes carried never above the robot's capacity; every robot from its start
// to its end when it has one, also a robot that serves nothing). Time, speed, service time and
// operating limits play no part.

#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// The most packages the oracle takes: its table has 4^N * 2N entries per robot.
inline constexpr int kOracleMaxPackages = 8;

/// One stop of a robot's route: the pickup or the delivery of a package.
struct OracleStop {
  int package = -1;
  bool pickup = true;
};

struct PdpOptimum {
  double distance = 0.0;                        // m, the least fleet distance
  std::vector<std::vector<OracleStop>> routes;  // routes[m]: robot m's stops in order
  bool feasible = false;  // false when some package fits no robot (distance is then infinite)
};

/// The exact no-transfer optimum of `scenario` (Euclidean distances, Vec2 distance()).
/// Precondition: at most kOracleMaxPackages packages, find_scenario_problems is empty.
PdpOptimum exact_no_transfer_optimum(const Scenario& scenario);

/// The fleet distance of `routes` driven in `scenario` (start, stops, end), to check a route set.
double routes_distance(const Scenario& scenario,
                       const std::vector<std::vector<OracleStop>>& routes);

}  // namespace relayfleet::testing
