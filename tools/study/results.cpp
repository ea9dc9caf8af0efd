#include "tools/study/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <limits>
#include <cstring>
#include <filesystem>

#include "planner/core/error.hpp"
#include "planner/io/csv.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/jsonl.hpp"
#include "planner/io/text_file.hpp"

namespace relayfleet::study {
namespace {

io::Json row_json(const ResultRow& r) {
  io::Json j;
  j["world"] = r.world;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["method"] = r.method;
  j["method_name"] = r.method_name;
  j["packages"] = r.packages;
  j["robots"] = r.robots;
  j["status"] = r.status;
  j["fleet_distance"] = r.fleet_distance;
  j["makespan"] = r.makespan;
  j["packages_per_km"] = r.packages_per_km;
  j["handoffs"] = r.handoffs;
  j["lower_bound"] = r.lower_bound;
  j["gap"] = r.gap ? io::Json(*r.gap) : io::Json(nullptr);
  j["planner_seconds"] = r.planner_seconds;
  j["stopped"] = r.stopped;
  j["plan_violations"] = r.plan_violations;
  j["simulated"] = r.simulated;
  j["sim_fleet_distance"] = r.sim_fleet_distance;
  j["sim_makespan"] = r.sim_makespan;
  j["check"] = r.check;
  j["violations"] = r.violations;
  j["delivered"] = r.delivered;
  j["unserved"] = r.unserved;
  j["range_use"] = r.range_use;
  j["reason"] = r.reason;
  j["reason_kind"] = r.reason_kind;
  j["robot_kinds"] = r.robot_kinds;
  j["kind_distance"] = r.kind_distance;
  j["kind_delivered"] = r.kind_delivered;
  return j;
}

ResultRow row_from_doc(const io::Document& doc) {
  const io::Fields f(doc, doc.root, "", result_columns());
  constexpr long long kMaxInt = std::numeric_limits<int>::max();
  auto integer = [&](const char* k) { return static_cast<int>(f.integer(k, -kMaxInt, kMaxInt)); };
  ResultRow r;
  r.world = f.text("world");
  r.trial = integer("trial");
  r.seed = f.uint64("seed");
  r.method = f.text("method");
  r.method_name = f.text("method_name");
  r.packages = integer("packages");
  r.robots = integer("robots");
  r.status = f.text("status");
  r.fleet_distance = f.number("fleet_distance");
  r.makespan = f.number("makespan");
  r.packages_per_km = f.number("packages_per_km");
  r.handoffs = integer("handoffs");
  r.lower_bound = f.number("lower_bound");
  // null for a run that is not ok (a journal written before that rule has a number there, which
  // is dropped below).
  if (f.required("gap").kind != io::DocKind::kNull) r.gap = f.number("gap");
  r.planner_seconds = f.number("planner_seconds");
  f.read("stopped", &r.stopped);  // absent in journals written before budgets were recorded
  r.plan_violations = integer("plan_violations");
  r.simulated = f.boolean("simulated");
  r.sim_fleet_distance = f.number("sim_fleet_distance");
  r.sim_makespan = f.number("sim_makespan");
  r.check = f.text("check");
  r.violations = integer("violations");
  r.delivered = integer("delivered");
  r.unserved = integer("unserved");
  r.range_use = f.number("range_use");
  r.reason = f.text("reason");
  f.read("reason_kind", &r.reason_kind);  // absent in journals written before reason kinds
  // Absent in journals written before robot kinds were recorded.
  f.read("robot_kinds", &r.robot_kinds);
  f.read("kind_distance", &r.kind_distance);
  f.read("kind_delivered", &r.kind_delivered);
  if (!is_ok_row(r)) r.gap.reset();
  return r;
}

// The complete rows of a journal's text; *complete_bytes receives the length they cover (a
// partial last line, cut off by a kill, is left out and redone on resume).
std::vector<ResultRow> parse_journal(const std::string& path, const std::string& text,
                                     std::size_t* complete_bytes) {
  std::vector<ResultRow> rows;
  *complete_bytes = io::read_json_lines(
      text, path, [&](const io::Document& doc, int) { rows.push_back(row_from_doc(doc)); },
      {.skip_partial_tail = true});
  return rows;
}

}  // namespace

const std::vector<std::string>& result_columns() {
  // The keys of row_json, in its order.
  static const std::vector<std::string> kColumns = {"world",
                                                    "trial",
                                                    "seed",
                                                    "method",
                                                    "method_name",
                                                    "packages",
                                                    "robots",
                                                    "status",
                                                    "fleet_distance",
                                                    "makespan",
                                                    "packages_per_km",
                                                    "handoffs",
                                                    "lower_bound",
                                                    "gap",
                                                    "planner_seconds",
                                                    "stopped",
                                                    "plan_violations",
                                                    "simulated",
                                                    "sim_fleet_distance",
                                                    "sim_makespan",
                                                    "check",
                                                    "violations",
                                                    "delivered",
                                                    "unserved",
                                                    "range_use",
                                                    "reason",
                                                    "reason_kind",
                                                    "robot_kinds",
                                                    "kind_distance",
                                                    "kind_delivered"};
  return kColumns;
}

bool is_unsupported_row(const ResultRow& r) { return r.status == "unsupported"; }

bool is_ok_row(const ResultRow& r) {
  return r.status == "ok" && r.unserved == 0 && r.delivered == r.packages &&
         r.plan_violations == 0 && r.check != "fail";
}

std::string row_to_csv(const ResultRow& row) {
  const io::Json j = row_json(row);
  std::vector<std::string> fields;
  for (const std::string& key : result_columns()) {
    const io::Json& v = j.at(key);
    // A value that is null (the gap of a run that is not ok) is an empty field.
    fields.push_back(v.is_string() ? v.get<std::string>() : v.is_null() ? "" : v.dump());
  }
  return io::csv_record(fields);
}

std::string row_to_jsonl(const ResultRow& row) { return io::to_json_line(row_json(row)) + "\n"; }

Journal::Journal(const std::string& path) : path_(path) {
  const std::string text = std::filesystem::exists(path)
                               ? io::read_text_file(path, io::kJournalFileLimit)
                               : std::string();
  std::size_t complete = 0;
  rows_ = parse_journal(path, text, &complete);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot open " + path + " for appending: " + std::strerror(errno));
  if (complete < text.size() && ::ftruncate(fd_, static_cast<off_t>(complete)) != 0) {
    throw OutputError("cannot cut a partial row off " + path + ": " + std::strerror(errno));
  }
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const ResultRow& row) {
  if (!broken_.empty()) throw OutputError(broken_);
  const std::string line = row_to_jsonl(row);
  // Where the row starts: a failed write is cut back to here, so that the file never holds a
  // partial row followed by complete ones (a resume would read that as a malformed line).
  const off_t start = ::lseek(fd_, 0, SEEK_END);
  std::size_t done = 0;
  int error = start < 0 ? errno : 0;
  while (error == 0 && done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (error == 0 && ::fdatasync(fd_) != 0) error = errno;
  if (error != 0) {
    broken_ = "cannot append to " + path_ + ": " + std::strerror(error);
    if (done > 0 && done < line.size() && ::ftruncate(fd_, start) != 0) {
      broken_ += " (the partial row left at its end is cut off on resume)";
    }
    throw OutputError(broken_);
  }
  rows_.push_back(row);
}

std::vector<ResultRow> read_journal(const std::string& path) {
  return journal_from_text(io::read_text_file(path, io::kJournalFileLimit), path);
}

std::vector<ResultRow> journal_from_text(const std::string& text, const std::string& file) {
  std::size_t complete = 0;
  return parse_journal(file, text, &complete);
}

std::vector<ResultRow> merge_rows(const std::vector<std::vector<ResultRow>>& parts,
                                  const std::vector<std::string>& sources) {
  std::map<std::tuple<std::string, int, std::string>, std::pair<ResultRow, std::string>> seen;
  std::vector<ResultRow> out;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (const ResultRow& r : parts[p]) {
      const auto [it, fresh] = seen.emplace(r.key(), std::make_pair(r, sources[p]));
      if (fresh) {
        out.push_back(r);
        continue;
      }
      ResultRow a = it->second.first, b = r;
      a.planner_seconds = b.planner_seconds = 0.0;
      if (row_to_csv(a) != row_to_csv(b)) {
        throw InputError({sources[p], 0, 0, ""},
                         "row (" + r.world + ", trial " + std::to_string(r.trial) + ", " + r.method +
                             ") disagrees with the same row in " + it->second.second);
      }
    }
  }
  return out;
}

std::string rows_to_csv(const std::vector<ResultRow>& rows) {
  std::string out = io::csv_record(result_columns());
  for (const auto& r : rows) out += row_to_csv(r);
  return out;
}

}  // namespace relayfleet::study
