// relayfleet cvrplib FILE.vrp [--time-limit S] [--iterations K] [--seed N]: solve a CVRPLIB
// instance with the route solver and print {"cost", "routes", "seconds"} as JSON.

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "planner/core/error.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/io/cvrplib.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/options.hpp"
#include "tools/relayfleet/plan_progress.hpp"

namespace relayfleet::cli {

namespace {

struct CvrplibArgs {
  std::string file;
  double time_limit = 10.0;
  long long iterations = 0;
  std::uint64_t seed = 1;
};

int cvrplib_command(const CvrplibArgs& a) {
  const io::CvrplibInstance inst = io::read_cvrplib_instance(a.file);
  if (a.time_limit <= 0.0 && a.iterations <= 0) {
    throw InputError({"command line", 0, 0, "--time-limit"},
                     "give a time limit or an iteration budget");
  }
  cvrp::CvrpParams p;
  p.seed = a.seed;
  p.time_limit_seconds = a.time_limit;
  p.max_iterations_without_improvement = a.iterations;
  p.restart_after = a.iterations > 0 ? a.iterations : p.restart_after;
  // On a terminal, a solve longer than 2 s shows its progress on stderr (stdout is the JSON).
  PlanProgress progress(inst.name + ": solving", a.time_limit, PlanProgress::terminal(), "");
  if (const SearchClock::Callback report = progress.callback()) {
    p.on_progress = [report](const cvrp::CvrpProgress& c) {
      report({"route solver", c.best_cost, c.elapsed_seconds, 0.0});
    };
  }
  const cvrp::CvrpResult r = cvrp::solve_cvrp(inst.problem, p);
  if (progress.reset()) {
    std::cerr << ": " << fixed(r.seconds, 1) << " s, cost " << fixed(r.solution.cost, 0) << "\n";
  }
  const auto problems = cvrp::validate_solution(inst.problem, r.solution);
  if (!problems.empty()) {
    std::cerr << "internal error: the solver's solution is invalid:\n";
    for (const auto& m : problems) std::cerr << "  " << m << "\n";
    return kExitInternal;
  }
  nlohmann::ordered_json j;
  j["instance"] = inst.name;
  j["cost"] = r.solution.cost;
  j["routes"] = r.solution.routes;
  j["seconds"] = r.seconds;
  j["iterations"] = r.iterations;
  j["seed"] = a.seed;
  std::cout << j.dump() << "\n";
  return kExitOk;
}

}  // namespace

Command add_cvrplib_command(CLI::App& app) {
  auto a = std::make_shared<CvrplibArgs>();
  CLI::App* sub = app.add_subcommand(
      "cvrplib", "solve a CVRPLIB instance (EUC_2D, rounded) and print the cost JSON");
  sub->add_option("FILE", a->file, "CVRPLIB .vrp file")->required();
  sub->add_option("--time-limit", a->time_limit,
                  "seconds of search (default 10; 0 = stop by --iterations only)")
      ->check(finite_non_negative());
  sub->add_option("--iterations", a->iterations,
                  "stop after this many iterations without improvement (deterministic); 0 = none")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", a->seed, "solver seed");
  return {sub, [a] { return cvrplib_command(*a); }};
}

}  // namespace relayfleet::cli
