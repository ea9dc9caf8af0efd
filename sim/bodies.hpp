#pragma once
// Where the robots are, as the executor sees them (docs/design.md §5): the Box2D world when the
// simulator steps it (sim/physics.hpp), or the straight-leg kinematics of the event-driven runs
// (sim/kinematics.hpp). The executor reads positions and says when a robot starts and stops.

#include "planner/geometry/vec2.hpp"

namespace relayfleet::sim {

class Bodies {
 public:
  virtual ~Bodies() = default;
  /// Centre of the robot now, m.
  virtual Vec2 position(int robot) const = 0;
  /// Commanded velocity, m/s (the executor only ever sets zero, to stop a robot).
  virtual void set_velocity(int robot, Vec2 velocity) = 0;
  /// A resting robot holds still (services, waits, finished).
  virtual void set_resting(int robot, bool resting) = 0;
};

}  // namespace relayfleet::sim
