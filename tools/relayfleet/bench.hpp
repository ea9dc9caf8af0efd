#pragma once
// The measurements behind `relayfleet bench sim|render|cvrp` (docs/design.md §8; `planner` lives in
// cmd_bench.cpp). Each prints one table to stdout and its progress to stderr; speed is measured
// here, never asserted by tests.

#include <string>
#include <vector>

#include "tools/relayfleet/commands.hpp"

namespace relayfleet::cli {

/// Peak resident memory (MB) since the last reset_peak_rss, from /proc (Linux); -1 if unknown.
double peak_rss_mb();

/// Resets the peak resident memory counter (Linux >= 4.0; a no-op elsewhere).
void reset_peak_rss();

/// Simulator speed (steps/s, sim s per wall s, robot-s per wall s) and peak memory for 20, 100
/// and 500 robots on large-distribution plans (hungarian-batched, vcst-rcp) and on a fleet that
/// never stops moving; `quick`: 20 and 100 robots.
void bench_sim(bool quick);

/// Renderer frames/s, drawing alone and drawing + H.264 encoding, at 1280x720 and 1920x1080 on a
/// simulated vcst-rcp run of medium-balanced seed 1; `quick`: 60 frames instead of 300.
void bench_render(bool quick);

/// CVRP solver cost and gap to the best-known solution for every instance in `data_dir` (its
/// .vrp files, best-known costs in bks.csv) at each time limit in `seconds` (s; empty = 10 and
/// 60, or 2 with `quick`); `quick` also keeps only instances of up to 200 customers. Then the
/// mean gap of those small instances per time limit and the gaps of X-n502-k39 and X-n1001-k43
/// at the largest limit, beside their targets. Throws InputError for a missing or bad file.
void bench_cvrp(const std::vector<double>& seconds, const std::string& data_dir, bool quick);

}  // namespace relayfleet::cli
