#pragma once
// Static plan check (`relayfleet validate`, docs/design.md §8; the rules in docs/formats.md):
// custody of every package from its origin, capacity by size, relay order, time order, service
// durations, each robot's speed and end, transfer points, leg chaining, predictions and the
// operating limits (zones, ranges, deadline). Violations are data.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::check {

struct Violation {
  std::string kind;    // short code, e.g. "over-capacity", "wrong-goal", "wrong-origin",
                       // "missed-end", "off-transfer-point", "prediction", "zone", "range", "late"
  int robot = -1;      // -1 = not about one robot
  int action = -1;     // index into the robot's actions, -1 = none
  int package = -1;    // -1 = not about one package
  std::string message; // one readable sentence
};

struct ValidationOptions {
  double position_tolerance = 1e-6;  // m, how far a service may be from where it belongs
  double time_tolerance = 1e-6;      // s, slack on time order and durations
  double distance_tolerance = 1e-6;  // relative, predicted versus recomputed distances
};

/// Every violation of the plan against the scenario; empty when the plan is sound.
std::vector<Violation> validate_plan(const Scenario& scenario, const Plan& plan,
                                     const ValidationOptions& options = {});

}  // namespace relayfleet::check
