#pragma once
// Runs every robot's timeline as a state machine (docs/design.md §5): services (sim/services.cpp),
// waits for relay packages, custody and the checks that are enforced, never assumed. Travel itself is driven
// by the simulation loop (simulate.cpp); the executor only starts and ends it.

#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/config.hpp"
#include "sim/custody.hpp"
#include "sim/bodies.hpp"
#include "sim/recorder.hpp"
#include "sim/stand_off.hpp"

namespace relayfleet::sim {

enum class Phase {
  kIdle,     // the next action starts at `since`
  kTravel,   // moving towards the action's `to` since `since`
  kService,  // holding still from `since` until `until`
  kWait,     // holding still since `since` until the awaited packages are available
  kDone,     // timeline finished, or abandoned (battery exhausted, end of the run)
};

struct RobotRun {
  int action = 0;  // index of the current action (the next one when kIdle)
  Phase phase = Phase::kIdle;
  double since = 0.0;      // s, see Phase
  double until = 0.0;      // s, end of the current service
  bool service_ok = true;  // the service passed its location check
  Vec2 velocity;           // m/s, last travel command
  Vec2 leg_start;          // m, where the current travel began
  Vec2 target;             // m, where the current travel heads: its `to` or its stand point
  double best_remaining = std::numeric_limits<double>::infinity();  // m, closest approach
  double progress_time = 0.0;  // s, when the robot last got noticeably closer
  int version = 0;             // bumps on every scheduling change, to drop stale entries
  double stated_end = 0.0;     // s, latest end the plan states for the actions begun so far
};

class Executor {
 public:
  /// All references must outlive the executor. Timelines are matched to robots by their
  /// `robot` field; a timeline naming no robot of the scenario is a violation and is skipped.
  Executor(const Scenario& scenario, const Plan& plan, const SimConfig& config, Bodies& bodies,
           Recorder& recorder);

  /// Processes every action start, service end and wait release due at or before `horizon`
  /// (s), in time order (ties by robot index).
  void settle(double horizon);
  /// Earliest pending transition time (s), or nullopt when nothing is scheduled.
  std::optional<double> next_event_time();

  /// Robots currently travelling, in increasing index.
  const std::vector<int>& travelers() const { return travelers_; }
  /// From now on, every robot that starts travelling is also listed for take_departures().
  void track_departures() { track_departures_ = true; }
  /// The robots that started travelling since the last call, in the order they did.
  std::vector<int> take_departures() { return std::exchange(departures_, {}); }
  RobotRun& run(int robot) { return runs_[robot]; }
  const Action& action_of(int robot) const;
  /// The robot's current action, nullptr when it has none (no timeline, past its last action).
  const Action* current_action(int robot) const;
  /// The robot reached its travel target at time t (s); its next action starts then.
  void arrive(int robot, double t);
  /// The robot stops for good at time t (s), where it is: it stops travelling, its remaining
  /// actions are abandoned and what it carries stays on board. Logs no "finish".
  void abandon(int robot, double t);

  bool all_done() const { return done_ == static_cast<int>(runs_.size()); }
  /// When the last robot finished (s), valid once all_done().
  double last_finish() const { return last_finish_; }

  /// End-of-run reports, each a violation event at time t (s).
  void report_deadlock(double t);
  void report_time_limit(double t, double limit);
  void report_undelivered(double t);
  /// A "missed-end" for every robot with an end (Scenario::end_of) that is not there now.
  void report_missed_ends(double t);
  /// Logs a violation event `name` (counted in violations() and violation_kinds()) at time t
  /// (s); with a robot, the event has its position and current action.
  void violation(int robot, double t, const std::string& name, const std::string& message,
                 std::vector<int> packages = {}, int relay = -1);

  const Custody& custody() const { return custody_; }
  int delivered() const { return delivered_; }
  /// Packages delivered after the scenario's deadline by more than one step (docs/simulator.md).
  int late() const { return late_; }
  double makespan() const { return makespan_; }
  int violations() const { return violations_; }
  const std::map<std::string, int>& violation_kinds() const { return violation_kinds_; }

 private:
  struct Pending {
    double t;
    int robot;
    int version;
    bool operator>(const Pending& o) const {
      return t != o.t ? t > o.t : robot != o.robot ? robot > o.robot : version > o.version;
    }
  };

  void schedule(int robot, double t);
  void process(int robot, double t);
  void start_action(int robot, double t);
  void start_service(int robot, double t);
  void start_wait(int robot, double t);
  void end_service(int robot);
  void end_wait(int robot, double t);
  void advance(int robot, double t);
  void finish(int robot, double t);
  void schedule_wait_release(int robot);
  /// Reports what the plan states about the action the robot begins at time t (s) that cannot
  /// be true: times out of order, a service shorter than T_s, a travel faster than v from
  /// where the robot is, unknown package or relay ids. Execution does not depend on them.
  void check_statements(int robot, const Action& a, double t);
  double travel_slack() const;
  /// The action's packages that are packages of the scenario (unknown ids are ignored).
  std::vector<int> known_packages(const Action& a) const;

  void do_pickup(int robot, const Action& a, std::vector<int>* moved);
  void do_deposit(int robot, const Action& a, std::vector<int>* moved);
  void do_deliver(int robot, const Action& a, std::vector<int>* moved);

  /// Where a pickup or deposit must happen, or nullopt for an unknown relay id.
  std::optional<Vec2> place_of(int relay) const;
  /// "relay 2", or for -1 "the depot" (without origins) or "its origin", for messages.
  std::string place_name(int relay) const;
  /// Per relay of the plan: it lies on none of the scenario's transfer points (all false
  /// when the scenario has none).
  std::vector<bool> find_off_transfer_relays() const;
  double service_tolerance() const;
  void log(int robot, double t, double t_start, const std::string& kind, std::vector<int> packages,
           int relay);
  void check_deadline(int robot, int package, double t);
  void set_traveling(int robot, bool traveling);

  const Scenario& scenario_;
  const Plan& plan_;
  const SimConfig& config_;
  Bodies& bodies_;
  Recorder& recorder_;
  StandOff stand_off_;
  Custody custody_;
  std::vector<const Timeline*> timelines_;  // by robot, nullptr = no actions
  std::vector<RobotRun> runs_;
  std::vector<bool> off_transfer_;  // per relay, see find_off_transfer_relays
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> queue_;
  std::vector<int> travelers_;
  bool track_departures_ = false;
  std::vector<int> departures_;
  std::vector<int> waiting_;
  int done_ = 0;
  double last_finish_ = 0.0;
  int delivered_ = 0;
  int late_ = 0;
  double makespan_ = 0.0;
  int violations_ = 0;
  std::map<std::string, int> violation_kinds_;
};

}  // namespace relayfleet::sim
