// relayfleet bound SCENARIO: lower bounds on any plan's fleet distance, as JSON on stdout; with
// operating limits also what they prove before planning (docs/bounds.md).

#include <iostream>
#include <memory>

#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::cli {

namespace {

int bound_command(const ScenarioArg& a) {
  std::cout << study::bound_report_json(study::bound_report(load_scenario_arg(a)));
  return kExitOk;
}

}  // namespace

Command add_bound_command(CLI::App& app) {
  auto a = std::make_shared<ScenarioArg>();
  CLI::App* sub = app.add_subcommand(
      "bound",
      "print proven lower bounds on the fleet distance (m) as JSON, and with operating limits the "
      "packages needing a handoff and the zones no method can serve (docs/bounds.md)");
  add_scenario_arg(sub, a.get());
  return {sub, [a] { return bound_command(*a); }};
}

}  // namespace relayfleet::cli
