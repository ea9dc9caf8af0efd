#pragma once
// Batch study files (`relayfleet batch BATCH.yaml`, docs/design.md §7): worlds x methods x trials.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/io/doc.hpp"
#include "planner/io/run_config.hpp"
#include "planner/world/world.hpp"
#include "sim/config.hpp"
#include "tools/relayfleet/sections.hpp"

namespace relayfleet::cli {

struct BatchWorld {
  std::string label;   // the world's name unless given: the `world` column of the results
  std::string path;    // resolved against the batch file's folder
  world::World world;
};

enum class ReplayPolicy { kNone, kFirstTrial };

struct BatchConfig {
  std::string file;
  std::string name;                       // study name, for the report
  std::vector<BatchWorld> worlds;
  std::vector<io::MethodRun> methods;
  int trials = 1;
  std::uint64_t base_seed = 1;            // trial t (0-based) samples with seed base_seed + t
  bool simulate = false;                  // simulate and check every run
  sim::SimConfig sim;                     // when simulate
  double tol_distance = 0.01;             // relative plan-vs-sim fleet distance tolerance
  ReplayPolicy replays = ReplayPolicy::kNone;
  RenderSection render;                   // replay settings (with replays: first)
};

/// Reads and checks the whole batch file: every world loads, every method and parameter is
/// known. Throws InputError naming file, line and key before anything runs.
BatchConfig load_batch_config(const std::string& path);

}  // namespace relayfleet::cli
