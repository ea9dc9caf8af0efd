#pragma once
// The operating limits enforced while robots move (docs/design.md §9, docs/simulator.md
// "Operating limits"): each robot's battery, its range drawn down by its odometer, and its zone,
// watched at every physics step. Deadlines are checked by the executor when a delivery ends.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::sim {

/// Shortens `velocity` (m/s) so that a step of dt s moves the robot at most `left` m (to a
/// standstill when left <= 0). True when it had to: the step uses up the robot's range.
bool clamp_to_range(double left, double dt, Vec2* velocity);

class LimitWatch {
 public:
  /// `zone_tolerance` (m): how far outside its zone a robot may be before it counts as out of
  /// it (the simulator passes its arrival tolerance). The scenario must outlive the watch.
  LimitWatch(const Scenario& scenario, double zone_tolerance);

  bool has_ranges() const { return !scenario_.range.empty(); }
  bool has_zones() const { return scenario_.has_zones(); }

  /// Metres robot may still travel with `odometry` m on its odometer (<= 0 when none is left);
  /// kUnlimited without ranges.
  double range_left(int robot, double odometry) const;

  /// Checks robot, now at p (m), against its zone: true when it has just left it, i.e. it is
  /// more than the tolerance outside and was not at its previous check (one report per
  /// excursion). *excess: m outside the zone.
  bool leaves_zone(int robot, Vec2 p, double* excess);

  /// For a robot moving in a straight line from `from` (m) along the unit vector `dir` and
  /// stopping after `length` m: how far along it first gets more than the tolerance outside its
  /// zone after having been within it, or a negative value when it never does (no zone, it
  /// stays inside, or it is outside all along). Zones are convex, so a straight line leaves a
  /// zone at most once. *end_excess: m outside the zone where the line stops.
  double zone_exit_along(int robot, Vec2 from, Vec2 dir, double length, double* end_excess) const;

  /// Solid robots (docs/simulator.md, "Solid robots in zones"): a robot at p (m) whose travel
  /// command `planned` (m/s) was turned to `steered` by local avoidance keeps as much of the
  /// swerve as leaves the end of its dt s step no farther outside its zone than the planned
  /// step's end (and, from inside, within the zone): avoidance never takes a robot out of its
  /// zone, while a plan's own leg out of it still goes out and is reported.
  Vec2 keep_swerve_in_zone(int robot, Vec2 p, Vec2 planned, Vec2 steered, double dt) const;

  /// The message of a "battery_exhausted" violation: robot, range, where and when it stopped,
  /// during which action (`travel`, nullptr when unknown) and what stays on board.
  std::string exhausted_message(int robot, Vec2 at, double t, int action, const Action* travel,
                                const std::vector<int>& load) const;
  /// The message of a "zone" violation for a robot found `excess` m outside its zone at p, t.
  std::string zone_message(int robot, Vec2 at, double t, double excess, int action,
                           const Action* current, const std::vector<int>& load) const;
  /// The message of a "zone" violation for a robot crossing its zone's edge (plus the
  /// tolerance) at p, t, on a leg that ends `excess` m outside.
  std::string zone_crossing_message(int robot, Vec2 at, double t, double excess, int action,
                                    const Action* current, const std::vector<int>& load) const;

 private:
  /// "robot R left its zone Z at t = T s during action ...", the start of both zone messages.
  std::string zone_left_text(int robot, double t, int action, const Action* current) const;

  const Scenario& scenario_;
  double tolerance_;           // m
  std::vector<char> outside_;  // per robot: out of its zone at the last check
};

}  // namespace relayfleet::sim
