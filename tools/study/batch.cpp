#include "tools/study/batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "planner/core/error.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/text_file.hpp"
#include "planner/world/world.hpp"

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

// OUT/batch.yaml and OUT/shard remember what the journal belongs to.
void claim_output(const BatchConfig& c, const std::string& out, Shard shard) {
  namespace fs = std::filesystem;
  const std::string text = io::read_text_file(c.file);
  const std::string shard_text = std::to_string(shard.index) + "/" + std::to_string(shard.count) + "\n";
  const fs::path batch_copy = fs::path(out) / "batch.yaml", shard_file = fs::path(out) / "shard";
  if (fs::exists(batch_copy)) {
    const bool same = io::read_text_file(batch_copy.string()) == text && fs::exists(shard_file) &&
                      io::read_text_file(shard_file.string()) == shard_text;
    if (!same) {
      throw InputError({out, 0, 0, ""},
                       "this folder holds results of a different batch file or shard; "
                       "use a new output folder (or delete this one)");
    }
    return;
  }
  // The shard file first: batch.yaml marks the folder as claimed, so a kill between the two
  // writes must leave a folder that a resume still recognises.
  io::write_file(shard_file.string(), shard_text);
  io::write_file(batch_copy.string(), text);
  // The order and identity of worlds and methods, for `relayfleet report`.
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
  io::write_file((fs::path(out) / "batch.json").string(), io::to_json_text(meta));
}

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

BatchSummary run_batch(const BatchConfig& c, const std::string& out, int threads, Shard shard,
                       const BatchHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out);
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

  const PipelineOptions options{c.simulate, c.sections.sim, c.sections.check};
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards the journal, the summary, progress and the first error
  std::exception_ptr error;
  auto run_group = [&](const std::vector<RunId>& group) {
    const StudyWorld& w = c.worlds[group.front().world];
    const int t = group.front().trial;
    const Trial trial = make_trial(
        w.label, t, world::sample_scenario(w.world, c.base_seed + static_cast<std::uint64_t>(t)));
    for (const RunId& id : group) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (error) return;
      }
      const MethodRun& m = c.methods[id.method];
      const PipelineResult r = run_pipeline(trial, m, options);
      if (hooks.replay && c.replays == ReplayPolicy::kFirstTrial && t == 0) {
        hooks.replay(trial, r, (std::filesystem::path(out) / "replays" / w.label / m.label).string());
      }
      const ResultRow row = make_row(trial, m, r);
      std::lock_guard<std::mutex> lock(mutex);
      journal.append(row);
      ++summary.ran;
      if (row.check == "fail") ++summary.failed_checks;
      if (hooks.progress) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        hooks.progress({summary.ran, todo, summary.skipped, el});
      }
    }
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < groups.size(); i = next++) {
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

  // The table in canonical order, whatever order the threads finished in.
  std::map<RunKey, const ResultRow*> by_key;
  for (const ResultRow& r : journal.rows()) by_key.emplace(r.key(), &r);
  std::vector<ResultRow> ordered;
  for (const RunId& id : runs) {
    auto it = by_key.find(key_of(c, id));
    if (it != by_key.end()) ordered.push_back(*it->second);
  }
  io::write_file((std::filesystem::path(out) / "results.csv").string(), rows_to_csv(ordered));
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace relayfleet::study
