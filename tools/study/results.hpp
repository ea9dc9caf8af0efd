#pragma once
// The results table of a batch (docs/design.md §7): one row per (world, trial, method), kept in a
// journal (results.jsonl) that survives the process being killed at any moment.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace relayfleet::study {

struct ResultRow {
  std::string world;              // world label
  int trial = 0;                  // 0-based
  std::uint64_t seed = 0;         // sampling seed of the scenario
  std::string method;             // method entry label (unique in the batch)
  std::string method_name;        // the method itself, e.g. "cvrp"
  int packages = 0;
  int robots = 0;
  std::string status;             // plan status: ok, infeasible, timeout
  double fleet_distance = 0.0;    // m, predicted
  double makespan = 0.0;          // s, predicted
  double packages_per_km = 0.0;   // predicted
  int handoffs = 0;
  double lower_bound = 0.0;       // m
  // (fleet_distance - lower_bound) / lower_bound (0 when the bound is 0) for an ok run; empty
  // for any other, whose distance is not that of a solution (is_ok_row, docs/batch.md).
  std::optional<double> gap;
  double planner_seconds = 0.0;   // s, wall clock (the only column that differs between runs,
                                  // but for rows whose search `stopped` on its time limit)
  std::string stopped;            // how the planner's budget ended (Plan::budget.stopped)
  int plan_violations = 0;        // static validator
  bool simulated = false;
  double sim_fleet_distance = 0.0;  // m, odometry (simulated runs)
  double sim_makespan = 0.0;        // s
  std::string check;              // "pass", "fail", or "" when not simulated
  int violations = 0;             // plan violations + simulation violations
  // Operating limits (docs/design.md §9).
  int delivered = 0;              // packages delivered: simulated when simulated, else planned
  int unserved = 0;               // packages the plan does not serve (infeasible plans)
  double range_use = 0.0;         // largest planned distance / range over the robots; 0 = no range
  std::string reason;             // why the status is not ok ("" when it is)
  std::string reason_kind;        // what the reason is about (Plan::reason_kind; "" when ok)
  // Mixed fleets (docs/batch.md, "Robot kinds"): one entry per kind (robot_kinds), joined by
  // ';', all three empty for a fleet of one kind: "capacity@speed", the kind's predicted
  // distance (m) and the packages its robots' plans deliver.
  std::string robot_kinds;
  std::string kind_distance;
  std::string kind_delivered;

  std::tuple<std::string, int, std::string> key() const { return {world, trial, method}; }
};

/// Whether a run is ok, the one rule by which `run` and the report rank plans and give a gap to
/// the lower bound (docs/batch.md, "Which plans count"): the plan's status is ok, it serves and
/// delivers every package, has no static violation and did not fail its check. Any other plan's
/// distance is not that of a solution of its scenario. tools/report/stats.py applies the same
/// rule to the columns of results.csv.
bool is_ok_row(const ResultRow& row);
/// True for a run whose method does not plan the scenario (status unsupported): never ok, and
/// counted apart from the runs that are not ok (batch's closing lines, the report). The same
/// rule as is_unsupported in tools/report/stats.py.
bool is_unsupported_row(const ResultRow& row);

/// An output that cannot be written (disk full, file too large, read-only or forbidden folder):
/// what() names the file and the OS reason. Not bad input: the same command succeeds once the
/// cause is gone (docs/batch.md, "When the disk is full").
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Column names of results.csv, in order.
const std::vector<std::string>& result_columns();
/// One CSV record (RFC 4180 quoting: a world label with a comma round-trips).
std::string row_to_csv(const ResultRow& row);
std::string row_to_jsonl(const ResultRow& row);  // one line, ending in '\n'

/// Appends whole rows to OUT/results.jsonl: each row is one write of one line, flushed to
/// disk before append returns. A write that fails (ENOSPC, EFBIG, ...) cuts the file back to
/// its last complete row and throws OutputError; the journal then refuses further appends.
/// Not thread-safe: the caller serialises appends.
class Journal {
 public:
  /// Opens (creating) the journal. A trailing partial line left by a killed run is cut off;
  /// the complete rows already there are returned by rows(). OutputError when the file cannot
  /// be opened for appending or cut.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const std::vector<ResultRow>& rows() const { return rows_; }
  void append(const ResultRow& row);

 private:
  std::string path_;
  int fd_ = -1;
  // The first failed append's message, empty while appends succeed. A journal that failed takes
  // no more rows, and every later append reports that first cause: with several threads the one
  // whose error reaches the user may not be the one that met the full disk.
  std::string broken_;
  std::vector<ResultRow> rows_;
};

/// Reads the rows of a results.jsonl (a trailing partial line is ignored); InputError naming
/// file and line for anything else malformed. A row that is not ok has no gap, also when an
/// older journal recorded one.
std::vector<ResultRow> read_journal(const std::string& path);
/// read_journal on text already read; `file` names it in errors.
std::vector<ResultRow> journal_from_text(const std::string& text, const std::string& file);

/// Rows merged from several journals: duplicates of one key must agree (except planner
/// time) or it is an InputError.
std::vector<ResultRow> merge_rows(const std::vector<std::vector<ResultRow>>& parts,
                                  const std::vector<std::string>& sources);

/// CSV text of the rows (header first) in the order given.
std::string rows_to_csv(const std::vector<ResultRow>& rows);

}  // namespace relayfleet::study
