#pragma once
// Plan files (docs/design.md §8, docs/formats.md): format "relayfleet-plan". Version 2 adds the
// scenario the plan was made for (`scenario_hash`, `world_file`, `world_seed`) and `reason_kind`;
// a plan without them is written as version 1, byte for byte as before they existed.

#include <string>

#include "planner/core/plan.hpp"
#include "planner/io/doc.hpp"

namespace relayfleet::io {

inline constexpr int kPlanVersion = 2;

std::string plan_to_json(const Plan& plan);
/// Reads a plan; shape and types are checked here, consistency with a scenario by the validator.
Plan plan_from_doc(const Document& doc);
Plan load_plan_file(const std::string& path);

}  // namespace relayfleet::io
