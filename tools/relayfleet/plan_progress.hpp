#pragma once
// Planning progress on a terminal: once a plan has taken about 2 s, one line on stderr redrawn
// in place (at most 4 times a second) with the best cost so far, the time elapsed and, under a
// time limit, the time left. Silent when stderr is not a terminal.

#include <chrono>
#include <string>

#include "planner/core/plan.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::cli {

class PlanProgress {
 public:
  /// `label` opens the line ("cvrp: planning"); `enabled` false draws nothing.
  PlanProgress(std::string label, bool enabled);
  /// True when stderr is a terminal.
  static bool terminal();

  /// A callback for run_method that draws this line. The object must outlive its use.
  SearchClock::Callback callback();

  /// When the line was drawn, puts it back to the bare label, so what follows on that line
  /// reads as if no progress had been shown. Returns whether anything was drawn.
  bool reset();

 private:
  void draw(const SearchProgress& progress);

  std::string label_;
  bool enabled_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_;
};

/// How the plan's budget ended, for a message: ", stopped at its 7.5 s time limit",
/// ", converged within its 7.5 s time limit", ", converged (no time limit)"; "" for a method
/// without a search.
std::string budget_text(const PlanBudget& budget);

/// The progress line's text: "LABEL, best 1234.5 m, 12.3 s, 37.7 s left" (no cost before the
/// first, no "left" without a time limit).
std::string progress_text(const std::string& label, const SearchProgress& progress);

}  // namespace relayfleet::cli
