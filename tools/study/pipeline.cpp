#include "tools/study/pipeline.hpp"

#include <algorithm>

#include "planner/core/error.hpp"
#include "planner/io/bounds_json.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_write.hpp"
#include "planner/limits/zones.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"

namespace relayfleet::study {

namespace {

Plan unplannable(const Scenario& s, const MethodRun& method, const std::vector<std::string>& why) {
  Plan plan;
  plan.method = method.method->name;
  plan.params = method.params.list();
  plan.status = PlanStatus::kInfeasible;
  plan.reason_kind = ReasonKind::kZone;
  for (const std::string& w : why) plan.reason += (plan.reason.empty() ? "" : "; ") + w;
  plan.reason =
      "not planned: the zones make this scenario infeasible for every method: " + plan.reason;
  for (int m = 0; m < s.fleet_size(); ++m) plan.timelines.push_back({m, {}});
  for (int k = 0; k < s.packages(); ++k) plan.unserved.push_back(k);
  plan.predicted.robot_distance.assign(s.robots.size(), 0.0);
  plan.predicted.robot_finish.assign(s.robots.size(), 0.0);
  return plan;
}

}  // namespace

Trial make_trial(std::string world, int index, Scenario scenario, std::string world_file) {
  Trial t{std::move(world), index, std::move(scenario), {}, {}, std::move(world_file)};
  t.bounds = bounds::compute_lower_bounds(t.scenario);
  t.zone_problems = limits::zone_infeasibility(t.scenario);
  return t;
}

PipelineResult run_pipeline(const Trial& trial, const MethodRun& method,
                            const PipelineOptions& options) {
  const Scenario& scenario = trial.scenario;
  PipelineResult r;
  r.plan = trial.zone_problems.empty()
               ? methods::run_method(*method.method, scenario, method.params, options.on_progress)
               : unplannable(scenario, method, trial.zone_problems);
  io::record_source(scenario, trial.world_file, &r.plan);
  if (options.on_planned) options.on_planned();
  // An unsupported plan holds no action: nothing to validate or simulate.
  const bool unsupported = r.plan.status == PlanStatus::kUnsupported;
  if (options.validate && !unsupported) {
    r.plan_violations = check::validate_plan(scenario, r.plan);
    r.validated = true;
  }
  if (options.simulate && !unsupported) {
    r.simulated = true;
    sim::DropLines drop;
    r.log = sim::io::stamped(
        sim::simulate(scenario, r.plan, options.sim, options.keep_poses ? nullptr : &drop),
        scenario, r.plan);
    r.check = sim::check_run(r.plan, r.log.summary, options.check);
  }
  return r;
}

double planned_range_use(const Scenario& s, const Plan& plan) {
  if (s.range.empty()) return 0.0;
  double worst = 0.0;
  const auto& d = plan.predicted.robot_distance;
  for (std::size_t m = 0; m < d.size() && m < s.range.size(); ++m) {
    worst = std::max(worst, d[m] / s.range[m]);
  }
  return worst;
}

// The robot-kind columns of a mixed fleet's row: per kind, its predicted distance and the
// packages its robots deliver in the plan; all empty for a fleet of one kind.
void set_kind_columns(const Scenario& s, const Plan& plan, ResultRow* row) {
  const std::vector<RobotKind> kinds = robot_kinds(s);
  if (kinds.size() < 2) return;
  const auto& distance = plan.predicted.robot_distance;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    double d = 0.0;
    int delivered = 0;
    for (const int m : kinds[i].robots) {
      if (static_cast<std::size_t>(m) < distance.size()) d += distance[m];
      if (static_cast<std::size_t>(m) >= plan.timelines.size()) continue;
      for (const Action& a : plan.timelines[m].actions) {
        if (a.kind == ActionKind::kDeliver) delivered += static_cast<int>(a.packages.size());
      }
    }
    const std::string sep = i == 0 ? "" : ";";
    row->robot_kinds += sep + std::to_string(kinds[i].capacity) + "@" + io::Json(kinds[i].speed).dump();
    row->kind_distance += sep + io::Json(d).dump();
    row->kind_delivered += sep + std::to_string(delivered);
  }
}

ResultRow make_row(const Trial& trial, const MethodRun& method, const PipelineResult& r) {
  const Scenario& s = trial.scenario;
  const bounds::LowerBounds& lb = trial.bounds;
  ResultRow row;
  row.world = trial.world;
  row.trial = trial.index;
  row.seed = s.seed;
  row.method = method.label;
  row.method_name = method.method->name;
  row.packages = s.packages();
  row.robots = s.fleet_size();
  row.status = to_string(r.plan.status);
  const Predictions& p = r.plan.predicted;
  row.fleet_distance = p.fleet_distance;
  row.makespan = p.makespan;
  row.packages_per_km = p.packages_per_km;
  row.handoffs = p.handoffs;
  row.lower_bound = lb.lower_bound;
  row.planner_seconds = r.plan.planner_seconds;
  row.stopped = r.plan.budget.stopped;
  row.plan_violations = static_cast<int>(r.plan_violations.size());
  row.violations = row.plan_violations;
  row.simulated = r.simulated;
  row.unserved = static_cast<int>(r.plan.unserved.size());
  row.delivered = row.packages - row.unserved;
  row.reason = r.plan.reason;
  row.reason_kind = to_string(r.plan.reason_kind);
  row.range_use = planned_range_use(s, r.plan);
  set_kind_columns(s, r.plan, &row);
  if (r.simulated) {
    row.delivered = r.log.summary.delivered;
    row.sim_fleet_distance = r.log.summary.fleet_distance;
    row.sim_makespan = r.log.summary.makespan;
    row.check = r.passed() ? "pass" : "fail";
    row.violations += r.log.summary.violations;
  }
  if (is_ok_row(row)) {
    row.gap = lb.lower_bound > 0.0 ? (p.fleet_distance - lb.lower_bound) / lb.lower_bound : 0.0;
  }
  return row;
}

BoundReport bound_report(const Scenario& scenario) {
  return bound_report(scenario, bounds::compute_lower_bounds(scenario));
}

BoundReport bound_report(const Scenario& scenario, const bounds::LowerBounds& bounds) {
  BoundReport r;
  r.bounds = bounds;
  // Without limits the report is the bounds alone, as before limits existed. The limits'
  // certificate reasons from the depot, so a scenario of the general form has the bounds only.
  if (scenario.has_limits() && !r.bounds.general) r.certificate = limits::certify_limits(scenario);
  return r;
}

std::string bound_report_json(const BoundReport& report) {
  return io::bounds_to_json(report.bounds, report.certificate ? &*report.certificate : nullptr);
}

void require_simulable(const Scenario& scenario, const std::string& scenario_input,
                       const Plan& plan, const std::string& plan_file) {
  io::require_plan_for(scenario, scenario_input, plan, plan_file);
  if (static_cast<int>(plan.timelines.size()) != scenario.fleet_size()) {
    throw InputError({plan_file, 0, 0, "timelines"},
                     "the plan has " + std::to_string(plan.timelines.size()) +
                         " timelines, the scenario " + std::to_string(scenario.fleet_size()) +
                         " robots");
  }
}

}  // namespace relayfleet::study
