#pragma once
// One run of one method on one scenario: plan, validate, and optionally simulate and check
// (docs/design.md §2). Shared by `run` and `batch` so both report the same numbers.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/bounds/lower_bound.hpp"
#include "planner/check/validator.hpp"
#include "planner/core/scenario.hpp"
#include "planner/limits/certificate.hpp"
#include "sim/check.hpp"
#include "sim/config.hpp"
#include "sim/log.hpp"
#include "tools/study/config.hpp"
#include "tools/study/results.hpp"

namespace relayfleet::study {

struct PipelineOptions {
  bool validate = true;  // false: the validator is not run (`run` on the general form)
  bool simulate = false;
  sim::SimConfig sim;
  sim::CheckTolerances check;  // plan-vs-sim tolerances
  bool keep_poses = true;      // false: the log's pose samples are dropped as they are taken
  SearchClock::Callback on_progress;  // hears the planner's search, if set
  std::function<void()> on_planned;   // called once the plan is made, if set
};

/// A scenario and what every method shares about it, computed once per trial.
struct Trial {
  std::string world;  // world label ("" for a scenario file)
  int index = 0;      // 0-based trial
  Scenario scenario;
  bounds::LowerBounds bounds;
  std::vector<std::string> zone_problems;  // limits::zone_infeasibility: no method can serve it
  std::string world_file;  // the world YAML it was sampled from ("" for a scenario file)
};

/// The scenario with its lower bounds and zone problems.
Trial make_trial(std::string world, int index, Scenario scenario, std::string world_file = "");

struct PipelineResult {
  Plan plan;
  std::vector<check::Violation> plan_violations;
  bool validated = false;  // the validator ran
  bool simulated = false;
  sim::SimLog log;         // when simulated; stamped with the scenario and plan hashes; no
                           // poses unless PipelineOptions::keep_poses
  sim::CheckReport check;  // when simulated

  /// Valid, and (when simulated) the check passed.
  bool passed() const { return plan_violations.empty() && (!simulated || check.passed); }
};

/// Plans the trial's scenario (the plan records it: io::record_source), validates (unless
/// !options.validate) and (with options.simulate) simulates and checks. A plan of status
/// unsupported (the method does not plan the scenario) is neither validated nor simulated: its
/// row says unsupported, with the reason, and is no failure. A scenario whose zones make it infeasible for every
/// method (Trial::zone_problems) is not planned: the result is an `infeasible` plan with the reason
/// and every package unserved.
PipelineResult run_pipeline(const Trial& trial, const MethodRun& method,
                            const PipelineOptions& options);

/// The largest planned distance / range over the robots (0 without ranges).
double planned_range_use(const Scenario& scenario, const Plan& plan);

/// What `relayfleet bound` reports (docs/bounds.md): the lower bounds and, for a scenario with
/// limits that is not of the general form, what the limits prove before planning.
struct BoundReport {
  bounds::LowerBounds bounds;
  std::optional<limits::LimitCertificate> certificate;
};
BoundReport bound_report(const Scenario& scenario);
/// The same for bounds already computed (a trial's).
BoundReport bound_report(const Scenario& scenario, const bounds::LowerBounds& bounds);
/// The report as `relayfleet bound` prints it.
std::string bound_report_json(const BoundReport& report);

/// Throws InputError (exit 2) unless `plan` (read from `plan_file`) can be executed on
/// `scenario` (given as `scenario_input`): it must be made for it (io::require_plan_for) and
/// hold one timeline per robot.
void require_simulable(const Scenario& scenario, const std::string& scenario_input,
                       const Plan& plan, const std::string& plan_file);

/// The results-table row of a finished run.
ResultRow make_row(const Trial& trial, const MethodRun& method, const PipelineResult& result);

}  // namespace relayfleet::study
