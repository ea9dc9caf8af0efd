#pragma once
// Plan-vs-simulation check (docs/design.md §5, §8 `relayfleet check`): the logged summary against the
// plan's predictions. The outcome is data; the command line turns a failure into exit code 3.

#include <optional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim {

struct CheckTolerances {
  double fleet_distance = 0.01;    // relative, |sim - plan| / plan
  double robot_distance = 0.01;    // relative to max(planned robot distance, 1 m)
  // Relative; unset = reported, never failed. A plan whose times are a lie (docs/simulator.md,
  // "Plans that lie") finishes at the real pace, later than it predicts.
  std::optional<double> makespan = 0.01;
};

struct CheckRow {
  std::string quantity;  // "fleet distance", "robot 3 distance", "makespan", ...
  double planned = 0.0;  // m, s or a count
  double simulated = 0.0;
  double difference_pct = 0.0;  // 100 (simulated - planned) / reference
  std::string limit;            // "1.00%", "exact", "report only"
  bool ok = true;
};

struct CheckReport {
  std::vector<CheckRow> rows;  // fleet rows first, then one per robot
  bool passed = true;          // every row ok
};

/// Compares `summary` with `plan`'s predictions: fleet distance and per-robot distances within
/// their relative tolerances, makespan (relative to max(planned, 1 s)), robot count,
/// package count and deliveries exactly, and no violation at all; with limits (summary.limits)
/// also no late and no undelivered package.
CheckReport check_run(const Plan& plan, const SimSummary& summary,
                      const CheckTolerances& tolerances = {});

/// A fixed-width table of the rows and a last line "check passed" or "check FAILED: N of M
/// rows out of tolerance".
std::string format_check_report(const CheckReport& report);

}  // namespace relayfleet::sim
