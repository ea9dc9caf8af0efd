#pragma once
// Scenario files (docs/design.md §8, §9): format "relayfleet-scenario". Version 2 adds the
// operating limits `zones`, `range` and `deadline`; version 3 the general form of
// docs/design.md §1 (`origins`, `sizes`, `ends`, `transfer_points`, a list for `capacity` or
// `speed`, no `depot`); version 4 walls and shelves (`obstacles`, `robot_radius`, `map_file`,
// `map_cell`, a workspace that is not convex). A scenario is written in the lowest version that
// holds it, so one without the newer keys reads and writes byte for byte as before they existed.

#include <string>

#include "planner/core/scenario.hpp"
#include "planner/io/doc.hpp"

namespace relayfleet::io {

class Fields;  // planner/io/fields.hpp

inline constexpr int kScenarioVersion = 4;

std::string scenario_to_json(const Scenario& scenario);

/// Reads and checks a scenario document; every problem is an InputError naming the key.
/// Unknown keys are refused, and so are a newer version's keys in an older file.
Scenario scenario_from_doc(const Document& doc);
Scenario load_scenario_file(const std::string& path);

/// Throws the first of find_scenario_problems as an InputError, located in `doc` when the
/// key is found there (pass nullptr for a sampled scenario: then `source` names it).
void require_usable(const Scenario& scenario, const Document* doc, const std::string& source);

/// Throws an InputError when the zones leave goals that no method can serve
/// (limits::stranded_zones, docs/design.md §9), keyed by the first such zone ("zones[2]":
/// "holds goals 3, 5 but no robot") and located at it in `doc` (a scenario JSON or a world
/// YAML) when found there; pass nullptr when there is no document.
void require_servable(const Scenario& scenario, const Document* doc, const std::string& source);

/// Throws at `node` (naming `key`) when the bounding box of `vertices` is wider or taller than
/// kMaxExtent m (docs/formats.md, "Limits"). Shared by the scenario and world readers.
void require_extent(const Document& doc, const DocNode& node, const std::string& key,
                    const std::vector<Vec2>& vertices);

/// Throws at `speed` or `service_time` of the mapping `f` when a positive speed lies outside
/// [kMinSpeed, kMaxSpeed] or the service time exceeds kMaxServiceTime. Shared with the world
/// reader.
void require_time_scales(const Document& doc, const Fields& f, double speed, double service_time);

/// Checks "format" and "version" of a relayfleet JSON document.
void check_format(const Document& doc, const std::string& format, int max_version);

}  // namespace relayfleet::io
