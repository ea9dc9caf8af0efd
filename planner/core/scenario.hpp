#pragma once
// One concrete problem instance (docs/design.md §1, scenario keys in §8).

#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/vec2.hpp"

namespace relayfleet {

struct Scenario {
  std::vector<Vec2> workspace;  // convex polygon, counter-clockwise, m
  Vec2 depot;                   // source S holding every package, m
  std::vector<Vec2> goals;      // goals[k] is package k's destination, m
  std::vector<Vec2> robots;     // robots[m] is robot m's start position, m
  int capacity = 1;             // packages a robot carries at once
  double speed = 1.0;           // m/s
  double service_time = 0.0;    // s, for every pickup, deposit and delivery
  std::uint64_t seed = 0;       // the seed the scenario was sampled with (0 if hand-written)
  std::string world;            // name of the world it came from ("" if hand-written)

  int packages() const { return static_cast<int>(goals.size()); }
  int fleet_size() const { return static_cast<int>(robots.size()); }
};

/// One reason a scenario cannot be planned: `key` is the scenario key at fault
/// ("capacity", "goals[3]"), `message` says what was expected.
struct ScenarioProblem {
  std::string key;
  std::string message;
};

/// Every inconsistency of a scenario: capacity < 1, speed <= 0, negative service time,
/// a workspace that is not a convex polygon, no robots, a point outside the workspace,
/// repeated goals. Empty when the scenario is usable.
std::vector<ScenarioProblem> find_scenario_problems(const Scenario& scenario);

}  // namespace relayfleet
