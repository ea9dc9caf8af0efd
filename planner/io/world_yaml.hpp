#pragma once
// World YAML loader (docs/design.md §2: "world YAML --sample(seed)--> Scenario"). Schema: docs/worlds.md.

#include <string>

#include "planner/io/doc.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::io {

/// Reads a world from a parsed document. Every problem is an InputError naming the file,
/// line:column and key: unknown keys (with a did-you-mean), missing or mistyped values, values
/// out of range, keys that do not apply to the chosen placement, a non-convex workspace,
/// explicit points outside the workspace, repeated explicit goals or robots. The workspace
/// comes out counter-clockwise; World::source is doc.file.
world::World load_world(const Document& doc);

/// Reads and parses the YAML file at `path`, then load_world. Throws InputError when the file
/// cannot be read or parsed.
world::World load_world_file(const std::string& path);

}  // namespace relayfleet::io
