// The table of fuzz targets (tests/fuzz/targets.hpp).
#include "tests/fuzz/targets.hpp"

namespace relayfleet::fuzz {

const std::vector<FuzzTarget>& fuzz_targets() {
  static const std::vector<FuzzTarget> kTargets = {
      {"world_yaml", fuzz_world_yaml},
      {"run_config", fuzz_run_config},
      {"batch_config", fuzz_batch_config},
      {"scenario_json", fuzz_scenario_json},
      {"plan_json", fuzz_plan_json},
      {"sim_log", fuzz_sim_log},
      {"summary_json", fuzz_summary_json},
      {"cvrplib", fuzz_cvrplib},
      {"results_journal", fuzz_results_journal},
      {"plan_sim", fuzz_plan_sim},
  };
  return kTargets;
}

const FuzzTarget* find_fuzz_target(const std::string& name) {
  for (const FuzzTarget& t : fuzz_targets()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

}  // namespace relayfleet::fuzz
