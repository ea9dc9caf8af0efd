#include "planner/schedule/timeline_builder.hpp"

#include <algorithm>
#include <cassert>

namespace relayfleet::schedule {

TimelineBuilder::TimelineBuilder(int robot, Vec2 start, double speed, double service_time,
                                 const paths::Metric* metric)
    : position_(start), metric_(metric), speed_(speed), service_time_(service_time) {
  assert(speed > 0.0 && service_time >= 0.0);
  timeline_.robot = robot;
}

void TimelineBuilder::travel(Vec2 to) {
  if (metric_ != nullptr && position_ != to) {
    const std::vector<Vec2> path = metric_->path(position_, to);
    // An unreachable point is travelled to straight; the validator reports the crossing.
    for (std::size_t k = 1; k + 1 < path.size(); ++k) straight(path[k]);
  }
  straight(to);
}

void TimelineBuilder::straight(Vec2 to) {
  const double d = relayfleet::distance(position_, to);
  if (d == 0.0) return;
  Action a;
  a.kind = ActionKind::kTravel;
  a.to = to;
  a.t_start = time_;
  a.t_end = time_ + d / speed_;
  timeline_.actions.push_back(std::move(a));
  time_ = timeline_.actions.back().t_end;
  distance_ += d;
  position_ = to;
}

void TimelineBuilder::service(ActionKind kind, std::vector<int> packages, int relay) {
  assert(kind == ActionKind::kPickup || kind == ActionKind::kDeposit ||
         kind == ActionKind::kDeliver);
  Action a;
  a.kind = kind;
  a.to = position_;
  a.packages = std::move(packages);
  a.relay = relay;
  a.t_start = time_;
  a.t_end = time_ + service_time_;
  time_ = a.t_end;
  timeline_.actions.push_back(std::move(a));
}

void TimelineBuilder::wait_until(double t, std::vector<int> packages, int relay) {
  if (!(t > time_)) return;
  Action a;
  a.kind = ActionKind::kWait;
  a.to = position_;
  a.packages = std::move(packages);
  a.relay = relay;
  a.t_start = time_;
  a.t_end = t;
  time_ = t;
  timeline_.actions.push_back(std::move(a));
}

Predictions predict(const Scenario& scenario, const std::vector<Timeline>& timelines) {
  Predictions p;
  const std::size_t m = scenario.robots.size();
  p.robot_distance.assign(m, 0.0);
  p.robot_finish.assign(m, 0.0);
  int delivered = 0;
  for (const Timeline& tl : timelines) {
    assert(tl.robot >= 0 && static_cast<std::size_t>(tl.robot) < m);
    Vec2 at = scenario.robots[tl.robot];
    double d = 0.0;
    for (const Action& a : tl.actions) {
      if (a.kind == ActionKind::kTravel) {
        d += distance(at, a.to);
        at = a.to;
      } else if (a.kind == ActionKind::kDeliver) {
        p.makespan = std::max(p.makespan, a.t_end);
        delivered += static_cast<int>(a.packages.size());
      } else if (a.kind == ActionKind::kDeposit && a.relay >= 0) {
        ++p.handoffs;
      }
    }
    p.robot_distance[tl.robot] = d;
    p.robot_finish[tl.robot] = tl.actions.empty() ? 0.0 : tl.actions.back().t_end;
  }
  for (double d : p.robot_distance) p.fleet_distance += d;
  p.packages_per_km = p.fleet_distance > 0.0 ? delivered / (p.fleet_distance / 1000.0) : 0.0;
  return p;
}

}  // namespace relayfleet::schedule
