#include "tools/study/scenario_source.hpp"

#include <filesystem>

#include "planner/core/error.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/limits/zones.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::study {

bool is_world_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

Scenario load_scenario_source(const std::string& path, std::optional<std::uint64_t> seed,
                              const std::string& seed_key) {
  if (is_world_file(path)) {
    if (!seed) throw InputError({path, 0, 0, seed_key}, "a world file needs a seed to sample a scenario");
    return io::sample_world_file(path, io::load_world_file(path), *seed);
  }
  if (seed) {
    throw InputError({path, 0, 0, seed_key},
                     "a seed applies to world YAML files; a scenario JSON is already sampled");
  }
  return io::load_scenario_file(path);
}

void require_servable_source(const Scenario& scenario, const std::string& path) {
  if (limits::stranded_zones(scenario).empty()) return;
  // Only on failure: read the file again to locate the zone in it.
  const io::Document doc = is_world_file(path) ? io::load_yaml_file(path, io::kWorldFileLimit)
                                               : io::load_json_file(path, io::kScenarioFileLimit);
  io::require_servable(scenario, &doc, path);
}

}  // namespace relayfleet::study
