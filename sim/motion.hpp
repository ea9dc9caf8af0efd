#pragma once
// Travel control for one physics step (docs/design.md §5): velocity towards the waypoint at most at
// the robot's speed, optional acceleration limit, and simple local avoidance for runs with
// robot-robot collisions on.

#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::sim {

struct TravelStep {
  Vec2 velocity;           // m/s, command for the step
  bool lands = false;      // without contacts the robot ends the step on its waypoint
  double land_time = 0.0;  // s, when it gets there (valid when lands)
  double carry = 0.0;      // s the travel began before the step (track_leg's `carry`)
};

struct TravelLimits {
  double speed = 1.0;             // m/s, top speed
  double max_acceleration = 0.0;  // m/s^2, 0 = velocity set directly
};

/// One straight travel: from where the robot was when it began (m) to its waypoint (m).
struct Leg {
  Vec2 from;
  Vec2 to;
  double begin = 0.0;  // s, when the travel began
};

/// Exact velocity control for the step [t0, t0 + dt] (s) of a robot at `p` (m) on `leg`: the
/// command that brings it to where a point moving at `speed` (m/s) along the leg since
/// leg.begin is at the step's end, landing on the waypoint at leg.begin + length / speed.
/// Tracking that ideal point, rather than adding v * dt to the last position, keeps Box2D's
/// float rounding (up to half a float ulp per step, the same sign step after step on a straight
/// line) from adding up over a leg. The speed is capped at 1% above `speed`; a capped step does
/// not land. `carry` (s, 0 <= carry <= dt): how long before t0 the leg began while the robot
/// was still finishing the travel before it, on whose waypoint it ended the last step; this
/// step may go that much farther (the cap is raised by (dt + carry) / dt), so back-to-back
/// travels keep full speed through their waypoints.
TravelStep track_leg(const Leg& leg, Vec2 p, double t0, double dt, double speed,
                     double carry = 0.0);

/// Feedback control for runs with an acceleration limit or solid robots.
/// The command for the step [t0, t0 + dt] (s) of a robot at `p` travelling to `to` (m) that
/// may start moving at `start` (t0 <= start <= t0 + dt, s): without an acceleration limit
/// dir * min(v * budget, remaining) / dt, with budget = t0 + dt - start, so a robot that
/// becomes free inside a step covers only what it could since then. With a limit, the change
/// of velocity per step is at most a * dt and the robot brakes so as not to overshoot.
TravelStep plan_travel_step(Vec2 p, Vec2 to, Vec2 previous_velocity, double t0, double start,
                            double dt, const TravelLimits& limits);

/// Local avoidance for solid robots: steers `desired` (m/s) of robot `self` at `p` to the
/// right of robots ahead within avoidance_reach(radius), and slows it when it meets a
/// lower-indexed robot head on (the higher index yields). `remaining` (m) is the distance to its
/// waypoint: robots beyond it are not in the way. `nearby`: the robots that may be within reach,
/// in increasing index (others are ignored; `self` may be among them); `positions` and
/// `velocities` (m, m/s) are every robot's.
Vec2 avoid_robots(int self, Vec2 p, Vec2 desired, double remaining, const std::vector<int>& nearby,
                  const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                  double radius);

/// m: how far avoid_robots looks for robots of the given radius (m).
double avoidance_reach(double radius);

}  // namespace relayfleet::sim
