// relayfleet bench paths: the shortest-path service and every method that plans around
// obstacles, on the MovingAI warehouse (docs/design.md §12). Figures only; nothing is asserted.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

using study::fixed;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The scenario's points and its metric, built afresh (not shared with an earlier copy).
Scenario fresh(Scenario s) {
  s.metric_cache.reset();
  return s;
}

}  // namespace

void bench_paths(const std::vector<std::string>& only, const std::string& time_limit, bool quick) {
  const std::string world_file = share_path("worlds/warehouse-movingai.yaml");
  const world::World base = io::load_world_file(world_file);
  // The targets: every method's plan, distances included, within its default time
  // limit and 10 s at 1,000 x 50; 200 x 20 within 2 s.
  struct Size {
    int goals;
    int robots;
    double target;  // s
  };
  std::vector<Size> sizes = {{200, 20, 2.0}, {1000, 50, 10.0}};
  if (quick) sizes.resize(1);
  std::vector<std::vector<std::string>> paths_rows = {
      {"goals", "robots", "pieces", "corners", "edges", "points", "build_s"}};
  std::vector<std::vector<std::string>> rows = {{"goals", "robots", "method", "status", "fleet_km",
                                                 "plan_s", "time_limit_s", "target_s", "target",
                                                 "valid"}};
  for (const Size& size : sizes) {
    world::World w = base;
    w.goals.count = size.goals;
    w.robots.count = size.robots;
    const Scenario s = world::sample_scenario(w, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const Scenario measured = fresh(s);
    const paths::Metric* metric = paths::metric_of(measured);
    const double build = seconds_since(t0);
    std::cerr << "bench paths: " << size.goals << " goals x " << size.robots
              << " robots, metric in " << fixed(build, 3) << " s\n";
    paths_rows.push_back({std::to_string(size.goals), std::to_string(size.robots),
                          std::to_string(metric->space().pieces().size()),
                          std::to_string(metric->graph_nodes()),
                          std::to_string(metric->graph_edges()),
                          std::to_string(s.goals.size() + s.robots.size() + 1), fixed(build, 3)});
    for (const methods::MethodInfo& method : methods::all_methods()) {
      if (!only.empty() && std::find(only.begin(), only.end(), method.name) == only.end()) continue;
      const Scenario own = fresh(s);  // each method builds the paths on its own clock
      methods::ParamValues params = methods::default_params(method);
      if (!time_limit.empty() && methods::find_param(method, "time_limit") != nullptr) {
        params = params.with("time_limit", time_limit_arg(time_limit));
      }
      std::cerr << "bench paths: " << method.name << " ...\n";
      const Plan plan = methods::run_method(method, own, params);
      const bool unsupported = plan.status == PlanStatus::kUnsupported;
      const bool valid = unsupported || check::validate_plan(own, plan).empty();
      const double limit = methods::time_limit_of(method, own, params);
      const bool met = plan.planner_seconds <= size.target;
      rows.push_back({std::to_string(size.goals), std::to_string(size.robots), method.name,
                      to_string(plan.status),
                      unsupported ? "-" : fixed(plan.predicted.fleet_distance / 1000.0, 3),
                      fixed(plan.planner_seconds, 2), limit > 0 ? fixed(limit, 1) : "-",
                      fixed(size.target, 0),
                      unsupported ? "-"
                      : met       ? "met"
                                  : "missed",
                      valid ? "yes" : "NO"});
    }
  }
  std::cout << "world " << base.name << " (" << world_file << "), seed 1\n\n"
            << "Shortest paths: grown convex pieces, visibility-graph corners and edges, the "
               "points tabled, build time\n"
            << format_table(paths_rows) << "\n"
            << "Every method, time limit "
            << (time_limit.empty() ? std::string("at its default") : time_limit + " s")
            << ", distances built on its own clock\n"
            << format_table(rows);
}

}  // namespace relayfleet::cli
