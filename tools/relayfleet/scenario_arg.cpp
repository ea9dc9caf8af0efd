#include "tools/relayfleet/scenario_arg.hpp"

#include "planner/core/error.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/method_params.hpp"
#include "tools/study/scenario_source.hpp"

namespace relayfleet::cli {

void add_scenario_arg(CLI::App* sub, ScenarioArg* arg) {
  sub->add_option("SCENARIO", arg->path, "scenario JSON, or a world YAML sampled with --seed")
      ->required();
  sub->add_option("--seed", arg->seed, "sampling seed when SCENARIO is a world YAML");
}

Scenario load_scenario_arg(const ScenarioArg& arg) {
  return study::load_scenario_source(arg.path, arg.seed, "--seed");
}

std::string scenario_arg_name(const ScenarioArg& arg) {
  return arg.seed ? arg.path + " (seed " + std::to_string(*arg.seed) + ")" : arg.path;
}

void record_scenario_arg(const ScenarioArg& arg, const Scenario& scenario, Plan* plan) {
  // A seed is accepted only with a world file (load_scenario_source).
  io::record_source(scenario, arg.seed ? arg.path : std::string(), plan);
}

void require_plan_for_arg(const ScenarioArg& arg, const Scenario& scenario, const Plan& plan,
                          const std::string& plan_file) {
  io::require_plan_for(scenario, scenario_arg_name(arg), plan, plan_file);
}

const methods::MethodInfo& method_from_args(const std::string& name,
                                            const std::vector<std::string>& sets,
                                            methods::ParamValues* params) {
  const methods::MethodInfo* m = methods::find_method(name);
  if (m == nullptr) {
    throw InputError({"command line", 0, 0, "--method"}, methods::unknown_method_message(name));
  }
  const io::Document doc = io::assignments_document(sets, "command line (--set)");
  *params = io::read_method_params(*m, doc, &doc.root, "");
  return *m;
}

ParamValue time_limit_arg(const std::string& text) {
  const io::Document doc = io::assignments_document({"time_limit=" + text}, "command line");
  return io::read_time_limit(doc, doc.root.members.front().second, "--time-limit");
}

void add_time_limit_option(CLI::App* sub, std::string* value) {
  sub->add_option("--time-limit", *value,
                  "planning time limit of every method that searches (cvrp, relay, pdp): "
                  "seconds, "
                  "auto (5 s + 1 s per 400 goals, at most 50 s) or 0 for none; overrides the "
                  "config's and the methods' time_limit");
}

}  // namespace relayfleet::cli
