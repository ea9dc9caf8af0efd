#pragma once
// Where a scenario comes from: a scenario JSON, or a world YAML sampled with a seed.

#include <cstdint>
#include <optional>
#include <string>

#include "planner/core/scenario.hpp"

namespace relayfleet::study {

/// True for .yaml / .yml paths (a world definition rather than a scenario).
bool is_world_file(const std::string& path);

/// Samples the world at `path` with `seed`, or loads the scenario JSON at `path` (then `seed`
/// must be unset). InputError naming `seed_key` when the seed is missing or misplaced, or when
/// the scenario cannot be used.
Scenario load_scenario_source(const std::string& path, std::optional<std::uint64_t> seed,
                              const std::string& seed_key = "--seed");

/// Throws an InputError when the zones make `scenario`, loaded or sampled from `path`, infeasible
/// for every method (io::require_servable), located in that file when it names the zone.
void require_servable_source(const Scenario& scenario, const std::string& path);

}  // namespace relayfleet::study
