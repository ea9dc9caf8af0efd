#pragma once
// Runs a batch (docs/design.md §7, docs/batch.md): paired trials, resumable, shardable, on a
// pool of threads.

#include <cstddef>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>

#include "tools/study/config.hpp"
#include "tools/study/pipeline.hpp"
#include "tools/study/results.hpp"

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

/// Stops a running batch from another thread (the command line does so on SIGINT and SIGTERM;
/// docs/batch.md, "Stopping a batch"). Thread-safe.
class BatchControl {
 public:
  /// From now on no run starts; the runs in progress finish and are journalled. Returns how
  /// many runs are in progress.
  std::size_t request_stop();
  bool stop_requested() const;
  /// Waits for a journal append in progress and holds off further ones while the lock lives:
  /// a process that ends while holding it leaves a journal of whole rows only.
  std::unique_lock<std::mutex> hold_journal() { return std::unique_lock<std::mutex>(journal_); }

  // For run_batch: a run starts only while no stop is requested; journal_mutex() serialises
  // the appends (and the summary and progress that go with them).
  bool begin_run();
  void end_run();
  std::mutex& journal_mutex() { return journal_; }

 private:
  mutable std::mutex state_;  // guards stop_ and running_
  bool stop_ = false;
  std::size_t running_ = 0;
  std::mutex journal_;
};

/// Another batch holds the output folder (its lock, OUT/batch.lock): what() names the folder
/// and the holder's pid and host.
class FolderBusyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An advisory lock (flock) on FOLDER/batch.lock, held while the object lives; the kernel
/// releases it when the process ends, however it ends. The file keeps "pid P on HOST" of the
/// holder for the message of a batch that is refused. FolderBusyError when another process
/// holds it; OutputError when the file cannot be created or locked.
class FolderLock {
 public:
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

struct BatchHooks {
  std::function<void(const BatchProgress&)> progress;  // after every run (serialised)
  /// Called for trial 0 of each world and method when the batch asks for replays; `dir` is
  /// OUT/replays/<world>/<method>. Runs on the worker thread.
  std::function<void(const Trial&, const PipelineResult&, const std::string& dir)> replay;
  BatchControl* control = nullptr;  // lets the caller stop the batch; none: runs to the end
};

/// The replay hook a batch file asks for: the run's files (run_files.hpp) and, when its render:
/// section is enabled, its replay and still.
std::function<void(const Trial&, const PipelineResult&, const std::string& dir)> run_files_hook(
    const BatchConfig& config);

struct BatchSummary {
  std::size_t runs = 0;     // runs of this shard in total
  std::size_t skipped = 0;  // already in the journal
  std::size_t ran = 0;
  std::size_t failed_checks = 0;
  bool stopped = false;  // a stop was requested and runs are left (a rerun resumes)
  double wall_seconds = 0.0;
  std::vector<ResultRow> rows;  // the shard's table as results.csv holds it (batch_outcome_text)
};

/// Runs every unfinished run of the shard, appending rows to OUT/results.jsonl as they finish,
/// then writes OUT/results.csv (sorted in canonical order; after a stop, of the rows done).
/// Each trial's scenario and lower bounds are computed once for all of its methods. Holds
/// OUT's FolderLock throughout. Refuses an OUT that holds results of a different batch file or
/// shard (InputError). An output that cannot be written is an OutputError; the journal then
/// holds whole rows only, and the same call resumes once the cause is gone.
BatchSummary run_batch(const BatchConfig& config, const std::string& out, int threads, Shard shard,
                       const BatchHooks& hooks);

}  // namespace relayfleet::study
