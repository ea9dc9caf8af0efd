#include "tools/study/run_files.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "planner/core/error.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "sim/io/log_jsonl.hpp"

namespace relayfleet::study {

void require_writable(const std::string& path, const std::string& key) {
  const auto parent = std::filesystem::path(path).parent_path();
  const auto dir = parent.empty() ? std::filesystem::path(".") : parent;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0) {
    throw InputError({path, 0, 0, key}, "cannot write into " + dir.string());
  }
}

void write_run_files(const Scenario& scenario, const PipelineResult& run, const std::string& dir,
                     const render::RenderOptions* render, const render::ProgressFn& progress) {
  const auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  io::write_file(path("scenario.json"), io::scenario_to_json(scenario));
  io::write_file(path("plan.json"), io::plan_to_json(run.plan));
  if (!run.simulated) return;
  io::write_file(path("log.jsonl"), sim::io::log_to_jsonl(run.log));
  io::write_file(path("summary.json"), sim::io::summary_to_json(run.log.summary));
  if (render == nullptr) return;
  render::render_replay(scenario, run.plan, run.log, *render, path("replay.mp4"), progress);
  render::render_still(scenario, run.plan, run.log, *render, path("still.png"));
}

}  // namespace relayfleet::study
