// relayfleet plan SCENARIO --method M [--set key=value]... -o plan.json

#include <iostream>
#include <memory>

#include "planner/io/text_file.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/plan_progress.hpp"
#include "tools/study/scenario_source.hpp"
#include "tools/study/text.hpp"
#include "tools/relayfleet/scenario_arg.hpp"

namespace relayfleet::cli {

namespace {

struct PlanArgs {
  ScenarioArg scenario;
  std::string method;
  std::vector<std::string> sets;
  std::string out;
  std::string time_limit;  // "" = the method's own
};

int plan_command(const PlanArgs& a) {
  methods::ParamValues params;
  const auto& method = method_from_args(a.method, a.sets, &params);
  if (!a.time_limit.empty()) params = params.with("time_limit", time_limit_arg(a.time_limit));
  const Scenario s = load_scenario_arg(a.scenario);
  study::require_servable_source(s, a.scenario.path);
  PlanProgress progress(method.name + ": planning", methods::time_limit_of(method, s, params),
                        PlanProgress::terminal());
  Plan plan = methods::run_method(method, s, params, progress.callback());
  record_scenario_arg(a.scenario, s, &plan);
  if (progress.reset()) std::cerr << "\r";
  io::write_file(a.out, io::plan_to_json(plan));
  if (plan.status == PlanStatus::kUnsupported) {
    // Nothing was planned: the reason is all there is to say.
    std::cerr << method.name << ": unsupported: " << plan.reason << " -> " << a.out << "\n";
    return kExitCheckFailed;
  }
  std::cerr << method.name << ": status " << to_string(plan.status) << ", fleet distance "
            << fixed(plan.predicted.fleet_distance, 1) << " m, makespan "
            << fixed(plan.predicted.makespan, 1) << " s, planned in "
            << fixed(plan.planner_seconds, 3) << " s" << budget_text(plan.budget) << " -> "
            << a.out << "\n";
  std::cerr << plan_problem_text(method.name, plan);
  return plan.status == PlanStatus::kOk ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "plan a scenario with one method and write the plan JSON");
  add_scenario_arg(sub, &a->scenario);
  std::string names;
  for (const auto& n : methods::method_names()) names += (names.empty() ? "" : ", ") + n;
  sub->add_option("-m,--method", a->method, "one of: " + names)->required();
  std::string pages;
  for (const auto& m : methods::all_methods()) pages += "\n  " + m.name + ": " + m.page;
  sub->add_option("--set", a->sets,
                  "method parameter key=value (repeatable); each method's parameters:" + pages);
  sub->add_option("-o,--output", a->out, "plan JSON to write")->required();
  add_time_limit_option(sub, &a->time_limit);
  return {sub, [a] { return plan_command(*a); }};
}

}  // namespace relayfleet::cli
