#include "sim/event_run.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "sim/executor.hpp"
#include "sim/limit_watch.hpp"
#include "sim/motion.hpp"
#include "sim/recorder.hpp"
#include "sim/run_parts.hpp"

namespace relayfleet::sim {
namespace {

/// Where every robot is while nothing integrates: each one's last known position, which the loop
/// updates whenever a robot's leg ends or something is reported about it.
class Kinematics : public Bodies {
 public:
  explicit Kinematics(std::vector<Vec2> starts) : pos_(std::move(starts)) {}
  Vec2 position(int robot) const override { return pos_[robot]; }
  void set_velocity(int /*robot*/, Vec2 /*velocity*/) override {}
  void set_resting(int /*robot*/, bool /*resting*/) override {}
  void place(int robot, Vec2 p) { pos_[robot] = p; }

 private:
  std::vector<Vec2> pos_;  // m
};

/// One straight travel at constant speed, from its start to where it stops: its waypoint, or
/// where the robot's range runs out.
struct LegState {
  Vec2 from;              // m
  Vec2 to;                // m, the waypoint
  Vec2 dir;               // unit vector from `from` to `to`
  double begin = 0.0;     // s
  double length = 0.0;    // m, |to - from|
  double speed = 1.0;     // m/s, the robot's own
  double stop = 0.0;      // m along the leg where the robot stops (<= length)
  double end_excess = 0.0;  // m outside its zone where the leg stops
  int version = 0;        // bumps with every leg, to drop stale queue entries
  bool active = false;
};

enum class MotionKind { kZoneExit = 0, kEnd = 1 };

struct MotionEvent {
  double t;
  int robot;
  MotionKind kind;
  int version;
  bool operator>(const MotionEvent& o) const {
    if (t != o.t) return t > o.t;
    if (robot != o.robot) return robot > o.robot;
    return kind > o.kind;
  }
};

class EventRun {
 public:
  EventRun(const Scenario& scenario, const Plan& plan, const SimConfig& config, LogSink* sink)
      : scenario_(scenario),
        plan_(plan),
        config_(config),
        bodies_(scenario.robots),
        recorder_(scenario.fleet_size(), config.trajectory_rate, sink),
        executor_(scenario, plan, config, bodies_, recorder_),
        watch_(scenario, config.arrival_tolerance),
        legs_(static_cast<std::size_t>(scenario.fleet_size())),
        odometry_(static_cast<std::size_t>(scenario.fleet_size()), 0.0),
        positions_(scenario.robots) {
    executor_.track_departures();
  }

  SimLog execute();

 private:
  void begin_leg(int robot);
  /// m of the leg covered by time t (s), at most where it stops.
  double covered(const LegState& leg, double t) const;
  Vec2 position_at(int robot, double t) const;
  void sample(double t);
  void end_leg(int robot, double t);
  void zone_exit(int robot, double t);
  void sync_all(double t);
  SimLog finish(double t_end);

  const Scenario& scenario_;
  const Plan& plan_;
  const SimConfig& config_;
  Kinematics bodies_;
  Recorder recorder_;
  Executor executor_;
  LimitWatch watch_;
  std::vector<LegState> legs_;
  std::vector<double> odometry_;  // m per robot, up to the start of its current leg (if any)
  std::vector<Vec2> positions_;   // m, scratch: every robot at a sample time
  std::priority_queue<MotionEvent, std::vector<MotionEvent>, std::greater<MotionEvent>> motion_;
  double now_ = 0.0;
};

SimLog EventRun::execute() {
  const double limit = time_limit(plan_, config_);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  while (true) {
    executor_.settle(now_);
    for (int r : executor_.take_departures()) begin_leg(r);
    if (recorder_.sample_due(now_)) sample(now_);
    // Everything from here on happens at now_ or later.
    recorder_.flush(now_);
    if (executor_.all_done()) return finish(executor_.last_finish());

    while (!motion_.empty() && motion_.top().version != legs_[motion_.top().robot].version) {
      motion_.pop();
    }
    const std::optional<double> scheduled = executor_.next_event_time();
    if (!scheduled && motion_.empty()) {
      const double t = std::max(now_, executor_.last_finish());
      executor_.report_deadlock(t);
      return finish(t);
    }
    double next = std::min({scheduled.value_or(kNever),
                            motion_.empty() ? kNever : motion_.top().t,
                            recorder_.next_trajectory_time()});
    if (next > limit) {
      now_ = limit;
      sync_all(now_);
      executor_.report_time_limit(now_, limit);
      return finish(now_);
    }
    while (!motion_.empty() && motion_.top().t <= next) {
      const MotionEvent e = motion_.top();
      motion_.pop();
      if (e.version != legs_[e.robot].version) continue;
      if (e.kind == MotionKind::kEnd) {
        end_leg(e.robot, e.t);
      } else {
        zone_exit(e.robot, e.t);
      }
    }
    now_ = next;
  }
}

void EventRun::begin_leg(int robot) {
  const RobotRun& run = executor_.run(robot);
  LegState& leg = legs_[robot];
  leg.from = run.leg_start;
  leg.to = run.target;  // the action's `to`: no stand points without collisions
  leg.begin = run.since;
  leg.length = distance(leg.from, leg.to);
  leg.dir = leg.length > 0.0 ? (1.0 / leg.length) * (leg.to - leg.from) : Vec2{};
  // The battery: a robot stops where its range runs out.
  const double left = std::max(0.0, watch_.range_left(robot, odometry_[robot]));
  leg.stop = std::min(leg.length, left);
  leg.active = true;
  ++leg.version;
  leg.speed = scenario_.speed_of(robot);
  const double speed = leg.speed;
  motion_.push({leg.begin + leg.stop / speed, robot, MotionKind::kEnd, leg.version});
  leg.end_excess = 0.0;
  if (watch_.has_zones()) {
    const double s = watch_.zone_exit_along(robot, leg.from, leg.dir, leg.stop, &leg.end_excess);
    if (s >= 0.0) motion_.push({leg.begin + s / speed, robot, MotionKind::kZoneExit, leg.version});
  }
}

double EventRun::covered(const LegState& leg, double t) const {
  return std::clamp(leg.speed * (t - leg.begin), 0.0, leg.stop);
}

Vec2 EventRun::position_at(int robot, double t) const {
  const LegState& leg = legs_[robot];
  if (!leg.active) return bodies_.position(robot);
  const double s = covered(leg, t);
  return s >= leg.length ? leg.to : leg.from + s * leg.dir;
}

void EventRun::sample(double t) {
  for (int r = 0; r < scenario_.fleet_size(); ++r) positions_[r] = position_at(r, t);
  recorder_.emit({t, &positions_, t, &positions_, &executor_.custody().loads()}, true);
}

void EventRun::end_leg(int robot, double t) {
  LegState& leg = legs_[robot];
  const Vec2 at = leg.stop >= leg.length ? leg.to : leg.from + leg.stop * leg.dir;
  bodies_.place(robot, at);
  odometry_[robot] += leg.stop;
  leg.active = false;
  if (leg.length - leg.stop <= config_.arrival_tolerance) {
    executor_.arrive(robot, t);
    return;
  }
  // Out of range short of the waypoint: the robot stops where it is.
  stop_out_of_range(executor_, watch_, robot, at, t);
}

void EventRun::zone_exit(int robot, double t) {
  const Vec2 at = position_at(robot, t);
  bodies_.place(robot, at);
  const std::vector<int> load = executor_.custody().carried(robot);
  executor_.violation(robot, t, "zone",
                      watch_.zone_crossing_message(robot, at, t, legs_[robot].end_excess,
                                                   executor_.run(robot).action,
                                                   executor_.current_action(robot), load),
                      load);
}

// Brings every robot still on a leg to where it is at t (the run ends mid-leg).
void EventRun::sync_all(double t) {
  for (int r = 0; r < scenario_.fleet_size(); ++r) {
    LegState& leg = legs_[r];
    if (!leg.active) continue;
    const Vec2 at = position_at(r, t);
    odometry_[r] += covered(leg, t);
    bodies_.place(r, at);
    leg.active = false;
    ++leg.version;
  }
}

SimLog EventRun::finish(double t_end) {
  sync_all(t_end);
  for (int r = 0; r < scenario_.fleet_size(); ++r) positions_[r] = bodies_.position(r);
  return finish_log(scenario_, plan_, config_, executor_, recorder_, watch_,
                    {t_end, &positions_, &odometry_, 0});
}

}  // namespace

SimLog simulate_events(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                       LogSink* sink) {
  assert(!config.collisions && config.max_acceleration <= 0.0);
  EventRun run(scenario, plan, config, sink);
  return run.execute();
}

}  // namespace relayfleet::sim
