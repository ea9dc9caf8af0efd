#pragma once
// The main job (`relayfleet run CONFIG.yaml`): one scenario, every method of the config planned,
// validated, simulated and checked; every run's files, replays, a side-by-side still and a
// comparison table written into one folder (docs/design.md §8).

#include <functional>
#include <string>
#include <vector>

#include "tools/study/config.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::study {

struct MethodOutcome {
  std::string label;
  PipelineResult run;
};

struct RunJobHooks {
  std::function<void(const Trial&)> started;                       // scenario and bounds ready
  std::function<void(const std::string& label)> planning;          // before each method
  std::function<void(const MethodOutcome&, const std::string& dir)> finished;  // files written
  std::function<void(const std::string& label, int frame, int total)> rendering;
  // The planner's progress callback for a method, if any (called before it plans, with the
  // method's time limit in s, 0 = none).
  std::function<SearchClock::Callback(const std::string& label, double time_limit)> progress;
  std::function<void(const std::string& label)> planned;  // the plan is made, before simulating
};

struct RunJobResult {
  Trial trial;
  std::vector<MethodOutcome> outcomes;  // in config order
  std::vector<std::vector<std::string>> comparison;  // header row first (comparison.csv)
  bool passed = true;                   // every plan valid and every check passed
};

/// Runs the job into `out`: scenario.json, bound.json, <label>/{plan.json, log.jsonl,
/// summary.json[, replay.mp4, still.png]}, comparison.csv and (when rendering)
/// comparison.png. `render` = false skips replays and stills whatever the config says.
RunJobResult run_job(const RunConfig& config, const std::string& out, bool render,
                     const RunJobHooks& hooks = {});

}  // namespace relayfleet::study
