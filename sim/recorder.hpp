#pragma once
// Collects the log while a simulation runs: events as they happen, and pose samples at the
// trajectory rate and at every event time (docs/design.md §5), so that a replay shows each event with
// the positions and loads of that instant. What is final (earlier than any event still to come)
// is handed on in the log's order, to a LogSink or kept in memory.

#include <vector>

#include "planner/geometry/vec2.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim {

/// Positions of every robot at the two ends of the interval being emitted. Inside it robots
/// move in straight lines (Box2D integrates a constant velocity over a step), so poses at
/// intermediate times are interpolated.
struct PoseWindow {
  double t0 = 0.0;                            // s
  const std::vector<Vec2>* before = nullptr;  // m, at t0
  double t1 = 0.0;                            // s
  const std::vector<Vec2>* after = nullptr;   // m, at t1
  const std::vector<int>* loads = nullptr;    // packages per robot after every event up to t1
};

class Recorder {
 public:
  /// `trajectory_rate` in Hz (> 0). With a sink, events and poses go to it as they become
  /// final (flush) and take_poses() is empty; events are kept either way.
  Recorder(int robots, double trajectory_rate, LogSink* sink = nullptr);

  /// Logs an event and asks for a pose sample at its time. Throws std::logic_error for an
  /// event earlier than what has been flushed (the simulator's promise to flush() was wrong).
  void add_event(SimEvent event);
  /// A robot's load changed by `delta` at time t (s); needed to sample loads at earlier times
  /// once later events of the same interval have been processed.
  void note_load_change(double t, int robot, int delta);

  /// True when a pose sample is due at or before t (s).
  bool sample_due(double t) const;
  /// The time of the next trajectory sample (s).
  double next_trajectory_time() const;
  /// Writes every due pose sample with a time up to window.t1 (inclusive when `include_end`).
  void emit(const PoseWindow& window, bool include_end);

  /// Hands on, in the log's order, every event and pose sample earlier than `before` (s): the
  /// caller promises that no event earlier than that is still to come.
  void flush(double before);
  /// Hands on everything (the end of the run).
  void flush_all();

  /// Events in time order (stable: equal times keep the order they happened in); flushed ones.
  std::vector<SimEvent> take_events();
  /// Pose samples in time order (flushed ones; empty with a sink).
  std::vector<PoseSample> take_poses();

 private:
  struct LoadChange {
    double t;
    int robot;
    int delta;
  };
  PoseSample sample_at(double t, const PoseWindow& window) const;

  int robots_;
  double period_;                    // s between trajectory samples
  LogSink* sink_;
  long long next_k_ = 0;             // index of the next trajectory sample
  double emitted_until_ = -1.0;      // s, time of the last sample written
  double flushed_before_ = -1.0;     // s, everything earlier has been handed on
  std::vector<double> requests_;     // s, event times not yet sampled
  std::vector<LoadChange> changes_;  // load changes after emitted_until_
  std::vector<SimEvent> pending_events_;
  std::vector<PoseSample> pending_poses_;
  std::vector<SimEvent> events_;
  std::vector<PoseSample> poses_;
};

}  // namespace relayfleet::sim
