#pragma once
// Every planning method by name, with its parameters (docs/design.md §8 method names).

#include <functional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"
#include "planner/methods/params.hpp"

namespace relayfleet::methods {

struct MethodInfo {
  std::string name;     // e.g. "hungarian-batched"
  std::string summary;  // one line
  std::vector<ParamSpec> params;  // a method that searches declares `time_limit` (docs/method.md)
  // Draws every solve's time limit from the clock and notes when one stopped on time.
  std::function<Plan(const Scenario&, const ParamValues&, SearchClock&)> solve;
  std::string page;  // the docs page of its parameters, e.g. "docs/cvrp.md"
  // The features of the general form it plans (docs/design.md §1); a scenario using any other
  // gets a plan with status unsupported.
  std::vector<Feature> features;
  // Why it cannot plan a scenario all of whose features it lists ("" when it can), in the words
  // of unsupported_reason; empty = it plans every such scenario.
  std::function<std::string(const Scenario&)> refuses;
  // Its `auto` time limit is this many times auto_time_limit (relay: it runs cvrp and pdp at
  // theirs, then searches).
  double auto_scale = 1.0;
};

/// All methods, in the order they are reported.
const std::vector<MethodInfo>& all_methods();
/// nullptr when no method has that name.
const MethodInfo* find_method(const std::string& name);
std::vector<std::string> method_names();
/// "unknown method 'x' (did you mean 'y'?); expected one of: ..." for an error message.
std::string unknown_method_message(const std::string& name);

/// A problem with one given parameter: which key and why.
struct ParamProblem {
  std::string key;
  std::string message;  // includes a "did you mean" suggestion for unknown keys
};

/// Checks the given typed values against the method's declared parameters (the last value
/// given for a key wins) and fills in defaults. An `iterations` budget given without a
/// `time_limit` turns the time limit off (0): the run is then deterministic. Problems are
/// returned, nothing is thrown.
ParamValues resolve_params(const MethodInfo& method, const ParamList& given,
                           std::vector<ParamProblem>* problems);
/// Every parameter at its default.
ParamValues default_params(const MethodInfo& method);
/// The declaration of parameter `key`, or nullptr.
const ParamSpec* find_param(const MethodInfo& method, const std::string& key);
/// "method cvrp has no parameter 'x' (did you mean 'y'?); it takes: ..." for an error message.
std::string unknown_param_message(const MethodInfo& method, const std::string& key);

/// The `time_limit` parameter every searching method declares: a number of seconds in
/// [0, 1e6] (0 = none) or the word "auto".
const ParamSpec& time_limit_spec();

/// The time limit `time_limit: auto` gives on this scenario (docs/budgets.md): 5 s plus
/// 1 s per 400 goals, at most 50 s.
double auto_time_limit(const Scenario& scenario);

/// The method's time limit on this scenario in s: its `time_limit` parameter, `auto` resolved;
/// 0 = none, and always 0 for a method without a search (no `time_limit` parameter).
double time_limit_of(const MethodInfo& method, const Scenario& scenario, const ParamValues& params);

/// Why `method` cannot plan `scenario`: its name, what it needs and the first package or robot
/// using the first feature it does not plan ("vcst-rcp needs one origin for every package:
/// package 3 starts at (12, 40)"), and how many more features; else what its `refuses` says.
/// "" when it plans the scenario.
std::string unsupported_reason(const MethodInfo& method, const Scenario& scenario);

/// Solves the scenario, stamping method name, resolved parameters, budget and planner_seconds.
/// A plan that breaks an operating limit is cut to what it serves within them
/// (limits::trim_to_limits) and is never ok. A scenario using a feature the method does not
/// plan (unsupported_reason) gets a plan with status unsupported, no action and every package
/// unserved, without solving. `on_progress`, when given, hears the search's best
/// cost as it goes. Precondition: find_scenario_problems(scenario) is empty.
Plan run_method(const MethodInfo& method, const Scenario& scenario, const ParamValues& params,
                SearchClock::Callback on_progress = {});

}  // namespace relayfleet::methods
