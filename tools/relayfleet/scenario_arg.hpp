#pragma once
// Shared command-line pieces: the SCENARIO argument (a scenario JSON, or a world YAML with
// --seed) and the method with its --set key=value parameters.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/methods/registry.hpp"

namespace relayfleet::cli {

struct ScenarioArg {
  std::string path;
  std::optional<std::uint64_t> seed;
};

/// Adds the positional SCENARIO and the --seed option to a subcommand.
void add_scenario_arg(CLI::App* sub, ScenarioArg* arg);

/// Loads or samples the scenario; InputError when it cannot be used.
Scenario load_scenario_arg(const ScenarioArg& arg);

/// How messages name the scenario given: its path, with " (seed S)" for a world YAML.
std::string scenario_arg_name(const ScenarioArg& arg);

/// Records in `plan` the scenario it was planned for (io::record_source): its hash, and the
/// world file and seed when SCENARIO is a world YAML.
void record_scenario_arg(const ScenarioArg& arg, const Scenario& scenario, Plan* plan);

/// Throws InputError (exit 2) naming both files when `plan`, read from `plan_file`, was planned
/// for another scenario (io::require_plan_for).
void require_plan_for_arg(const ScenarioArg& arg, const Scenario& scenario, const Plan& plan,
                          const std::string& plan_file);

/// The method of that name with its --set parameters read as a config file's `params:` would
/// be; InputError otherwise.
const methods::MethodInfo& method_from_args(const std::string& name,
                                            const std::vector<std::string>& sets,
                                            methods::ParamValues* params);

/// The --time-limit value: seconds >= 0 or "auto", as a config's `time_limit`; InputError
/// otherwise.
ParamValue time_limit_arg(const std::string& text);

/// The --time-limit flag of plan and run: "auto", seconds, or 0 for none, for every method
/// that searches (it wins over the config's and the method's own time_limit).
void add_time_limit_option(CLI::App* sub, std::string* value);

}  // namespace relayfleet::cli
