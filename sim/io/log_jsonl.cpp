#include "sim/io/log_jsonl.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "planner/core/provenance.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/jsonl.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "sim/io/config_io.hpp"

namespace relayfleet::sim::io {
namespace {

namespace rio = ::relayfleet::io;
using rio::DocKind;
using rio::DocNode;
using rio::Document;
using rio::Fields;
using rio::Json;

constexpr const char* kLogFormat = "relayfleet-simlog";
constexpr const char* kSummaryFormat = "relayfleet-summary";

// ---- writing -----------------------------------------------------------------------------------

Json config_json(const SimConfig& c) {
  // The order logs have always had: collisions after max_acceleration.
  Json j;
  for (const SimNumberKey& k : sim_number_keys()) {
    j[k.key] = c.*k.member;
    if (std::string(k.key) == "max_acceleration") j["collisions"] = c.collisions;
  }
  // Only when on, so that the logs of the default event-driven runs keep their header.
  if (c.fixed_steps) j["fixed_steps"] = true;
  return j;
}

Json event_json(const SimEvent& e) {
  Json j;
  j["type"] = "event";
  j["t"] = e.t;
  j["t_start"] = e.t_start;
  j["robot"] = e.robot;
  j["kind"] = e.kind;
  j["packages"] = e.packages;
  j["relay"] = e.relay;
  j["pos"] = rio::point_json(e.pos);
  j["action"] = e.action;
  if (e.kind == "violation") {
    j["violation"] = e.violation;
    j["message"] = e.message;
  }
  return j;
}

// A number as the tree writer writes it, through the JSON library's public serializer, so a
// hand-built line has the same bytes as a dumped one. std::to_chars is not a substitute: its
// shortest digits are the closest to the value, the library's Grisu2 may pick the other of two
// shortest candidates (about 1 in 2,000 full-precision coordinates), which would change logs.
void append_number(double x, std::string* out) {
  if (!std::isfinite(x)) throw std::logic_error("JSON cannot hold the number in a pose sample");
  out->append(Json(x).dump());
}

/// One "poses" line, '\n' included: {"type":"poses","t","pos","load"} as the tree writer writes it
/// compactly, without building the JSON tree (a fleet's sample is thousands of numbers, written
/// twice a second).
void append_poses_line(const PoseSample& p, std::string* out) {
  out->append("{\"type\":\"poses\",\"t\":");
  append_number(p.t, out);
  out->append(",\"pos\":[");
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    out->append(i == 0 ? "[" : ",[");
    append_number(p.pos[i].x, out);
    out->push_back(',');
    append_number(p.pos[i].y, out);
    out->push_back(']');
  }
  out->append("],\"load\":[");
  for (std::size_t i = 0; i < p.load.size(); ++i) {
    if (i > 0) out->push_back(',');
    out->append(std::to_string(p.load[i]));
  }
  out->append("]}\n");
}

/// The summary keys, in file order, after whatever the caller put first.
void add_summary(const SimSummary& s, Json* j) {
  (*j)["method"] = s.method;
  (*j)["fleet_distance"] = s.fleet_distance;
  (*j)["makespan"] = s.makespan;
  (*j)["delivered"] = s.delivered;
  (*j)["packages"] = s.packages;
  (*j)["robot_distance"] = s.robot_distance;
  (*j)["violations"] = s.violations;
  Json kinds = Json::object();
  for (const auto& [name, count] : s.violation_kinds) kinds[name] = count;
  (*j)["violation_kinds"] = kinds;
  (*j)["sim_seconds"] = s.sim_seconds;
  (*j)["steps"] = s.steps;
  if (s.limits) {
    (*j)["late"] = s.late;
    (*j)["undelivered"] = s.undelivered;
    if (!s.range_use.empty()) (*j)["range_use"] = s.range_use;
  }
}

// ---- reading -----------------------------------------------------------------------------------

/// The keys of a summary, after the "format"/"version" or "type" key that comes first.
std::vector<std::string> summary_keys(const char* first, const char* second = nullptr) {
  std::vector<std::string> keys = {first};
  if (second != nullptr) keys.emplace_back(second);
  for (const char* k : {"method", "fleet_distance", "makespan", "delivered", "packages",
                        "robot_distance", "violations", "violation_kinds", "sim_seconds", "steps",
                        "late", "undelivered", "range_use"}) {
    keys.emplace_back(k);
  }
  return keys;
}

SimSummary summary_from(const Fields& f) {
  const Document& doc = f.doc();
  constexpr int kMaxInt = std::numeric_limits<int>::max();
  SimSummary s;
  f.read("method", &s.method);
  s.fleet_distance = f.number("fleet_distance");
  s.makespan = f.number("makespan");
  s.delivered = static_cast<int>(f.integer("delivered", 0, kMaxInt));
  s.packages = static_cast<int>(f.integer("packages", 0, kMaxInt));
  s.robot_distance = f.numbers("robot_distance");
  s.violations = static_cast<int>(f.integer("violations", 0, kMaxInt));
  if (const DocNode* k = f.optional("violation_kinds")) {
    const Fields kinds = Fields::any_keys(doc, *k, f.path_of("violation_kinds"));
    for (const auto& [name, count] : k->members) {
      s.violation_kinds[name] = static_cast<int>(kinds.integer(name, 0, kMaxInt));
    }
  }
  s.sim_seconds = f.number("sim_seconds");
  s.steps = f.integer("steps", 0);
  s.limits = f.optional("undelivered") != nullptr;
  f.read("late", &s.late, 0, kMaxInt);
  f.read("undelivered", &s.undelivered, 0, kMaxInt);
  if (f.optional("range_use") != nullptr) s.range_use = f.numbers("range_use");
  return s;
}

void read_header(const Document& doc, SimLog* log) {
  rio::check_format(doc, kLogFormat, kSimLogVersion);
  const Fields f(doc, doc.root, "",
                 {"format", "version", "method", "robots", "packages", "scenario_hash", "plan_hash",
                  "config"});
  log->method = f.text("method");
  log->robots = static_cast<int>(f.integer("robots", 0, rio::kMaxRobots));
  log->packages = static_cast<int>(f.integer("packages", 0, rio::kMaxGoals));
  log->scenario_hash = f.uint64("scenario_hash");
  log->plan_hash = f.uint64("plan_hash");
  log->config = logged_sim_config_from(Fields(doc, f.required("config"), "config", sim_config_keys()));
}

SimEvent event_from(const Document& doc) {
  const Fields f(doc, doc.root, "",
                 {"type", "t", "t_start", "robot", "kind", "packages", "relay", "pos", "action",
                  "violation", "message"});
  constexpr int kMaxInt = std::numeric_limits<int>::max();
  SimEvent e;
  e.t = f.number("t");
  e.t_start = f.number("t_start");
  e.robot = static_cast<int>(f.integer("robot", -1, kMaxInt));
  e.kind = f.text("kind");
  e.packages = f.integers("packages");
  e.relay = static_cast<int>(f.integer("relay", -1, kMaxInt));
  e.pos = f.point("pos");
  e.action = static_cast<int>(f.integer("action", -1, kMaxInt));
  f.read("violation", &e.violation);
  f.read("message", &e.message);
  return e;
}

PoseSample poses_from(const Document& doc, int robots) {
  const Fields f(doc, doc.root, "", {"type", "t", "pos", "load"});
  PoseSample p;
  p.t = f.number("t");
  p.pos = f.points("pos");
  p.load = f.integers("load");
  if (static_cast<int>(p.pos.size()) != robots) {
    rio::fail(doc, f.required("pos"), "pos",
              "expected " + std::to_string(robots) + " positions, one per robot");
  }
  if (p.load.size() != p.pos.size()) {
    rio::fail(doc, f.required("load"), "load", "expected one load per robot");
  }
  return p;
}

/// Reads one body line into the log; returns true for the summary line.
bool read_body_line(const Document& doc, SimLog* log) {
  const DocNode* type_node = doc.root.kind == DocKind::kObject ? doc.root.find("type") : nullptr;
  if (type_node == nullptr) rio::fail(doc, doc.root, "type", "expected a line with a 'type' key");
  const std::string type = rio::Value(doc, *type_node, "type").text();
  if (type == "event") {
    log->events.push_back(event_from(doc));
  } else if (type == "poses") {
    log->poses.push_back(poses_from(doc, log->robots));
  } else if (type == "summary") {
    log->summary = summary_from(Fields(doc, doc.root, "", summary_keys("type")));
    return true;
  } else {
    rio::fail(doc, *type_node, "type", "expected event, poses or summary, got \"" + type + "\"");
  }
  return false;
}

}  // namespace

namespace {

std::string header_line(const SimLog& log) {
  Json header;
  header["format"] = kLogFormat;
  header["version"] = kSimLogVersion;
  header["method"] = log.method;
  header["robots"] = log.robots;
  header["packages"] = log.packages;
  header["scenario_hash"] = log.scenario_hash;
  header["plan_hash"] = log.plan_hash;
  header["config"] = config_json(log.config);
  return rio::to_json_line(header) + "\n";
}

std::string summary_line(const SimSummary& s) {
  Json summary;
  summary["type"] = "summary";
  add_summary(s, &summary);
  return rio::to_json_line(summary) + "\n";
}

}  // namespace

std::string log_to_jsonl(const SimLog& log) {
  std::string out = header_line(log);
  // Merge events and poses by time; at equal times events come first, as a pose sample at an
  // event's time shows the state after it (the order the simulator hands them to a sink).
  std::size_t e = 0;
  std::size_t p = 0;
  while (e < log.events.size() || p < log.poses.size()) {
    const bool take_event =
        p == log.poses.size() || (e < log.events.size() && log.events[e].t <= log.poses[p].t);
    if (take_event) {
      out += rio::to_json_line(event_json(log.events[e++])) + "\n";
    } else {
      append_poses_line(log.poses[p++], &out);
    }
  }
  out += summary_line(log.summary);
  return out;
}

struct LogFileWriter::Impl {
  explicit Impl(const std::string& path) : file(path) {}
  rio::AtomicFileWriter file;
  std::string line;  // scratch
};

LogFileWriter::LogFileWriter(const std::string& path, const SimLog& header)
    : impl_(std::make_unique<Impl>(path)) {
  impl_->file.write(header_line(header));
}

LogFileWriter::~LogFileWriter() = default;

void LogFileWriter::event(const SimEvent& event) {
  impl_->file.write(rio::to_json_line(event_json(event)) + "\n");
}

void LogFileWriter::poses(const PoseSample& poses) {
  impl_->line.clear();
  append_poses_line(poses, &impl_->line);
  impl_->file.write(impl_->line);
}

const std::string& LogFileWriter::temp_path() const { return impl_->file.temp_path(); }

void LogFileWriter::finish(const SimSummary& summary) {
  impl_->file.write(summary_line(summary));
  impl_->file.commit();
}

namespace {

// Reads a log's lines in order: the header, the body, the summary.
class LogReader {
 public:
  void line(const Document& doc, int line_no) {
    last_line_ = line_no;
    if (!have_header_) {
      read_header(doc, &log_);
      have_header_ = true;
    } else if (have_summary_) {
      rio::fail(doc, doc.root, "type", "expected nothing after the summary line");
    } else {
      have_summary_ = read_body_line(doc, &log_);
    }
  }

  SimLog finish(const std::string& file) {
    if (!have_header_)
      throw InputError({file, 1, 0, "format"}, "empty log: expected a header line");
    if (!have_summary_) {
      throw InputError({file, last_line_, 0, "type"}, "the log ends without its summary line");
    }
    // The summary line leaves out the hashes its header holds.
    log_.summary.scenario_hash = log_.scenario_hash;
    log_.summary.plan_hash = log_.plan_hash;
    return std::move(log_);
  }

 private:
  SimLog log_;
  bool have_header_ = false;
  bool have_summary_ = false;
  int last_line_ = 0;
};

}  // namespace

SimLog log_from_jsonl(const std::string& text, const std::string& file) {
  LogReader reader;
  rio::read_json_lines(text, file, [&](const Document& doc, int line) { reader.line(doc, line); });
  return reader.finish(file);
}

SimLog load_log_file(const std::string& path) {
  // Read as a stream: a log of a large fleet can be gigabytes, and only its lines' content is kept.
  LogReader reader;
  rio::read_json_lines_file(path, [&](const Document& doc, int line) { reader.line(doc, line); });
  return reader.finish(path);
}

void save_log_file(const std::string& path, const SimLog& log) {
  rio::write_file_atomic(path, log_to_jsonl(log));
}

std::string summary_to_json(const SimSummary& summary) {
  Json j;
  j["format"] = kSummaryFormat;
  const bool v2 = summary.scenario_hash != 0 || summary.plan_hash != 0;
  j["version"] = v2 ? 2 : 1;
  // Provenance (docs/formats.md): absent when unknown, as in summaries written before it.
  if (summary.scenario_hash != 0) j["scenario_hash"] = summary.scenario_hash;
  if (summary.plan_hash != 0) j["plan_hash"] = summary.plan_hash;
  add_summary(summary, &j);
  return rio::to_json_text(j);
}

SimSummary summary_from_doc(const Document& doc) {
  rio::check_format(doc, kSummaryFormat, kSummaryVersion);
  std::vector<std::string> keys = summary_keys("format", "version");
  keys.insert(keys.begin() + 2, {"scenario_hash", "plan_hash"});
  const Fields f(doc, doc.root, "", keys);
  if (f.integer("version") < 2) {
    for (const char* key : {"scenario_hash", "plan_hash"}) {
      f.forbid(key, std::string("'") + key + "' is a version-2 key; this file says version 1");
    }
  }
  SimSummary s = summary_from(f);
  f.read("scenario_hash", &s.scenario_hash);
  f.read("plan_hash", &s.plan_hash);
  return s;
}

SimSummary load_summary_file(const std::string& path) {
  return summary_from_doc(rio::load_json_file(path, rio::kSummaryFileLimit));
}

void save_summary_file(const std::string& path, const SimSummary& summary) {
  rio::write_file_atomic(path, summary_to_json(summary));
}

SimLog stamped(SimLog log, const Scenario& scenario, const Plan& plan) {
  log.scenario_hash = log.summary.scenario_hash = rio::scenario_hash(scenario);
  log.plan_hash = log.summary.plan_hash = rio::plan_hash(plan);
  return log;
}

void require_summary_for(const Plan& plan, const std::string& plan_file, const SimSummary& summary,
                         const std::string& summary_file) {
  require_tie({.file = summary_file,
               .key = "plan_hash",
               .recorded_as = "is a run of plan",
               .recorded = summary.plan_hash,
               .input = plan_file,
               .actual = rio::plan_hash(plan),
               .hint = "check a plan against the summary of its own run"});
  require_tie({.file = summary_file,
               .key = "scenario_hash",
               .recorded_as = "is a run of scenario",
               .recorded = summary.scenario_hash,
               .input = plan_file,
               .actual = plan.source.scenario_hash,
               .actual_as = "was planned for scenario",
               .hint = "check a plan against the summary of its own run"});
}

SimLog log_header(const Scenario& scenario, const Plan& plan, const SimConfig& config) {
  SimLog log;
  log.method = plan.method;
  log.robots = scenario.fleet_size();
  log.packages = scenario.packages();
  log.config = config;
  return stamped(std::move(log), scenario, plan);
}

}  // namespace relayfleet::sim::io
