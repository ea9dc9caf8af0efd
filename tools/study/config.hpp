#pragma once
// Run and batch files (docs/design.md §7, §8; keys in docs/formats.md): which scenarios, which
// methods, and the simulator, check and renderer sections. Both kinds share one reader for
// methods, sections and paths.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/io/doc.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "render/io/options_io.hpp"
#include "sim/check.hpp"
#include "sim/config.hpp"

namespace relayfleet::study {

/// One method entry: a method with resolved parameters under a label unique in the file.
struct MethodRun {
  std::string label;  // folder and table name, e.g. "cvrp-all"
  const methods::MethodInfo* method = nullptr;
  methods::ParamValues params;
};

/// The `sim:`, `check:` and `render:` sections; absent ones keep their defaults.
struct Sections {
  sim::SimConfig sim;
  sim::CheckTolerances check;
  render::io::RenderSettings render;
};

/// Operating limits a run config or a batch world entry sets on its world before sampling
/// (docs/batch.md "Limits"); each key given replaces the world's own, the others keep it.
struct LimitOverrides {
  std::optional<world::ZoneSpec> zones;
  std::optional<world::RangeSpec> range;
  std::optional<double> deadline;  // s
  bool empty() const { return !zones && !range && !deadline; }
  /// The world keys these replace ("zones", "range", "deadline"): their errors belong to the
  /// config file, not the world file (io::sample_world_file).
  std::vector<std::string> keys() const;
};

/// `world` with the overrides applied.
world::World with_limits(world::World world, const LimitOverrides& limits);

/// `relayfleet run CONFIG.yaml`: one scenario, every method.
struct RunConfig {
  std::string file;           // the config's own path
  std::string world_path;     // resolved against the config's folder; "" when scenario_path is set
  std::string scenario_path;  // resolved against the config's folder; "" when world_path is set
  std::uint64_t seed = 1;     // sampling seed for the world
  LimitOverrides limits;      // applied to the world before sampling (world only)
  std::string output;         // output folder as written (relative to the working directory)
  std::vector<MethodRun> methods;
  Sections sections;
};

struct StudyWorld {
  std::string label;  // the world's name unless given: the `world` column of the results
  std::string path;   // resolved against the batch file's folder
  world::World world; // as loaded, with the entry's limit overrides applied
  LimitOverrides limits;  // the entry's overrides
};

enum class ReplayPolicy { kNone, kFirstTrial };

/// `relayfleet batch BATCH.yaml`: worlds x trials x methods, paired by trial.
struct BatchConfig {
  std::string file;
  std::string name;  // study name, for the report
  std::vector<StudyWorld> worlds;
  std::vector<MethodRun> methods;
  int trials = 1;
  std::uint64_t base_seed = 1;  // trial t (0-based) samples with seed base_seed + t
  bool simulate = false;        // simulate and check every run
  Sections sections;
  ReplayPolicy replays = ReplayPolicy::kNone;  // kFirstTrial: replays of trial 0
};

RunConfig run_config_from_doc(const io::Document& doc);
RunConfig load_run_config(const std::string& path);

/// Reads and checks the whole batch file: every world loads, every method and parameter is
/// known. Throws InputError naming file, line and key before anything runs.
BatchConfig batch_config_from_doc(const io::Document& doc);
BatchConfig load_batch_config(const std::string& path);

}  // namespace relayfleet::study
