#pragma once
// The measurements behind `relayfleet bench sim|render|cvrp|pdp|pdpt` (docs/design.md §8; `planner` lives in
// cmd_bench.cpp). Each prints one table to stdout and its progress to stderr; speed is measured
// here, never asserted by tests.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/scenario.hpp"
#include "tools/relayfleet/commands.hpp"

namespace relayfleet::cli {

/// Peak resident memory (MB) since the last reset_peak_rss, from /proc (Linux); -1 if unknown.
double peak_rss_mb();

/// Resets the peak resident memory counter (Linux >= 4.0; a no-op elsewhere).
void reset_peak_rss();

/// Simulator speed (simulated seconds per wall second) and peak memory for 20, 100, 500 and 1000
/// robots (`quick`: 20 and 100; `robots`, when given, instead) on large-distribution plans
/// (hungarian-batched, vcst-rcp) and on a fleet that never stops moving, with robot-robot
/// contacts off (event to event) and on (Box2D stepped at dt), beside the time Box2D's own Step
/// takes for the same bodies. Every case runs in a child process, so its peak memory is its own.
void bench_sim(bool quick, const std::vector<int>& robots);

/// Replay pipeline frames/s and CPU ms per frame, drawing alone and drawing + H.264 encoding
/// (pipelined renderer, writer thread, ffmpeg), at 1280x720 and 1920x1080 on a simulated
/// vcst-rcp run of medium-balanced seed 1: 300 replay frames (`quick`: 60) in five stretches
/// over the run, with the targets (render + encode >= 120 frames/s at 720p, >= 60 at 1080p)
/// marked met or missed; then the CPU of each stage at 720p and, without `quick`, the x264
/// settings sweep behind the default (docs/renderer.md).
void bench_render(bool quick);

/// The shortest-path service on the MovingAI warehouse world (grown pieces, visibility graph,
/// build time) and every method at its defaults there, distances built on its own clock, at
/// 200 goals x 20 robots and 1,000 x 50 (`quick`: the first), beside the targets (2 s and
/// 10 s); `only` keeps those methods; `time_limit` ("" = each method's default) is given to
/// every method that searches.
void bench_paths(const std::vector<std::string>& only, const std::string& time_limit, bool quick);

/// One run's stopping rule for `bench cvrp`: a time limit (s) or, when `iterations` > 0, the
/// `cvrp` method's budget of that many iterations without improvement (no time limit).
struct CvrpBudget {
  double seconds = 0.0;      // s, wall-clock limit; 0 = none
  long long iterations = 0;  // iterations without improvement; 0 = none
};

/// CVRP solver cost, gap to the best-known solution and wall time for every instance in
/// `data_dir` (its .vrp files, best-known costs in bks.csv; or one .vrp file with bks.csv beside
/// it; or "generated:N", a uniform instance of N customers whose reference is the best this
/// solver found in 600 s) under each budget (empty = 10 s and
/// 60 s, or 2 s with `quick`); `quick` also keeps only instances of up to 200 customers. Then the
/// mean gap of those small instances per budget and the gaps of X-n502-k39 and X-n1001-k43 at the
/// largest budget, beside their targets (docs/cvrp.md). `with_generated` adds the generated
/// 10,000-customer instance at the largest budget (the default run). Throws InputError for a
/// missing or bad file.
void bench_cvrp(const std::vector<CvrpBudget>& budgets, const std::string& data_dir, bool quick,
                bool with_generated);

/// A general scenario of `requests` packages and `robots` robots in a square of 1,000 goals per
/// square kilometre: origins and goals uniform, sizes 1-3, no depot; one robot in five a cart
/// (capacity 8, 2.5 m/s), the others couriers (4, 1.5 m/s); every other robot ends at its start.
Scenario general_bench_scenario(int requests, int robots, std::uint64_t seed);

/// pdp beside every other method (status, distance, seconds) on general_bench_scenario at 1,000
/// requests x 50 robots, and with `large` also 10,000 x 500, at their default time limits or
/// `time_limit`; with `vs_cvrp` instead pdp against cvrp on the paper's seven worlds, seeds 1-3,
/// at one time limit (`time_limit`, default 5 s), with the mean gap (docs/pdp.md).
void bench_pdp(bool large, bool vs_cvrp, const std::string& time_limit);

/// Every PDPT instance in `data_dir`/instances whose name contains `filter` ("R10-" keeps the
/// 10-request ones) planned by each method of `methods` at `time_limit` (seconds or auto; empty
/// `methods`: pdp when it exists, else every method that plans the instance): per instance and
/// method the status, fleet distance, the best published value of `data_dir`/
/// results-lyu-yu-2023.tsv, the gap to it in % and whether it is a proven optimum; then per
/// method and request count the mean gap over the instances with a proven optimum and how many
/// plans were unsupported or infeasible. Throws InputError for a missing or bad file.
/// A limit in seconds lifts the methods' iteration budgets, so that each searches for the whole
/// time; `threads` runs plan at once, each on its own clock.
void bench_pdpt(const std::vector<std::string>& methods, const std::string& time_limit,
                const std::string& filter, const std::string& data_dir, int threads = 1);

}  // namespace relayfleet::cli
