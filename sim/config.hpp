#pragma once
// Simulator settings (docs/design.md §5). Defaults are the documented ones; units in every comment.

namespace relayfleet::sim {

struct SimConfig {
  double dt = 0.05;                 // s, fixed time step
  double robot_radius = 0.3;        // m, circle body
  double arrival_tolerance = 0.01;  // m, a travel ends this close to its waypoint
  double service_tolerance = 0.1;   // m, a service must happen this close to its place
  double max_acceleration = 0.0;    // m/s^2, 0 = unlimited (velocity set directly)
  bool collisions = false;          // robot-robot contacts (walls always collide)
  double service_radius = 1.5;      // m, with collisions on: close enough to serve when blocked
  double trajectory_rate = 2.0;     // Hz, pose samples written to the log
  double time_limit_factor = 10.0;  // stop (a violation) after factor x planned makespan + 600 s
  bool fixed_steps = false;         // step Box2D every dt even where no contact is possible
};

}  // namespace relayfleet::sim
