// relayfleet run CONFIG.yaml [-o OUTDIR]: the main job for one configuration. Samples (or
// loads) the scenario, bounds it, plans with every method, validates, simulates, checks,
// renders a replay per method and a side-by-side still, and prints the comparison.

#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/plan_progress.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/config.hpp"
#include "tools/study/run_job.hpp"

namespace relayfleet::cli {
namespace {

struct RunArgs {
  std::string config;
  std::string out;
  bool no_render = false;
  std::string time_limit;  // "" = the config's
};

// Progress on stderr: one line per method, the frame count redrawn in place on a terminal.
study::RunJobHooks progress_hooks(bool render) {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  study::RunJobHooks h;
  h.started = [](const study::Trial& t) {
    const Scenario& s = t.scenario;
    const std::vector<RobotKind> kinds = robot_kinds(s);
    const std::string capacity = kinds.size() > 1 ? std::to_string(kinds.front().capacity) + "-" +
                                                        std::to_string(kinds.back().capacity)
                                                  : std::to_string(s.capacity);
    std::cerr << "scenario: " << (s.world.empty() ? "(scenario file)" : s.world) << " seed " << s.seed
              << ", " << s.packages() << " packages, " << s.fleet_size() << " robots, capacity "
              << capacity << "; lower bound " << fixed(t.bounds.lower_bound, 1) << " m\n";
  };
  h.planning = [](const std::string& label) { std::cerr << label << ": planning" << std::flush; };
  // One progress line per method, redrawn in place on a terminal while a long plan searches.
  auto line = std::make_shared<std::unique_ptr<PlanProgress>>();
  h.progress = [tty, line](const std::string& label, double time_limit) {
    *line = std::make_unique<PlanProgress>(label + ": planning", time_limit, tty);
    return (*line)->callback();
  };
  h.planned = [line](const std::string&) {
    if (*line) (*line)->reset();  // the line is the bare label again, for what follows on it
  };
  h.rendering = [tty](const std::string& label, int frame, int total) {
    if (tty && (frame % 30 == 0 || frame == total)) {
      std::cerr << "\r" << label << ": rendering frame " << frame << "/" << total << std::flush;
    }
  };
  h.finished = [tty, render, line](const study::MethodOutcome& o, const std::string& dir) {
    const std::string budget = budget_text(o.run.plan.budget);
    if (!o.run.simulated) {
      std::cerr << " " << fixed(o.run.plan.planner_seconds, 3) << " s" << budget
                << (o.run.plan.status == PlanStatus::kUnsupported ? ", unsupported" : "")
                << ", not simulated\n";
      return;
    }
    if (!render || !tty) {
      const long long steps = o.run.log.summary.steps;
      std::cerr << " " << fixed(o.run.plan.planner_seconds, 3) << " s" << budget << ", simulated "
                << (steps > 0 ? "in " + std::to_string(steps) + " steps" : std::string("event to event"))
                << (render ? ", replay " + dir + "/replay.mp4" : "") << "\n";
      return;
    }
    std::cerr << "\r" << o.label << ": planned in " << fixed(o.run.plan.planner_seconds, 3)
              << " s" << budget << ", replay " << dir << "/replay.mp4\n";
  };
  return h;
}

int run_command(const RunArgs& a) {
  study::RunConfig config = study::load_run_config(a.config);
  if (!a.time_limit.empty()) {
    const ParamValue limit = time_limit_arg(a.time_limit);
    for (study::MethodRun& m : config.methods) m.params = m.params.with("time_limit", limit);
  }
  const std::string out = a.out.empty() ? config.output : a.out;
  const bool render = !a.no_render && config.sections.render.enabled;
  const study::RunJobResult job = study::run_job(config, out, render, progress_hooks(render));
  std::cout << format_table(job.comparison);
  for (const study::MethodOutcome& o : job.outcomes) std::cout << plan_problem_text(o.label, o.run.plan);
  std::cout << "outputs in " << out << "/"
            << (render ? " (replays: <method>/replay.mp4, comparison.png)" : "")
            << "\n";
  return job.passed ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand(
      "run", "the main job: plan with every method, simulate, check, render, compare");
  sub->add_option("CONFIG", a->config, "run configuration YAML (see configs/default.yaml)")->required();
  sub->add_option("-o,--output", a->out, "output folder (default: the config's 'output')");
  sub->add_flag("--no-render", a->no_render, "skip the replays and stills");
  add_time_limit_option(sub, &a->time_limit);
  return {sub, [a] { return run_command(*a); }};
}

}  // namespace relayfleet::cli
