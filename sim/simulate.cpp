#include "sim/simulate.hpp"

#include <algorithm>
#include <cassert>

#include "sim/event_run.hpp"
#include "sim/executor.hpp"
#include "sim/limit_watch.hpp"
#include "sim/motion.hpp"
#include "sim/neighbours.hpp"
#include "sim/physics.hpp"
#include "sim/recorder.hpp"
#include "sim/run_parts.hpp"
#include "sim/walls.hpp"

namespace relayfleet::sim {
namespace {

constexpr double kProgress = 0.01;     // m closer to the waypoint that counts as progress
constexpr double kBlockedTime = 1.0;   // s without progress that ends a blocked travel
// m beyond Box2D's touching distance within which a leg is left to Box2D to decide.
constexpr double kLegMargin = 1e-4;

PhysicsOptions physics_options(const SimConfig& config) {
  PhysicsOptions o;
  o.robot_radius = config.robot_radius;
  o.robot_collisions = config.collisions;
  return o;
}

/// One simulation run stepped at a fixed dt: the Box2D world, the executor and the bookkeeping
/// between steps.
class Run {
 public:
  Run(const Scenario& scenario, const Plan& plan, const SimConfig& config, LogSink* sink)
      : scenario_(scenario),
        plan_(plan),
        config_(config),
        walls_(walls_of(scenario)),
        physics_(walls_.boundary, scenario.robots, physics_options(config), walls_.solids),
        recorder_(scenario.fleet_size(), config.trajectory_rate, sink),
        executor_(scenario, plan, config, physics_, recorder_),
        watch_(scenario, config.arrival_tolerance),
        limits_{scenario.speed, config.max_acceleration},
        exact_control_(config.max_acceleration <= 0.0 && !config.collisions),
        odometry_(static_cast<std::size_t>(scenario.fleet_size()), 0.0),
        commanded_(static_cast<std::size_t>(scenario.fleet_size())),
        drains_(static_cast<std::size_t>(scenario.fleet_size()), 0),
        leg_since_(static_cast<std::size_t>(scenario.fleet_size()), -1.0),
        grid_(avoidance_reach(config.robot_radius)) {
    for (int r = 0; r < scenario.fleet_size(); ++r) pos_after_.push_back(physics_.position(r));
    pos_before_ = pos_after_;
  }

  SimLog execute();
  double box2d_seconds() const { return physics_.step_seconds(); }

 private:
  void step(double t0, double t1);
  void command(int robot, double t0, TravelStep* plan);
  void check_arrival(int robot, const TravelStep& plan, double t1);
  void check_zones(double t1);
  void report_wall_contacts(double t1);
  void exhaust(int robot, double t);
  void jump(double t_next);
  void freeze_moved();
  SimLog finish(double t_end);

  const Scenario& scenario_;
  const Plan& plan_;
  const SimConfig& config_;
  Walls walls_;  // the obstacles (and pockets) Box2D holds as solids
  Physics physics_;
  Recorder recorder_;
  Executor executor_;
  LimitWatch watch_;
  TravelLimits limits_;             // the speed is each robot's own, set per command
  bool exact_control_;             // track the ideal leg (no acceleration limit, no contacts)
  std::vector<Vec2> pos_before_;   // m, every robot at the start of the last interval
  std::vector<Vec2> pos_after_;    // m, every robot now (Box2D)
  std::vector<int> moved_;         // robots whose position may have changed in the last step
  std::vector<double> odometry_;   // m per robot
  std::vector<Vec2> commanded_;    // m/s, last command per robot (zero unless travelling)
  std::vector<char> drains_;       // per robot: the current step uses up its range
  std::vector<double> leg_since_;  // s, per robot: the start of the travel it last commanded
  std::vector<int> travelers_;     // scratch: the travellers of the current step
  std::vector<TravelStep> plans_;  // scratch, one per traveller of the current step
  NeighbourGrid grid_;             // with collisions: where every robot is at the step's start
  std::vector<int> nearby_;        // scratch: the robots near the one being commanded
  double now_ = 0.0;
  long long steps_ = 0;
};

SimLog Run::execute() {
  const double limit = time_limit(plan_, config_);
  while (true) {
    // Whatever is still to come happens after the start of the last step.
    recorder_.flush(now_ - config_.dt);
    const double horizon = now_ + config_.dt;
    executor_.settle(horizon);
    if (executor_.all_done()) return finish(executor_.last_finish());
    if (now_ > limit) {
      executor_.report_time_limit(now_, limit);
      return finish(now_);
    }
    if (!executor_.travelers().empty()) {
      step(now_, horizon);
      now_ = horizon;
      ++steps_;
      continue;
    }
    const std::optional<double> next = executor_.next_event_time();
    if (!next) {
      const double t = std::max(now_, executor_.last_finish());
      executor_.report_deadlock(t);
      return finish(t);
    }
    jump(*next);
  }
}

void Run::freeze_moved() {
  for (int r : moved_) pos_before_[r] = pos_after_[r];
  moved_.clear();
}

void Run::step(double t0, double t1) {
  freeze_moved();
  // Copied: arrivals below change the executor's list.
  travelers_ = executor_.travelers();
  const std::vector<int>& travelers = travelers_;
  if (config_.collisions) grid_.rebuild(pos_after_);
  plans_.resize(travelers.size());
  for (std::size_t i = 0; i < travelers.size(); ++i) command(travelers[i], t0, &plans_[i]);
  physics_.step(config_.dt);

  if (config_.collisions) {
    // Solid robots push each other, resting ones included: any awake body may have moved.
    moved_ = physics_.awake_in_step();
  } else {
    moved_.assign(travelers.begin(), travelers.end());
  }
  for (int r : moved_) {
    pos_after_[r] = physics_.position(r);
    odometry_[r] += fast_distance(pos_after_[r], pos_before_[r]);
  }
  if (watch_.has_zones()) check_zones(t1);
  if (!walls_.empty()) report_wall_contacts(t1);
  for (std::size_t i = 0; i < travelers.size(); ++i) {
    const int r = travelers[i];
    if (drains_[r] != 0) {
      drains_[r] = 0;
      // Out of range short of the waypoint: the robot stops where it is.
      const double remaining = fast_distance(pos_after_[r], executor_.run(r).target);
      if (remaining > config_.arrival_tolerance) {
        exhaust(r, t1);
        continue;
      }
    }
    check_arrival(r, plans_[i], t1);
  }
  if (recorder_.sample_due(t1)) {
    recorder_.emit({t0, &pos_before_, t1, &pos_after_, &executor_.custody().loads()}, true);
  }
}

void Run::command(int robot, double t0, TravelStep* plan) {
  RobotRun& run = executor_.run(robot);
  const Vec2 to = run.target;
  const Vec2 p = pos_after_[robot];
  // Each robot at its own speed (Scenario::speed_of).
  TravelLimits limits = limits_;
  limits.speed = scenario_.speed_of(robot);
  if (exact_control_) {
    // A travel begun within the last step, straight after a travel that landed there, has
    // that step's rest to make up: its first step may go that much farther.
    double carry = 0.0;
    if (run.since != leg_since_[robot]) {
      leg_since_[robot] = run.since;
      carry = std::clamp(t0 - run.since, 0.0, config_.dt);
    }
    *plan = track_leg({run.leg_start, to, run.since}, p, t0, config_.dt, limits.speed, carry);
  } else {
    *plan =
        plan_travel_step(p, to, run.velocity, t0, std::max(run.since, t0), config_.dt, limits);
  }
  Vec2 v = plan->velocity;
  if (config_.collisions) {
    grid_.near(p, &nearby_);
    v = avoid_robots(robot, p, v, fast_distance(p, to), nearby_, pos_after_, commanded_,
                     config_.robot_radius);
    if (watch_.has_zones()) v = watch_.keep_swerve_in_zone(robot, p, plan->velocity, v, config_.dt);
    if (!(v == plan->velocity)) plan->lands = false;
  }
  if (watch_.has_ranges()) {
    // The battery: the step that would go beyond the range is cut short where it runs out.
    drains_[robot] = clamp_to_range(watch_.range_left(robot, odometry_[robot]), config_.dt, &v);
  }
  physics_.set_velocity(robot, v);
  run.velocity = v;
  commanded_[robot] = v;
}

void Run::check_arrival(int robot, const TravelStep& plan, double t1) {
  RobotRun& run = executor_.run(robot);
  const double remaining = fast_distance(pos_after_[robot], run.target);
  // With exact control a travel ends on the step that lands it, at the exact landing time; a
  // full step that merely ends within the tolerance would arrive up to tolerance / v early, and
  // over hundreds of legs that bias reorders relay hand-overs. With an acceleration limit or
  // collisions the robot may not land exactly, so the tolerance decides.
  bool arrived = remaining <= config_.arrival_tolerance && (plan.lands || !exact_control_);
  // Not before the step began: a robot held back (a wall, a capped step) lands late.
  double t =
      arrived && plan.lands ? std::clamp(plan.land_time, t1 - config_.dt - plan.carry, t1) : t1;
  if (!arrived && config_.collisions) {
    // Crowded places: close enough to serve and stuck for a while counts as arrived. Close to
    // the place itself, which a stand point is not (docs/simulator.md, "Solid robots in zones").
    const double to_place = fast_distance(pos_after_[robot], executor_.action_of(robot).to);
    if (remaining < run.best_remaining - kProgress) {
      run.best_remaining = remaining;
      run.progress_time = t1;
    } else if (to_place <= config_.service_radius && t1 - run.progress_time >= kBlockedTime) {
      arrived = true;
      t = t1;
    }
  }
  if (!arrived) return;
  commanded_[robot] = {};
  run.velocity = {};
  executor_.arrive(robot, t);
}

// One "zone" violation per excursion: when a robot is first seen outside its zone.
void Run::check_zones(double t1) {
  for (int r : moved_) {
    double excess = 0.0;
    if (!watch_.leaves_zone(r, pos_after_[r], &excess)) continue;
    const std::vector<int> load = executor_.custody().carried(r);
    executor_.violation(r, t1, "zone",
                        watch_.zone_message(r, pos_after_[r], t1, excess, executor_.run(r).action,
                                            executor_.current_action(r), load),
                        load);
  }
}

// One "wall-contact" violation each time a robot's body begins to touch an obstacle (or a
// pocket of the workspace), with Box2D's contact point.
void Run::report_wall_contacts(double t1) {
  for (const WallContact& c : physics_.wall_contacts()) {
    const std::vector<int> load = executor_.custody().carried(c.robot);
    executor_.violation(c.robot, t1, "wall-contact",
                        wall_contact_message(c.robot, walls_.ids[c.solid], c.point, t1,
                                             executor_.run(c.robot).action,
                                             executor_.current_action(c.robot), load),
                        load);
  }
}

void Run::exhaust(int robot, double t) {
  commanded_[robot] = {};
  stop_out_of_range(executor_, watch_, robot, pos_after_[robot], t);
}

void Run::jump(double t_next) {
  freeze_moved();
  // Nobody moves until t_next: poses due before it are the current ones.
  recorder_.emit({now_, &pos_after_, t_next, &pos_after_, &executor_.custody().loads()}, false);
  now_ = t_next;
}

SimLog Run::finish(double t_end) {
  freeze_moved();
  return finish_log(scenario_, plan_, config_, executor_, recorder_, watch_,
                    {t_end, &pos_after_, &odometry_, steps_});
}

}  // namespace

bool steps_by_events(const Scenario& scenario, const Plan& plan, const SimConfig& config) {
  if (config.fixed_steps || config.collisions || config.max_acceleration > 0.0) return false;
  const Walls walls = walls_of(scenario);
  if (!travels_clear_of_walls(scenario, plan, walls.boundary)) return false;
  if (walls.empty()) return true;
  // A leg that comes within Box2D's touching distance of a solid (or almost) is stepped, so
  // that Box2D decides the contact and what the wall does to the robot.
  const WallGrid grid(walls.solids, body_radius(scenario, config) + kContactSkin + kLegMargin);
  return legs_clear_of_walls(scenario, plan, grid, config.arrival_tolerance);
}

SimLog simulate(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                LogSink* sink, SimTiming* timing) {
  assert(config.dt > 0.0 && config.trajectory_rate > 0.0);
  // The bodies are the scenario's discs when it has them (docs/simulator.md "Obstacles").
  const SimConfig run_settings = run_config(scenario, config);
  if (steps_by_events(scenario, plan, run_settings)) {
    if (timing != nullptr) *timing = {};
    return simulate_events(scenario, plan, run_settings, sink);
  }
  Run run(scenario, plan, run_settings, sink);
  SimLog log = run.execute();
  if (timing != nullptr) *timing = {run.box2d_seconds(), log.summary.steps};
  return log;
}

}  // namespace relayfleet::sim
