#pragma once
// World YAML loader (docs/design.md §2: "world YAML --sample(seed)--> Scenario"). Schema: docs/worlds.md.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/io/doc.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// Reads a world from a parsed document. Every problem is an InputError naming the file,
/// line:column and key: unknown keys (with a did-you-mean), missing or mistyped values, values
/// out of range, keys that do not apply to the chosen placement, a workspace or obstacle that is
/// not a simple polygon, a map that cannot be read (its own errors at the map's line and
/// column), fixed cluster centres outside the workspace, fixed points (sites, transfer points)
/// outside free space. Rules of the scenario (points inside the workspace, distinct
/// goals, zones) are checked once, on the sampled scenario: see sample_world. The workspace
/// comes out counter-clockwise; World::source is doc.file.
world::World load_world(const Document& doc);

/// Reads and parses the YAML file at `path`, then load_world. Throws InputError when the file
/// cannot be read or parsed.
world::World load_world_file(const std::string& path);

/// world::sample_scenario, its errors located in `doc` (the file `world` was read from): a
/// problem of the sampled scenario names the world key that caused it, at its line and column
/// ("goals.positions[9]", or "zones" for Voronoi zones). Keys whose top-level name is in
/// `elsewhere` (limits a run config overrides) are not looked up in the world file.
Scenario sample_world(const Document& doc, const world::World& world, std::uint64_t seed,
                      const std::vector<std::string>& elsewhere = {});
/// The same for a world read from the file at `path`, read again only to locate an error.
Scenario sample_world_file(const std::string& path, const world::World& world,
                           std::uint64_t seed, const std::vector<std::string>& elsewhere = {});

}  // namespace relayfleet::io
