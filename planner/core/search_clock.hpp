#pragma once
// The planning budget of one method run (docs/budgets.md): a wall-clock limit shared by
// every solve the method makes, the best cost reported as the search goes, and whether the limit
// stopped it. A method draws its solves' limits from one clock, so that a method which solves
// many sub-problems keeps to the limit as a whole.

#include <chrono>
#include <functional>
#include <string>

namespace relayfleet {

/// A report of a search in progress, handed to the caller's progress callback.
struct SearchProgress {
  std::string stage;       // what is being solved, e.g. "route solver", "zone tree"
  double best_cost = 0.0;  // m, best feasible cost so far of what is being solved, 0 if none yet
  double elapsed = 0.0;    // s since the method started
  double limit = 0.0;      // s, the method's time limit, 0 = none
};

class SearchClock {
 public:
  using Callback = std::function<void(const SearchProgress&)>;

  /// `time_limit` s of wall time from now, 0 = none; `on_progress` may be empty.
  explicit SearchClock(double time_limit = 0.0, Callback on_progress = {});

  double time_limit() const { return time_limit_; }
  bool limited() const { return time_limit_ > 0.0; }
  double elapsed() const;
  /// s left before the limit (never below 0); without a limit, infinity.
  double remaining() const;
  bool expired() const { return limited() && remaining() <= 0.0; }

  /// The time limit for the next solve, when `solves` more are to share what is left (>= 1): an
  /// even share of the remaining time, at least 1 ms; 0 without a limit (none).
  double share(int solves) const;

  /// Passes a report to the callback, if any.
  void report(const std::string& stage, double best_cost) const;
  bool reporting() const { return static_cast<bool>(on_progress_); }

  /// A solve stopped at its time limit: the plan is the best found in time, not a converged one.
  void note_stopped_by_time() { stopped_by_time_ = true; }
  bool stopped_by_time() const { return stopped_by_time_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double time_limit_ = 0.0;
  Callback on_progress_;
  bool stopped_by_time_ = false;
};

}  // namespace relayfleet
