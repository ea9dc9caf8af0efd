#pragma once
// Simulation logs as JSON Lines and run summaries as JSON (docs/design.md §5, §8).
//
// Log ("relayfleet-simlog", version 1), one JSON object per line:
//   {"format","version","method","robots","packages","scenario_hash","plan_hash","config":{...}}
//   {"type":"event","t","t_start","robot","kind","packages","relay","pos","action"[,"violation",
//    "message"]}                                  ... and
//   {"type":"poses","t","pos":[[x,y],...],"load":[...]}   in time order, then last
//   {"type":"summary", <the summary keys below>}
// Summary ("relayfleet-summary", version 2): format, version, scenario_hash, plan_hash, method,
// fleet_distance, makespan, delivered, packages, robot_distance, violations, violation_kinds,
// sim_seconds, steps. The log's summary line leaves out the hashes: its header holds them.
// Numbers are written in nlohmann's shortest round-trip form, so equal logs give equal bytes.

#include <cstdint>
#include <memory>
#include <string>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/io/doc.hpp"
#include "sim/log.hpp"

namespace relayfleet::sim::io {

inline constexpr int kSimLogVersion = 1;
// Version 2 adds the run's `scenario_hash` and `plan_hash`; a summary without them is written as
// version 1, as before they existed.
inline constexpr int kSummaryVersion = 2;

/// The whole log as JSON Lines text (each line ends in '\n').
std::string log_to_jsonl(const SimLog& log);
/// Rebuilds a log from its JSON Lines text. Throws InputError naming `file`, the line of the
/// file, the column and the key on bad input, a wrong format, or a version newer than this
/// reader's. Blank lines are skipped.
SimLog log_from_jsonl(const std::string& text, const std::string& file);
SimLog load_log_file(const std::string& path);
/// Writes atomically (the file is either the old or the new one, never partial).
void save_log_file(const std::string& path, const SimLog& log);

/// Writes a log file while the simulation runs: pass it to simulate() as the sink. The header
/// (from `header`'s method, robots, packages, hashes and config) goes first, then every event
/// and pose sample as it comes, then the summary at finish(), which puts the file in place: the
/// bytes are those of log_to_jsonl for the same log, and until finish() `path` is untouched (an
/// unfinished writer removes its temporary file). Throws InputError{file = path} when the file
/// cannot be written.
class LogFileWriter : public LogSink {
 public:
  LogFileWriter(const std::string& path, const SimLog& header);
  ~LogFileWriter() override;
  void event(const SimEvent& event) override;
  void poses(const PoseSample& poses) override;
  void finish(const SimSummary& summary);
  /// The temporary file the lines go to until finish().
  const std::string& temp_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The summary as a pretty JSON document ending in '\n'.
std::string summary_to_json(const SimSummary& summary);
SimSummary summary_from_doc(const relayfleet::io::Document& doc);
SimSummary load_summary_file(const std::string& path);
void save_summary_file(const std::string& path, const SimSummary& summary);

/// The log with its scenario and plan hashes (planner/io/hashes.hpp) filled in, in its header
/// and its summary.
SimLog stamped(SimLog log, const Scenario& scenario, const Plan& plan);

/// Throws InputError (exit 2) naming both files when `summary`, read from `summary_file`, is of
/// a run of another plan than `plan` (read from `plan_file`), or of another scenario than the
/// one the plan records. A hash either file does not record (older files) is not compared.
void require_summary_for(const Plan& plan, const std::string& plan_file, const SimSummary& summary,
                         const std::string& summary_file);
/// A log with only what its header line holds: the plan's method, the fleet and package counts,
/// the hashes and `config` (for LogFileWriter).
SimLog log_header(const Scenario& scenario, const Plan& plan, const SimConfig& config);

}  // namespace relayfleet::sim::io
