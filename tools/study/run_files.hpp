#pragma once
// The files of one logged run in a folder: scenario, plan, log, summary, replay and still.

#include <string>

#include "planner/core/scenario.hpp"
#include "render/replay.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::study {

/// Throws InputError at `key` (naming `path`) when the folder `path` is to be written in cannot
/// be created or written: checked before a long job (a replay) rather than after it.
void require_writable(const std::string& path, const std::string& key);

/// Writes dir/{scenario.json, plan.json} and, for a simulated run, dir/{log.jsonl,
/// summary.json}; when `render` is set, also dir/replay.mp4 and dir/still.png.
void write_run_files(const Scenario& scenario, const PipelineResult& run, const std::string& dir,
                     const render::RenderOptions* render, const render::ProgressFn& progress = {});

}  // namespace relayfleet::study
