#pragma once
// Builds one robot's timeline action by action with predicted times, and the fleet predictions
// of a finished plan: for VCST-RCP (docs/design.md §3.7–3.8) and the baselines (§4).

#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/paths.hpp"

namespace relayfleet::schedule {

class TimelineBuilder {
 public:
  /// A robot starting at `start` at time 0 with the scenario's speed (m/s) and service time (s),
  /// driving around the obstacles of `metric` (nullptr: an open plane; paths::metric_of).
  TimelineBuilder(int robot, Vec2 start, double speed, double service_time,
                  const paths::Metric* metric = nullptr);

  /// Travel at full speed along a shortest path: one travel action per straight piece (one
  /// without obstacles); a zero-length move adds nothing.
  void travel(Vec2 to);
  /// A service at the current position lasting the service time.
  void service(ActionKind kind, std::vector<int> packages, int relay = -1);
  /// Hold still until time t (s) for `packages` at `relay`; nothing when t is not later than now.
  void wait_until(double t, std::vector<int> packages, int relay);

  Vec2 position() const { return position_; }
  double time() const { return time_; }         // s, end of the last action
  double distance() const { return distance_; } // m travelled so far
  const Timeline& timeline() const { return timeline_; }
  Timeline take() { return std::move(timeline_); }

 private:
  void straight(Vec2 to);

  Timeline timeline_;
  Vec2 position_;
  const paths::Metric* metric_;
  double speed_;
  double service_time_;
  double time_ = 0.0;
  double distance_ = 0.0;
};

/// Leg distance of every travel action, summed per robot, starting from the scenario's
/// start positions; makespan is the end of the last delivery. Timelines are indexed by robot.
Predictions predict(const Scenario& scenario, const std::vector<Timeline>& timelines);

}  // namespace relayfleet::schedule
