#include "tools/study/run_job.hpp"

#include <filesystem>
#include <optional>

#include "planner/core/error.hpp"
#include "planner/core/scenario.hpp"
#include "planner/io/csv.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "render/replay.hpp"
#include "tools/study/run_files.hpp"
#include "tools/study/scenario_source.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::study {
namespace {

double pct(double a, double b) { return b != 0.0 ? 100.0 * (a - b) / b : 0.0; }

// The comparison table; with operating limits it also shows deliveries, late packages and the
// largest range use, so an infeasible plan reads as what it is. What was not computed (a run not
// validated or simulated, such as an unsupported plan) reads "-".
std::vector<std::vector<std::string>> comparison_rows(const std::vector<MethodOutcome>& outcomes,
                                                      const std::vector<MethodRun>& methods,
                                                      const Trial& trial) {
  const bounds::LowerBounds& lb = trial.bounds;
  const bool limits = trial.scenario.has_limits();
  std::vector<std::string> header = {
      "method", "status", "fleet_distance_m", "sim_distance_m", "diff_pct", "makespan_s",
      "sim_makespan_s", "packages_per_km", "lower_bound_m", "gap_pct", "handoffs", "planner_s",
      "valid", "check"};
  if (limits) header.insert(header.begin() + 2, {"delivered", "late", "range_use_pct"});
  std::vector<std::vector<std::string>> rows = {header};
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const MethodOutcome& o = outcomes[i];
    const bool ok = is_ok_row(make_row(trial, methods[i], o.run));
    const Predictions& p = o.run.plan.predicted;
    const auto& sum = o.run.log.summary;
    const std::size_t bad = o.run.plan_violations.size();
    const bool sim = o.run.simulated;
    const auto simulated = [sim](std::string text) { return sim ? text : std::string("-"); };
    std::vector<std::string> row = {
        o.label, to_string(o.run.plan.status), fixed(p.fleet_distance, 1),
        simulated(fixed(sum.fleet_distance, 1)),
        simulated(fixed(pct(sum.fleet_distance, p.fleet_distance), 2)), fixed(p.makespan, 1),
        simulated(fixed(sum.makespan, 1)), fixed(p.packages_per_km, 3),
        fixed(lb.lower_bound, 1),
        // The bound is for solutions: a plan that is not ok (partial, infeasible, failed its
        // check) has no gap to it, as in the batch's table.
        ok ? fixed(pct(p.fleet_distance, lb.lower_bound), 1) : "-",
        std::to_string(p.handoffs), fixed(o.run.plan.planner_seconds, 3),
        !o.run.validated ? "-" : bad == 0 ? "yes" : "NO (" + std::to_string(bad) + ")",
        !sim                ? "-"
        : o.run.check.passed ? "pass"
                             : "FAIL (" + std::to_string(sum.violations) + " violations)"};
    if (limits) {
      row.insert(row.begin() + 2,
                 {simulated(std::to_string(sum.delivered) + "/" + std::to_string(sum.packages)),
                  simulated(std::to_string(sum.late)),
                  trial.scenario.range.empty() ? "-" : fixed(100.0 * planned_range_use(trial.scenario, o.run.plan), 1)});
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// The config's world with its limit overrides, sampled with the config's seed.
Scenario sample_run_world(const RunConfig& config) {
  const world::World w = with_limits(io::load_world_file(config.world_path), config.limits);
  return io::sample_world_file(config.world_path, w, config.seed, config.limits.keys());
}

}  // namespace

RunJobResult run_job(const RunConfig& config, const std::string& out, bool render,
                     const RunJobHooks& hooks) {
  Scenario scenario = config.world_path.empty()
                          ? load_scenario_source(config.scenario_path, std::nullopt, "seed")
                          : sample_run_world(config);
  RunJobResult job;
  job.trial = make_trial(scenario.world, 0, std::move(scenario), config.world_path);
  const Scenario& s = job.trial.scenario;
  const auto path = [&](const std::string& name) { return (std::filesystem::path(out) / name).string(); };
  io::write_file(path("scenario.json"), io::scenario_to_json(s));
  // As `relayfleet bound` prints it.
  io::write_file(path("bound.json"), bound_report_json(bound_report(s, job.trial.bounds)));
  if (hooks.started) hooks.started(job.trial);

  render = render && config.sections.render.enabled;
  const render::RenderOptions& options = config.sections.render.options;
  PipelineOptions pipeline;
  pipeline.validate = true;
  pipeline.simulate = true;
  pipeline.sim = config.sections.sim;
  pipeline.check = config.sections.check;
  for (const MethodRun& m : config.methods) {
    if (hooks.planning) hooks.planning(m.label);
    PipelineOptions options_of_method = pipeline;
    if (hooks.progress) {
      options_of_method.on_progress =
          hooks.progress(m.label, methods::time_limit_of(*m.method, s, m.params));
    }
    if (hooks.planned) options_of_method.on_planned = [&] { hooks.planned(m.label); };
    MethodOutcome o{m.label, run_pipeline(job.trial, m, options_of_method)};
    const render::ProgressFn progress = [&](int frame, int total) {
      if (hooks.rendering) hooks.rendering(m.label, frame, total);
    };
    write_run_files(s, o.run, path(m.label), render ? &options : nullptr, progress);
    if (hooks.finished) hooks.finished(o, path(m.label));
    job.passed = job.passed && o.run.passed();
    job.outcomes.push_back(std::move(o));
  }
  if (render) {
    std::vector<render::ComparisonEntry> panels;
    // Only simulated plans have a run to show (an unsupported plan is not simulated).
    for (const auto& o : job.outcomes) {
      if (o.run.simulated) panels.push_back({o.label, &o.run.plan, &o.run.log});
    }
    if (!panels.empty()) render::render_comparison(s, panels, path("comparison.png"), options);
  }
  job.comparison = comparison_rows(job.outcomes, config.methods, job.trial);
  std::string csv;
  for (const auto& row : job.comparison) csv += io::csv_record(row);
  io::write_file(path("comparison.csv"), csv);
  return job;
}

}  // namespace relayfleet::study
