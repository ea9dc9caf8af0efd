#pragma once
// The hashes that tie files together (docs/formats.md, "Provenance"): FNV-1a of a scenario's
// and of a plan's JSON. The one copy: plans record their scenario's, logs and summaries their
// plan's and scenario's, and every command that takes several inputs compares them through
// these (and require_tie, planner/core/provenance.hpp).

#include <cstdint>
#include <string>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::io {

/// 64-bit FNV-1a of the bytes of `text`.
std::uint64_t fnv1a64(const std::string& text);

/// FNV-1a of the scenario's JSON (scenario_to_json): the same whether the scenario was sampled
/// from a world and seed or read from the file that sampling wrote.
std::uint64_t scenario_hash(const Scenario& scenario);

/// FNV-1a of the plan's JSON with the wall-clock planner_seconds and the source (which scenario
/// it was made for, and from which world) left out: a plan hashes the same however its scenario
/// was given, and as it did before plans recorded their source, so logs that tie to it still do.
std::uint64_t plan_hash(const Plan& plan);

/// Records in `plan` the scenario it was made for: its hash, and with a non-empty `world_file`
/// (the world YAML it was sampled from) that file and the scenario's seed.
void record_source(const Scenario& scenario, const std::string& world_file, Plan* plan);

/// Throws InputError (exit 2) naming both files when `plan`, read from `plan_file`, records the
/// hash of a scenario other than `scenario`, given as `scenario_input` (a file, or a world and
/// seed). A plan that records none (written before plans did) is not checked.
void require_plan_for(const Scenario& scenario, const std::string& scenario_input, const Plan& plan,
                      const std::string& plan_file);

}  // namespace relayfleet::io
