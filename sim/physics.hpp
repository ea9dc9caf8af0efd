#pragma once
// The Box2D world behind a relayfleet-typed interface (docs/design.md §5). This header and physics.cpp
// are the only places that know Box2D: the rest of sim/ speaks Vec2 and robot indices.

#include <memory>
#include <vector>

#include "planner/geometry/vec2.hpp"
#include "sim/bodies.hpp"

namespace relayfleet::sim {

struct PhysicsOptions {
  double robot_radius = 0.3;      // m, circle body of every robot
  bool robot_collisions = false;  // robots collide with each other (walls always collide)
  int velocity_iterations = 4;    // Box2D contact solver iterations; few contacts, so few suffice
  int position_iterations = 2;
};

/// A robot's body began to touch a solid during a step.
struct WallContact {
  int robot = -1;
  int solid = -1;  // index into the solids given to Physics
  Vec2 point;      // m, where they touch (Box2D's contact point)
};

/// A zero-gravity world with one dynamic circle per robot inside a static boundary loop, and a
/// static loop around each solid (docs/simulator.md "Obstacles").
/// Robots are driven by velocity; the positions Box2D computes are the simulation's truth.
class Physics : public Bodies {
 public:
  /// `workspace`: convex polygon (either orientation), m. The wall is pushed outwards by the
  /// robot radius so that robot centres, which the planner treats as points, can reach every
  /// point of the workspace including its boundary. `starts`: one position per robot, m.
  /// `solids`: simple counter-clockwise polygons (m), walls as they are (not grown) that robots
  /// outside them collide with. Throws std::invalid_argument for a solid with fewer than three
  /// vertices at least 1 cm apart.
  Physics(const std::vector<Vec2>& workspace, const std::vector<Vec2>& starts,
          const PhysicsOptions& options, const std::vector<std::vector<Vec2>>& solids = {});
  ~Physics() override;
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  int robots() const;
  /// Commanded velocity, m/s, applied from the next step on. A non-zero velocity wakes the body.
  void set_velocity(int robot, Vec2 velocity) override;
  /// Centre of the robot, m.
  Vec2 position(int robot) const override;
  /// A resting robot holds still and sleeps, so Box2D does no work for it. With robot
  /// collisions on it is also made heavy, so that a robot pushing into it stops instead of
  /// shoving it off its service place.
  void set_resting(int robot, bool resting) override;
  bool resting(int robot) const;
  /// Advances the world by dt seconds (one fixed step).
  void step(double dt);
  /// With robot collisions: the robots whose bodies were awake at the start or at the end of
  /// the last step, in increasing index; nobody else moved (a sleeping body holds still, and
  /// one woken by a contact stays awake to the step's end). Empty without robot collisions.
  const std::vector<int>& awake_in_step() const;
  /// The robot-solid contacts that began in the last step, by robot then solid: one per robot
  /// and solid however many of the solid's edges it touches, again only after it has been clear
  /// of that solid. The workspace's boundary wall reports none.
  const std::vector<WallContact>& wall_contacts() const;
  /// Wall-clock seconds spent in Box2D's b2World::Step so far (for benchmarks).
  double step_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The convex polygon `polygon` grown outwards by `margin` metres (every edge moved out along
/// its normal, neighbouring edges intersected), counter-clockwise. Exposed for tests.
std::vector<Vec2> grow_convex_polygon(const std::vector<Vec2>& polygon, double margin);

}  // namespace relayfleet::sim
