// relayfleet sim SCENARIO plan.json -o log.jsonl [--summary summary.json]
// relayfleet check plan.json summary.json [--tol-distance 0.01] [--tol-makespan 0.01]

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "planner/io/plan_json.hpp"
#include "planner/io/text_file.hpp"
#include "sim/check.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/options.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/pipeline.hpp"

namespace relayfleet::cli {

namespace {

// The log being written, removed by the handler below when SIGINT or SIGTERM stops the run.
char g_partial_log[4096];

extern "C" void remove_partial_log(int sig) {
  if (g_partial_log[0] != '\0') ::unlink(g_partial_log);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

/// While alive, SIGINT and SIGTERM (unless ignored) remove the file watch() names before they
/// end the process: an interrupted simulation leaves no partial log behind. The two signals are
/// held from construction until watch(), so none can come between the file's creation and its
/// registration.
class RemoveOnSignal {
 public:
  RemoveOnSignal() {
    g_partial_log[0] = '\0';
    sigset_t set;
    ::sigemptyset(&set);
    for (std::size_t i = 0; i < 2; ++i) {
      struct sigaction act {};
      act.sa_handler = remove_partial_log;
      ::sigemptyset(&act.sa_mask);
      ::sigaction(kSignals[i], nullptr, &old_[i]);
      if (old_[i].sa_handler != SIG_IGN) ::sigaction(kSignals[i], &act, nullptr);
      ::sigaddset(&set, kSignals[i]);
    }
    ::sigprocmask(SIG_BLOCK, &set, &old_mask_);
  }
  ~RemoveOnSignal() {
    for (std::size_t i = 0; i < 2; ++i) ::sigaction(kSignals[i], &old_[i], nullptr);
    ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
  }
  RemoveOnSignal(const RemoveOnSignal&) = delete;
  RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

  void watch(const std::string& temp) {
    std::snprintf(g_partial_log, sizeof g_partial_log, "%s", temp.c_str());
    ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
  }

 private:
  static constexpr int kSignals[2] = {SIGINT, SIGTERM};
  struct sigaction old_[2] {};
  sigset_t old_mask_{};
};

struct SimArgs {
  ScenarioArg scenario;
  std::string plan;
  std::string log;
  std::string summary;
  sim::SimConfig config;
};

int sim_command(const SimArgs& a) {
  const Scenario s = load_scenario_arg(a.scenario);
  const Plan plan = io::load_plan_file(a.plan);
  study::require_simulable(s, scenario_arg_name(a.scenario), plan, a.plan);
  const auto t0 = std::chrono::steady_clock::now();
  // Poses go to the file as they are taken: a long mission's never pile up in memory.
  sim::SimLog log;
  {
    RemoveOnSignal guard;
    sim::io::LogFileWriter writer(a.log, sim::io::log_header(s, plan, a.config));
    guard.watch(writer.temp_path());
    log = sim::io::stamped(sim::simulate(s, plan, a.config, &writer), s, plan);
    writer.finish(log.summary);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.summary.empty()) io::write_file(a.summary, sim::io::summary_to_json(log.summary));
  const auto& sum = log.summary;
  std::cerr << "sim " << plan.method << ": fleet distance " << fixed(sum.fleet_distance, 1)
            << " m (planned " << fixed(plan.predicted.fleet_distance, 1) << "), makespan "
            << fixed(sum.makespan, 1) << " s, " << sum.delivered << "/" << sum.packages
            << " delivered, " << sum.violations << " violations; "
            << (sum.steps > 0 ? std::to_string(sum.steps) + " steps" : std::string("event-driven"))
            << " in " << fixed(wall, 2) << " s ("
            << fixed(wall > 0 ? sum.sim_seconds / wall : 0.0, 0) << "x real time)\n";
  return sum.violations == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_sim_command(CLI::App& app) {
  auto a = std::make_shared<SimArgs>();
  CLI::App* sub = app.add_subcommand("sim", "execute a plan in the Box2D world and log what happened");
  add_scenario_arg(sub, &a->scenario);
  sub->add_option("PLAN", a->plan, "plan JSON")->required();
  sub->add_option("-o,--output", a->log, "event log to write (JSON Lines)")->required();
  sub->add_option("--summary", a->summary, "summary JSON to write");
  add_sim_options(sub, &a->config);
  return {sub, [a] { return sim_command(*a); }};
}

namespace {

struct CheckArgs {
  std::string plan;
  std::string summary;
  double tol_distance = 0.01;
  double tol_makespan = 0.01;
};

int check_command(const CheckArgs& a) {
  const Plan plan = io::load_plan_file(a.plan);
  const sim::SimSummary summary = sim::io::load_summary_file(a.summary);
  sim::io::require_summary_for(plan, a.plan, summary, a.summary);
  sim::CheckTolerances tol;
  tol.fleet_distance = tol.robot_distance = a.tol_distance;
  tol.makespan = a.tol_makespan;
  const sim::CheckReport report = sim::check_run(plan, summary, tol);
  std::cout << sim::format_check_report(report);
  return report.passed ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand(
      "check", "compare a simulation summary with the plan's predictions (exit 3 when it fails)");
  sub->add_option("PLAN", a->plan, "plan JSON")->required();
  sub->add_option("SUMMARY", a->summary, "summary JSON written by relayfleet sim")->required();
  sub->add_option("--tol-distance", a->tol_distance,
                  "relative tolerance on fleet and robot distance")
      ->check(finite_non_negative());
  sub->add_option("--tol-makespan", a->tol_makespan, "relative tolerance on the makespan")
      ->check(finite_non_negative());
  return {sub, [a] { return check_command(*a); }};
}

}  // namespace relayfleet::cli
