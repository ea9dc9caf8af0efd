// The plan target (docs/reliability.md): a fuzzed plan JSON checked by the validator and
// executed by the simulator on one fixed small scenario, then its log written and read back and
// compared with the plan by the plan-vs-sim check.
#include <algorithm>

#include "planner/check/validator.hpp"
#include "planner/core/error.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "sim/check.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tests/fuzz/targets.hpp"

namespace relayfleet::fuzz {
namespace {

// Two robots, three packages, capacity 2, with a range and a deadline so that the limit checks
// run too; small enough that a simulated step costs microseconds. tools/fuzz.sh plans every
// method on the same file for the seeds.
const std::string kScenarioFile =
    std::string(RELAYFLEET_SOURCE_DIR) + "/tests/fuzz/plan_sim_scenario.json";

// Bounds that keep one execution in milliseconds: a plan longer than this is simply not run
// (the simulator's own time limit still ends the ones that are: factor x planned end + 600 s).
constexpr std::size_t kMaxActions = 64;  // over all timelines
constexpr double kMaxPlannedEnd = 60.0;  // s

bool small_enough(const Plan& plan) {
  std::size_t actions = 0;
  double end = plan.predicted.makespan;
  for (double f : plan.predicted.robot_finish) end = std::max(end, f);
  for (const Timeline& tl : plan.timelines) {
    actions += tl.actions.size();
    if (!tl.actions.empty()) end = std::max(end, tl.actions.back().t_end);
  }
  return actions <= kMaxActions && end <= kMaxPlannedEnd;
}

}  // namespace

void fuzz_plan_sim(const std::string& data) {
  static const Scenario scenario = io::load_scenario_file(kScenarioFile);
  Plan plan;
  try {
    plan = io::plan_from_doc(io::parse_json(data, "fuzz.json"));
  } catch (const InputError&) {
    return;
  }
  // The command line refuses a plan whose timelines do not match the fleet (cmd_sim.cpp).
  if (static_cast<int>(plan.timelines.size()) != scenario.fleet_size()) return;
  (void)check::validate_plan(scenario, plan);
  if (!small_enough(plan)) return;

  sim::SimConfig config;
  config.dt = 0.1;
  config.time_limit_factor = 1.0;
  const sim::SimLog log = sim::io::stamped(sim::simulate(scenario, plan, config), scenario, plan);
  const std::string text = sim::io::log_to_jsonl(log);
  try {
    const sim::SimLog again = sim::io::log_from_jsonl(text, "written.jsonl");
    require_invariant(sim::io::log_to_jsonl(again) == text, "plan_sim",
                      "a simulated log reads back differently:\n" + text);
  } catch (const InputError& e) {
    require_invariant(false, "plan_sim", std::string("a simulated log is refused: ") + e.what());
  }
  (void)sim::check_run(plan, log.summary);
}

}  // namespace relayfleet::fuzz
