// relayfleet render SCENARIO plan.json log.jsonl -o replay.mp4 [--still still.png] [--frames DIR]

#include <unistd.h>

#include <iostream>
#include <memory>

#include "planner/core/error.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/plan_json.hpp"
#include "render/io/options_io.hpp"
#include "render/replay.hpp"
#include "sim/io/log_jsonl.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/options.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/run_files.hpp"

namespace relayfleet::cli {
namespace {

struct RenderArgs {
  ScenarioArg scenario;
  std::string plan, log, out, still, frames;
  render::RenderOptions options;
};

int render_command(const RenderArgs& a) {
  study::require_writable(a.out, "--output");
  if (!a.still.empty()) study::require_writable(a.still, "--still");
  render::RenderOptions options = a.options;
  options.frames_dir = a.frames;
  const Scenario s = load_scenario_arg(a.scenario);
  const Plan plan = io::load_plan_file(a.plan);
  require_plan_for_arg(a.scenario, s, plan, a.plan);
  const sim::SimLog log = sim::io::load_log_file(a.log);
  render::check_log_matches(
      s, plan, log,
      {io::scenario_hash(s), io::plan_hash(plan), a.log, scenario_arg_name(a.scenario), a.plan});
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  render::render_replay(s, plan, log, options, a.out, [tty](int frame, int total) {
    if (!tty && frame % 300 == 0) std::cerr << "render: frame " << frame << "/" << total << "\n";
    if (tty && (frame == total || frame % 30 == 0)) {
      std::cerr << "\rrender: frame " << frame << "/" << total << std::flush;
    }
    if (tty && frame == total) std::cerr << "\n";
  });
  if (!a.still.empty()) render::render_still(s, plan, log, options, a.still);
  std::cerr << "wrote " << a.out << (a.still.empty() ? "" : " and " + a.still) << "\n";
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "render a logged run as an MP4 replay (and a still)");
  add_scenario_arg(sub, &a->scenario);
  sub->add_option("PLAN", a->plan, "plan JSON")->required();
  sub->add_option("LOG", a->log, "event log written by relayfleet sim")->required();
  sub->add_option("-o,--output", a->out, "MP4 to write (H.264, yuv420p)")->required();
  sub->add_option("--still", a->still, "also write the summary still as PNG");
  sub->add_option("--frames", a->frames, "also write every frame as PNG into this folder");
  add_render_options(sub, &a->options);
  return {sub, [a] { return render_command(*a); }};
}

}  // namespace relayfleet::cli
