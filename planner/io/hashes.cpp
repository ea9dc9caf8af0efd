#include "planner/io/hashes.hpp"

#include "planner/core/provenance.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"

namespace relayfleet::io {

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t scenario_hash(const Scenario& scenario) {
  return fnv1a64(scenario_to_json(scenario));
}

std::uint64_t plan_hash(const Plan& plan) {
  Plan canonical = plan;
  canonical.planner_seconds = 0.0;
  canonical.source = {};
  return fnv1a64(plan_to_json(canonical));
}

void record_source(const Scenario& scenario, const std::string& world_file, Plan* plan) {
  plan->source.scenario_hash = scenario_hash(scenario);
  plan->source.world_file = world_file;
  plan->source.world_seed = world_file.empty() ? 0 : scenario.seed;
}

void require_plan_for(const Scenario& scenario, const std::string& scenario_input, const Plan& plan,
                      const std::string& plan_file) {
  const PlanSource& src = plan.source;
  require_tie({.file = plan_file,
               .key = "scenario_hash",
               .recorded_as = "was planned for scenario",
               .recorded = src.scenario_hash,
               .input = scenario_input,
               .actual = scenario_hash(scenario),
               .hint = src.world_file.empty()
                           ? "plan this scenario again"
                           : "it was planned for " + src.world_file + " with seed " +
                                 std::to_string(src.world_seed)});
}

}  // namespace relayfleet::io
