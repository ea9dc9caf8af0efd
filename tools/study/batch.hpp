#pragma once
// Runs a batch (docs/design.md §7, docs/batch.md): paired trials, resumable, shardable, on a
// pool of threads.

#include <functional>
#include <string>

#include "tools/study/config.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::study {

/// Shard K of N (1-based K): the runs whose index in the canonical order (world, trial,
/// method, as listed in the batch file) is K - 1 modulo N.
struct Shard {
  int index = 1;
  int count = 1;
};

/// Parses "K/N" with 1 <= K <= N; InputError naming `source` (e.g. "--shard") otherwise.
Shard parse_shard(const std::string& text, const std::string& source = "--shard");

struct BatchProgress {
  std::size_t done = 0;     // runs finished in this invocation
  std::size_t todo = 0;     // runs this invocation has to do
  std::size_t skipped = 0;  // runs found finished in the journal
  double elapsed = 0.0;     // s since the start
};

struct BatchHooks {
  std::function<void(const BatchProgress&)> progress;  // after every run (serialised)
  /// Called for trial 0 of each world and method when the batch asks for replays; `dir` is
  /// OUT/replays/<world>/<method>. Runs on the worker thread.
  std::function<void(const Trial&, const PipelineResult&, const std::string& dir)> replay;
};

struct BatchSummary {
  std::size_t runs = 0;     // runs of this shard in total
  std::size_t skipped = 0;  // already in the journal
  std::size_t ran = 0;
  std::size_t failed_checks = 0;
  double wall_seconds = 0.0;
};

/// Runs every unfinished run of the shard, appending rows to OUT/results.jsonl as they finish,
/// then writes OUT/results.csv (sorted in canonical order). Each trial's scenario and lower
/// bounds are computed once for all of its methods. Refuses an OUT that holds results of a
/// different batch file or shard.
BatchSummary run_batch(const BatchConfig& config, const std::string& out, int threads, Shard shard,
                       const BatchHooks& hooks);

}  // namespace relayfleet::study
