// relayfleet validate SCENARIO plan.json: static plan check, exit 3 on any violation.

#include <iostream>
#include <memory>

#include "planner/check/validator.hpp"
#include "planner/io/plan_json.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/study/text.hpp"
#include "tools/relayfleet/scenario_arg.hpp"

namespace relayfleet::cli {

namespace {

struct ValidateArgs {
  ScenarioArg scenario;
  std::string plan;
  int max_listed = 50;
};

int validate_command(const ValidateArgs& a) {
  const Scenario s = load_scenario_arg(a.scenario);
  const Plan plan = io::load_plan_file(a.plan);
  require_plan_for_arg(a.scenario, s, plan, a.plan);
  std::size_t actions = 0;
  for (const auto& t : plan.timelines) actions += t.actions.size();
  const auto violations = check::validate_plan(s, plan);
  if (violations.empty()) {
    std::cout << a.plan << ": valid (" << plan.method << ", " << plan.timelines.size()
              << " robots, " << actions << " actions, "
              << s.packages() - static_cast<int>(plan.unserved.size()) << " of " << s.packages()
              << " packages delivered";
    std::cout << ")\n";
    if (!plan.unserved.empty()) {
      std::cout << a.plan << ": " << plan.unserved.size() << " of " << s.packages()
                << " packages unserved, as the plan declares (status " << to_string(plan.status)
                << "): " << package_list(plan.unserved, static_cast<std::size_t>(a.max_listed));
      if (!plan.reason.empty()) std::cout << "; " << plan.reason;
      std::cout << "\n";
    }
    return kExitOk;
  }
  std::cout << format_violations(violations, static_cast<std::size_t>(a.max_listed));
  std::cout << a.plan << ": " << violations.size() << " violation"
            << (violations.size() == 1 ? "" : "s") << "\n";
  return kExitCheckFailed;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate", "check a plan statically against its scenario (exit 3 on a violation)");
  add_scenario_arg(sub, &a->scenario);
  sub->add_option("PLAN", a->plan, "plan JSON")->required();
  sub->add_option("--max-listed", a->max_listed, "list at most this many violations")
      ->check(CLI::NonNegativeNumber);
  return {sub, [a] { return validate_command(*a); }};
}

}  // namespace relayfleet::cli
