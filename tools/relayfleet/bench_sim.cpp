// relayfleet bench sim: how fast the simulator runs plans of growing fleets.

#include <chrono>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/world/world.hpp"
#include "sim/simulate.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kMovingSeconds = 1000.0;   // s of sim time of the all-moving run
constexpr double kLaneLength = 1000.0;      // m, each robot's lane in the all-moving run
constexpr int kTargetRobots = 100;          // the fleet size the target is stated for
constexpr double kTargetRealTime = 5000.0;  // sim s per wall s wanted at kTargetRobots

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// large-distribution seed 1 with `robots` robots and the world's ratio of 7.5 goals per robot
// (300 goals for 40 robots).
Scenario distribution_scenario(int robots) {
  world::World w = io::load_world_file(share_path("worlds/large-distribution.yaml"));
  w.robots.count = robots;
  w.goals.count = robots * 15 / 2;
  return world::sample_scenario(w, 1);
}

Plan plan_with(const std::string& method, const Scenario& s) {
  const methods::MethodInfo* m = methods::find_method(method);
  return methods::run_method(*m, s, methods::default_params(*m));
}

// Every robot shuttles between the two ends of its own straight lane for kMovingSeconds, so all
// of them travel at every step: the simulator's worst case per robot.
std::pair<Scenario, Plan> moving_case(int robots) {
  Scenario s;
  const double width = kLaneLength + 20.0;
  const double height = 2.0 * robots + 10.0;
  s.workspace = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  s.depot = {5.0, 5.0};
  s.speed = 1.5;
  s.capacity = 1;
  s.world = "all-moving";
  Plan plan;
  plan.method = "all-moving";
  for (int r = 0; r < robots; ++r) {
    const Vec2 a{10.0, 5.0 + 2.0 * r};
    const Vec2 b{10.0 + kLaneLength, a.y};
    s.robots.push_back(a);
    schedule::TimelineBuilder tb(r, a, s.speed, 0.0);
    while (tb.time() < kMovingSeconds) {
      tb.travel(b);
      tb.travel(a);
    }
    plan.timelines.push_back(tb.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  return {std::move(s), std::move(plan)};
}

// One table row: plans (unless `method` is all-moving) and simulates, timing both; peak memory
// covers scenario, plan and simulation.
std::vector<std::string> measure(int robots, const std::string& method, double* x_real) {
  reset_peak_rss();
  auto t0 = Clock::now();
  Scenario s;
  Plan plan;
  if (method == "all-moving") {
    std::tie(s, plan) = moving_case(robots);
  } else {
    s = distribution_scenario(robots);
    plan = plan_with(method, s);
  }
  const double plan_wall = seconds_since(t0);
  t0 = Clock::now();
  const sim::SimLog log = sim::simulate(s, plan, sim::SimConfig{});
  const double wall = seconds_since(t0);
  const sim::SimSummary& sum = log.summary;
  *x_real = sum.sim_seconds / wall;
  std::string target = "-";
  if (robots == kTargetRobots) {
    target =
        ">= " + fixed(kTargetRealTime, 0) + "x: " + (*x_real >= kTargetRealTime ? "met" : "missed");
  }
  std::cerr << "  " << robots << " robots " << method << ": plan " << fixed(plan_wall, 2)
            << " s, sim " << fixed(wall, 2) << " s (" << fixed(*x_real, 0) << "x real time)\n";
  return {std::to_string(robots),
          method,
          std::to_string(s.packages()),
          fixed(plan_wall, 2),
          fixed(wall, 3),
          std::to_string(sum.steps),
          fixed(sum.sim_seconds, 1),
          fixed(static_cast<double>(sum.steps) / wall, 0),
          fixed(*x_real, 0),
          fixed(robots * sum.sim_seconds / wall, 0),
          std::to_string(sum.violations),
          fixed(peak_rss_mb(), 1),
          target};
}

}  // namespace

void bench_sim(bool quick) {
  std::vector<int> fleets = {20, 100, 500};
  if (quick) fleets.resize(2);
  const std::vector<std::string> cases = {"hungarian-batched", "vcst-rcp", "all-moving"};
  std::vector<std::vector<std::string>> rows = {
      {"robots", "plan", "goals", "plan_wall_s", "sim_wall_s", "steps", "sim_s", "steps_per_s",
       "x_real_time", "robot_s_per_s", "violations", "peak_rss_mb", "target"}};
  std::string at_target;
  for (int robots : fleets) {
    for (const std::string& c : cases) {
      double x_real = 0.0;
      rows.push_back(measure(robots, c, &x_real));
      if (robots == kTargetRobots) at_target += " " + c + " " + fixed(x_real, 0) + "x;";
    }
  }
  std::cout << format_table(rows);
  std::cout << "dt " << fixed(sim::SimConfig{}.dt, 3) << " s, collisions off; large-distribution"
            << " seed 1 (7.5 goals per robot); all-moving: every robot travelling for "
            << fixed(kMovingSeconds, 0) << " s\n";
  if (!at_target.empty()) {
    at_target.pop_back();
    std::cout << "target: " << kTargetRobots << " robots >= " << fixed(kTargetRealTime, 0)
              << "x real time; measured:" << at_target << "\n";
  }
}

}  // namespace relayfleet::cli
