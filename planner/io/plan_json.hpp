#pragma once
// Plan files (docs/design.md §8): format "relayfleet-plan", version 1.

#include <string>

#include "planner/core/plan.hpp"
#include "planner/io/doc.hpp"

namespace relayfleet::io {

inline constexpr int kPlanVersion = 1;

std::string plan_to_json(const Plan& plan);
/// Reads a plan; shape and types are checked here, consistency with a scenario by the validator.
Plan plan_from_doc(const Document& doc);
Plan load_plan_file(const std::string& path);

}  // namespace relayfleet::io
