#pragma once
// Planning progress on a terminal: once a plan has taken 2 s, one line on stderr redrawn in place
// four times a second with the time elapsed, the best cost the search has reported so far and,
// under a time limit, the time left. Methods without a search show the time alone. Silent when
// stderr is not a terminal. The environment variable RELAYFLEET_PROGRESS_AFTER (s) replaces the
// 2 s, so a test sees the line without needing a plan that takes 2 s.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "planner/core/plan.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::cli {

class PlanProgress {
 public:
  /// `label` opens the line ("cvrp: planning"); `time_limit` is the method's (s, 0 = none);
  /// `enabled` false draws nothing; `unit` follows the cost ("" for CVRPLIB's unitless costs).
  /// The clock starts now.
  PlanProgress(std::string label, double time_limit, bool enabled, std::string unit = " m");
  ~PlanProgress();
  PlanProgress(const PlanProgress&) = delete;
  PlanProgress& operator=(const PlanProgress&) = delete;

  /// True when stderr is a terminal.
  static bool terminal();

  /// A callback for run_method that records the search's reports. The object must outlive it.
  SearchClock::Callback callback();

  /// Stops drawing and, when the line was drawn, puts it back to the bare label, so what
  /// follows on that line reads as if no progress had been shown. Returns whether anything was
  /// drawn.
  bool reset();

 private:
  void run();
  void stop();  // ends the drawing thread, printing nothing

  const std::string label_;
  const std::string unit_;
  const double time_limit_;
  const double quiet_seconds_;  // s of planning before the line shows
  const std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  SearchProgress latest_;  // the last report (stage "" before the first)
  bool stopping_ = false;
  bool drawn_ = false;
  bool reset_ = false;
  std::thread drawer_;
};

/// How the plan's budget ended, for a message: ", stopped at its 7.5 s time limit",
/// ", converged within its 7.5 s time limit", ", converged (no time limit)"; "" for a method
/// without a search.
std::string budget_text(const PlanBudget& budget);

/// The progress line's text: "LABEL (route solver), best 1234.5 m, 12.3 s, 37.7 s left"; no
/// stage and no cost before the first report, no "left" without a time limit.
std::string progress_text(const std::string& label, const SearchProgress& progress,
                          const std::string& unit = " m");

}  // namespace relayfleet::cli
