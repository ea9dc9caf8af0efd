// relayfleet bound SCENARIO: lower bounds on any plan's fleet distance, as JSON on stdout.

#include <iostream>
#include <memory>

#include "planner/bounds/lower_bound.hpp"
#include "planner/io/bounds_json.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/scenario_arg.hpp"

namespace relayfleet::cli {

namespace {

int bound_command(const ScenarioArg& a) {
  const Scenario s = load_scenario_arg(a);
  std::cout << io::bounds_to_json(bounds::compute_lower_bounds(s));
  return kExitOk;
}

}  // namespace

Command add_bound_command(CLI::App& app) {
  auto a = std::make_shared<ScenarioArg>();
  CLI::App* sub = app.add_subcommand(
      "bound", "print proven lower bounds on the fleet distance (m) as JSON (docs/bounds.md)");
  add_scenario_arg(sub, a.get());
  return {sub, [a] { return bound_command(*a); }};
}

}  // namespace relayfleet::cli
