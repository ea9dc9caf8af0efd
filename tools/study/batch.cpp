#include "tools/study/batch.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "planner/core/error.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "tools/study/run_files.hpp"

namespace relayfleet::study {
namespace {

struct RunId {
  std::size_t world = 0;
  int trial = 0;
  std::size_t method = 0;
};

using RunKey = std::tuple<std::string, int, std::string>;

RunKey key_of(const BatchConfig& c, const RunId& id) {
  return {c.worlds[id.world].label, id.trial, c.methods[id.method].label};
}

std::vector<RunId> shard_runs(const BatchConfig& c, Shard shard) {
  std::vector<RunId> runs;
  std::size_t index = 0;
  for (std::size_t w = 0; w < c.worlds.size(); ++w) {
    for (int t = 0; t < c.trials; ++t) {
      for (std::size_t m = 0; m < c.methods.size(); ++m, ++index) {
        if (index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1)) {
          runs.push_back({w, t, m});
        }
      }
    }
  }
  return runs;
}

// io::write_file for the batch's outputs: a file that cannot be written is an OutputError (the
// environment, not the input, is at fault).
void write_output(const std::string& path, const std::string& content) {
  try {
    io::write_file(path, content);
  } catch (const InputError& e) {
    throw OutputError(e.what());
  }
}

// The order and identity of worlds and methods, for `relayfleet report`.
std::string batch_meta(const BatchConfig& c) {
  io::Json meta;
  meta["format"] = "relayfleet-batch";
  meta["version"] = 1;
  meta["name"] = c.name;
  meta["trials"] = c.trials;
  meta["seed"] = c.base_seed;
  meta["simulate"] = c.simulate;
  io::Json worlds = io::Json::array(), methods = io::Json::array();
  for (const auto& w : c.worlds) worlds.push_back(w.label);
  for (const auto& m : c.methods) {
    io::Json params = io::Json::object();
    for (const auto& [k, v] : m.params.list()) params[k] = io::param_value_json(v);
    methods.push_back({{"label", m.label}, {"method", m.method->name}, {"params", params}});
  }
  meta["worlds"] = worlds;
  meta["methods"] = methods;
  return io::to_json_text(meta);
}

// OUT/batch.yaml and OUT/shard remember what the journal belongs to.
void claim_output(const BatchConfig& c, const std::string& out, Shard shard) {
  namespace fs = std::filesystem;
  const std::string text = io::read_text_file(c.file);
  const std::string shard_text =
      std::to_string(shard.index) + "/" + std::to_string(shard.count) + "\n";
  const fs::path batch_copy = fs::path(out) / "batch.yaml", shard_file = fs::path(out) / "shard";
  const fs::path meta_file = fs::path(out) / "batch.json";
  if (fs::exists(batch_copy)) {
    const bool same = io::read_text_file(batch_copy.string()) == text && fs::exists(shard_file) &&
                      io::read_text_file(shard_file.string()) == shard_text;
    if (!same) {
      throw InputError({out, 0, 0, ""},
                       "this folder holds results of a different batch file or shard; "
                       "use a new output folder (or delete this one)");
    }
    // A folder claimed before batch.json came last may lack it.
    if (!fs::exists(meta_file)) write_output(meta_file.string(), batch_meta(c));
    return;
  }
  // batch.yaml last: it marks the folder as claimed, so a kill or a failed write before it
  // leaves a folder that is claimed afresh, and one after it a folder that a resume recognises.
  write_output(shard_file.string(), shard_text);
  write_output(meta_file.string(), batch_meta(c));
  write_output(batch_copy.string(), text);
}

std::string errno_text(int error) { return std::strerror(error); }

}  // namespace

Shard parse_shard(const std::string& text, const std::string& source) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError({"command line", 0, 0, source}, "expected K/N such as 2/8, got \"" + text + "\"");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError({"command line", 0, 0, source}, "expected 1 <= K <= N, got \"" + text + "\"");
  }
  return s;
}

std::size_t BatchControl::request_stop() {
  std::lock_guard<std::mutex> lock(state_);
  stop_ = true;
  return running_;
}

bool BatchControl::stop_requested() const {
  std::lock_guard<std::mutex> lock(state_);
  return stop_;
}

bool BatchControl::begin_run() {
  std::lock_guard<std::mutex> lock(state_);
  if (stop_) return false;
  ++running_;
  return true;
}

void BatchControl::end_run() {
  std::lock_guard<std::mutex> lock(state_);
  --running_;
}

FolderLock::FolderLock(const std::string& folder) {
  const std::string path = (std::filesystem::path(folder) / "batch.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot create " + path + ": " + errno_text(errno));
  int rc = 0;
  while ((rc = ::flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int error = errno;
    char holder[256] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    std::string who = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK) throw OutputError("cannot lock " + path + ": " + errno_text(error));
    throw FolderBusyError(folder + " is in use by another batch (" +
                          (who.empty() ? "process unknown" : who) + ", which holds " + path +
                          "): wait for it to finish or stop it, or use another output folder");
  }
  // Who holds the lock, for the message of a batch refused (best effort: the lock is the flock).
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const std::string me =
      "pid " + std::to_string(::getpid()) + " on " + (host[0] ? host : "?") + "\n";
  // Best effort: the flock is the lock; a full disk shows up in the batch's own writes.
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t written = ::pwrite(fd_, me.data(), me.size(), 0);
    static_cast<void>(written);
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

BatchSummary run_batch(const BatchConfig& c, const std::string& out, int threads, Shard shard,
                       const BatchHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw OutputError("cannot create folder " + out + ": " + ec.message());
  const FolderLock folder_lock(out);
  claim_output(c, out, shard);
  Journal journal((std::filesystem::path(out) / "results.jsonl").string());

  const auto runs = shard_runs(c, shard);
  std::set<RunKey> finished;
  for (const ResultRow& r : journal.rows()) finished.insert(r.key());
  // The unfinished runs grouped by trial (in canonical order): a trial's scenario and bounds
  // are computed once, by the thread that takes the group.
  std::vector<std::vector<RunId>> groups;
  std::size_t todo = 0;
  for (const RunId& id : runs) {
    if (finished.count(key_of(c, id))) continue;
    const bool same_trial = !groups.empty() && groups.back().front().world == id.world &&
                            groups.back().front().trial == id.trial;
    if (!same_trial) groups.emplace_back();
    groups.back().push_back(id);
    ++todo;
  }
  BatchSummary summary;
  summary.runs = runs.size();
  summary.skipped = runs.size() - todo;

  // Rows need only the summary: pose samples are kept for the runs that are replayed only, so
  // memory stays flat however long the missions.
  PipelineOptions options;
  options.simulate = c.simulate;
  options.sim = c.sections.sim;
  options.check = c.sections.check;
  options.keep_poses = false;
  BatchControl no_control;
  BatchControl& control = hooks.control ? *hooks.control : no_control;
  std::atomic<std::size_t> next{0};
  // Guards the journal, the summary, progress and the first error.
  std::mutex& mutex = control.journal_mutex();
  std::exception_ptr error;
  auto run_group = [&](const std::vector<RunId>& group) {
    const StudyWorld& w = c.worlds[group.front().world];
    const int t = group.front().trial;
    const Trial trial = make_trial(
        w.label, t,
        io::sample_world_file(w.path, w.world, c.base_seed + static_cast<std::uint64_t>(t),
                              w.limits.keys()),
        w.path);
    for (const RunId& id : group) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (error) return;
      }
      if (!control.begin_run()) return;
      // The run is in progress until its row is journalled (or it throws).
      struct Running {
        BatchControl& control;
        bool active = true;
        void end() {
          if (active) control.end_run();
          active = false;
        }
        ~Running() { end(); }
      } running{control};
      const MethodRun& m = c.methods[id.method];
      const bool replay = hooks.replay && c.replays == ReplayPolicy::kFirstTrial && t == 0;
      PipelineOptions run_options = options;
      run_options.keep_poses = replay;  // a replay draws the poses; a row needs none
      const PipelineResult r = run_pipeline(trial, m, run_options);
      if (replay) {
        try {
          hooks.replay(trial, r,
                       (std::filesystem::path(out) / "replays" / w.label / m.label).string());
        } catch (const InputError& e) {
          throw OutputError(e.what());  // the replay's files could not be written
        }
      }
      const ResultRow row = make_row(trial, m, r);
      std::lock_guard<std::mutex> lock(mutex);
      journal.append(row);
      running.end();
      ++summary.ran;
      if (row.check == "fail") ++summary.failed_checks;
      if (hooks.progress) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        hooks.progress({summary.ran, todo, summary.skipped, el});
      }
    }
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < groups.size() && !control.stop_requested(); i = next++) {
      try {
        run_group(groups[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(groups.size())));
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  summary.stopped = summary.ran < todo;  // only a stop leaves runs undone without an error

  // The table in canonical order, whatever order the threads finished in.
  std::map<RunKey, const ResultRow*> by_key;
  for (const ResultRow& r : journal.rows()) by_key.emplace(r.key(), &r);
  std::vector<ResultRow> ordered;
  for (const RunId& id : runs) {
    auto it = by_key.find(key_of(c, id));
    if (it != by_key.end()) ordered.push_back(*it->second);
  }
  write_output((std::filesystem::path(out) / "results.csv").string(), rows_to_csv(ordered));
  summary.rows = std::move(ordered);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

std::function<void(const Trial&, const PipelineResult&, const std::string& dir)> run_files_hook(
    const BatchConfig& config) {
  const render::io::RenderSettings render = config.sections.render;
  return [render](const Trial& t, const PipelineResult& r, const std::string& dir) {
    write_run_files(t.scenario, r, dir, render.enabled ? &render.options : nullptr);
  };
}

}  // namespace relayfleet::study
