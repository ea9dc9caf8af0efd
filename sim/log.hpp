#pragma once
// What a simulation leaves behind (docs/design.md §5): events, sampled poses and a summary. Plain data:
// the simulator fills it, the renderer and the checker read it, sim/io writes and reads it.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planner/geometry/vec2.hpp"
#include "sim/config.hpp"

namespace relayfleet::sim {

/// One thing that happened. Services are logged when they end, with their start time.
/// kind: "pickup", "deposit", "deliver", "wait", "finish" (a robot's timeline is done) or
/// "violation" (then `violation` names it and `message` says what happened).
struct SimEvent {
  double t = 0.0;        // s, when it ended (or happened)
  double t_start = 0.0;  // s, when it started (services and waits; = t otherwise)
  int robot = -1;        // -1 = not about one robot
  std::string kind;
  std::vector<int> packages;  // packages moved (or awaited, for wait)
  int relay = -1;             // relay id, -1 = the depot or none
  Vec2 pos;                   // m, robot position (Box2D) at t
  int action = -1;            // index into the robot's timeline, -1 = none
  std::string violation;      // for kind == "violation": e.g. "over-capacity"
  std::string message;        // for kind == "violation"
};

/// Every robot's position and load at one instant.
struct PoseSample {
  double t = 0.0;         // s
  std::vector<Vec2> pos;  // m, per robot
  std::vector<int> load;  // packages carried, per robot
};

struct SimSummary {
  double fleet_distance = 0.0;  // m, odometry summed over robots
  double makespan = 0.0;        // s, end of the last delivery
  int delivered = 0;            // packages delivered to their own goal
  int packages = 0;
  std::vector<double> robot_distance;  // m, odometry per robot
  int violations = 0;
  std::map<std::string, int> violation_kinds;
  double sim_seconds = 0.0;  // s of simulated time at the end (not wall time)
  long long steps = 0;       // physics steps taken (time jumps not counted)
  std::string method;        // the plan's method, so a summary file stands alone
  // The run's inputs (docs/formats.md, "Provenance"), so that `check` can tell the summary of
  // another plan: set with the log's (sim/io's stamped), written in a summary file only (a log
  // holds them in its header). 0 = not recorded.
  std::uint64_t scenario_hash = 0;
  std::uint64_t plan_hash = 0;
  // Operating limits (docs/design.md §9); written only for a scenario with limits, so the
  // summaries and logs of unlimited scenarios are byte for byte what they were.
  bool limits = false;             // the scenario had zones, ranges or a deadline
  int late = 0;                    // packages delivered after the deadline
  int undelivered = 0;             // packages not at their goal at the end (on board, at a relay, ...)
  std::vector<double> range_use;   // per robot, odometry / range (empty without ranges)
};

/// Takes a log's events and pose samples while the simulation runs, in the log's order: by time,
/// and at equal times events before poses. sim/io's LogFileWriter writes them to a file as they
/// come, so a long mission's poses never accumulate in memory.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void event(const SimEvent& event) = 0;
  virtual void poses(const PoseSample& poses) = 0;
};

/// A sink that keeps none of the lines: for runs that need only the summary (a batch's rows, a
/// benchmark). The poses are still sampled, so the run costs what it always does.
class DropLines : public LogSink {
 public:
  void event(const SimEvent& /*event*/) override {}
  void poses(const PoseSample& /*poses*/) override {}
};

struct SimLog {
  std::string method;  // the plan's method
  int robots = 0;
  int packages = 0;
  std::uint64_t scenario_hash = 0;  // filled by the writer's caller: ties the log to its inputs
  std::uint64_t plan_hash = 0;
  SimConfig config;
  std::vector<SimEvent> events;   // in time order
  std::vector<PoseSample> poses;  // in time order, at trajectory_rate and at every event; empty
                                  // when they went to a LogSink
  SimSummary summary;
};

}  // namespace relayfleet::sim
