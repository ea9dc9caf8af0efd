#pragma once
// Every planning method by name, with its parameters (docs/design.md §8 method names).

#include <functional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/methods/params.hpp"

namespace relayfleet::methods {

struct MethodInfo {
  std::string name;     // e.g. "hungarian-batched"
  std::string summary;  // one line
  std::vector<ParamSpec> params;
  std::function<Plan(const Scenario&, const ParamValues&)> solve;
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
/// given for a key wins) and fills in defaults. Problems are returned, nothing is thrown.
ParamValues resolve_params(const MethodInfo& method, const ParamList& given,
                           std::vector<ParamProblem>* problems);
/// Every parameter at its default.
ParamValues default_params(const MethodInfo& method);
/// The declaration of parameter `key`, or nullptr.
const ParamSpec* find_param(const MethodInfo& method, const std::string& key);
/// "method cvrp has no parameter 'x' (did you mean 'y'?); it takes: ..." for an error message.
std::string unknown_param_message(const MethodInfo& method, const std::string& key);

/// Solves the scenario, stamping method name, resolved parameters and planner_seconds. A plan
/// that breaks an operating limit is cut to what it serves within them (limits::trim_to_limits)
/// and is never ok. Precondition: find_scenario_problems(scenario) is empty.
Plan run_method(const MethodInfo& method, const Scenario& scenario, const ParamValues& params);

}  // namespace relayfleet::methods
