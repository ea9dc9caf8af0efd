// relayfleet bench pdp: the pdp method on generated general scenarios beside every other method,
// and against cvrp on the paper's one-origin worlds.

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

// The paper's seven worlds (configs/paper.yaml) and the seeds of the comparison with cvrp.
const std::vector<std::string> kPaperWorlds = {
    "small-dense",     "small-sparse",       "medium-balanced",     "medium-high-capacity",
    "large-warehouse", "large-distribution", "capacity-constrained"};
constexpr int kSeeds = 3;
constexpr double kVsCvrpSeconds = 5.0;  // s, the time limit of both methods unless given

double draw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

Scenario general_bench_scenario(int requests, int robots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double side = 1000.0 * std::sqrt(requests / 1000.0);
  const auto point = [&] { return Vec2{draw(rng) * side, draw(rng) * side}; };
  Scenario s;
  s.workspace = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  s.has_depot = false;
  s.depot = {side / 2, side / 2};
  for (int k = 0; k < requests; ++k) {
    s.origins.push_back(point());
    s.goals.push_back(point());
    s.sizes.push_back(1 + static_cast<int>(rng() % 3));
  }
  // One robot in five a fast cart of capacity 8, the rest couriers of capacity 4; every other
  // robot ends where it started.
  for (int m = 0; m < robots; ++m) {
    s.robots.push_back(point());
    const bool cart = m % 5 == 0;
    s.capacities.push_back(cart ? 8 : 4);
    s.speeds.push_back(cart ? 2.5 : 1.5);
    s.ends.push_back(m % 2 == 0 ? std::optional<Vec2>(s.robots.back()) : std::nullopt);
  }
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.world = "bench-general";
  s.seed = seed;
  return s;
}

namespace {

Plan timed_run(const std::string& name, const Scenario& s, const std::string& time_limit,
               double* seconds) {
  const methods::MethodInfo& method = *methods::find_method(name);
  auto params = methods::default_params(method);
  if (!time_limit.empty() && methods::find_param(method, "time_limit") != nullptr) {
    params = params.with("time_limit", time_limit_arg(time_limit));
  }
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan = methods::run_method(method, s, params);
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

void bench_general(bool large, const std::string& time_limit) {
  std::vector<std::pair<int, int>> sizes = {{1000, 50}};
  if (large) sizes.emplace_back(10000, 500);
  std::vector<std::vector<std::string>> rows = {{"requests", "robots", "method", "status",
                                                 "seconds", "time_limit_s", "stopped",
                                                 "fleet_distance_km", "unserved"}};
  for (const auto& [n, m] : sizes) {
    const Scenario s = general_bench_scenario(n, m, 1);
    // pdp first, then every other method: those that plan the general form with their time,
    // the others with their refusal (status unsupported, no distance).
    std::vector<std::string> names = {"pdp"};
    for (const std::string& other : methods::method_names()) {
      if (other != "pdp") names.push_back(other);
    }
    for (const std::string& name : names) {
      double seconds = 0.0;
      const Plan plan = timed_run(name, s, time_limit, &seconds);
      const bool planned = plan.status != PlanStatus::kUnsupported;
      rows.push_back(
          {std::to_string(n), std::to_string(m), name, to_string(plan.status), fixed(seconds, 2),
           plan.budget.time_limit > 0.0 ? fixed(plan.budget.time_limit, 1) : "-",
           plan.budget.stopped, planned ? fixed(plan.predicted.fleet_distance / 1000.0, 2) : "-",
           std::to_string(plan.unserved.size())});
      std::cerr << "  " << n << " x " << m << " " << name << ": " << fixed(seconds, 2) << " s\n";
    }
  }
  std::cout << format_table(rows);
}

void bench_vs_cvrp(const std::string& time_limit) {
  const std::string limit = time_limit.empty() ? fixed(kVsCvrpSeconds, 1) : time_limit;
  std::vector<std::vector<std::string>> rows = {
      {"world", "seed", "cvrp_km", "pdp_km", "gap_pct", "pdp_stopped"}};
  double sum = 0.0;
  int runs = 0;
  for (const std::string& name : kPaperWorlds) {
    const world::World w = io::load_world_file(share_path("worlds/" + name + ".yaml"));
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Scenario s = world::sample_scenario(w, static_cast<std::uint64_t>(seed));
      double cs = 0.0, ps = 0.0;
      const Plan c = timed_run("cvrp", s, limit, &cs);
      const Plan p = timed_run("pdp", s, limit, &ps);
      const double gap = 100.0 * (p.predicted.fleet_distance - c.predicted.fleet_distance) /
                         c.predicted.fleet_distance;
      sum += gap;
      ++runs;
      rows.push_back({name, std::to_string(seed), fixed(c.predicted.fleet_distance / 1000.0, 3),
                      fixed(p.predicted.fleet_distance / 1000.0, 3), fixed(gap, 2),
                      p.budget.stopped});
      std::cerr << "  " << name << " seed " << seed << ": gap " << fixed(gap, 2) << " %\n";
    }
  }
  std::cout << format_table(rows);
  std::cout << "mean gap of pdp to cvrp at " << limit << " s: " << fixed(sum / runs, 2)
            << " % over " << runs << " runs (target: at most 1 %)\n";
}

}  // namespace

void bench_pdp(bool large, bool vs_cvrp, const std::string& time_limit) {
  if (vs_cvrp) {
    bench_vs_cvrp(time_limit);
  } else {
    bench_general(large, time_limit);
  }
}

}  // namespace relayfleet::cli
