// relayfleet bound SCENARIO: lower bounds on any plan's fleet distance, as JSON on stdout; with
// operating limits also what they prove before planning (docs/bounds.md).

#include <iostream>
#include <memory>
#include <optional>

#include "planner/bounds/lower_bound.hpp"
#include "planner/io/bounds_json.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/scenario_arg.hpp"

namespace relayfleet::cli {

namespace {

int bound_command(const ScenarioArg& a) {
  const Scenario s = load_scenario_arg(a);
  const bounds::LowerBounds b = bounds::compute_lower_bounds(s);
  // Without limits the output is the five bounds alone, as before limits existed. The limits'
  // certificate reasons from the depot, so a scenario of the general form prints the bounds only.
  const std::optional<limits::LimitCertificate> certificate =
      s.has_limits() && !b.general ? std::optional(limits::certify_limits(s)) : std::nullopt;
  std::cout << io::bounds_to_json(b, certificate ? &*certificate : nullptr);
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
