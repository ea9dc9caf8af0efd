// relayfleet bench sim: how fast the simulator runs plans of growing fleets, with robot-robot
// contacts off and on, beside the cost of Box2D's own Step for the same bodies, and how much memory
// each run needs (every case in a child process of its own).

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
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

constexpr double kMovingSeconds = 1000.0;    // s of sim time of the all-moving run
constexpr double kLaneLength = 1000.0;       // m, each robot's lane in the all-moving run
constexpr double kSteppedHorizon = 3000.0;   // s of a plan simulated with Box2D stepped at dt
constexpr double kTargetMovingOff = 10000.0; // x real time, 100 robots all moving, contacts off
constexpr double kTargetLargeOff = 1000.0;   // x real time, 1,000 robots all moving, contacts off
constexpr double kTargetStepRatio = 1.2;     // sim wall / Box2D Step wall, 100 robots, contacts on
constexpr double kTargetRssMb = 300.0;       // MB, 500 robots on the 64,000 s relay plan
constexpr double kTargetWarehouse = 10000.0;  // x real time, 100 robots among the shelves

// The warehouse: like MovingAI's warehouse-20-40-10-2-1 (321 x 123 cells of 1 m), 20 columns x
// 40 rows of 10 x 2 m shelves with 1 m aisles between them and 50 m open at either end.
constexpr int kShelfColumns = 20;
constexpr int kShelfRows = 40;
constexpr double kShelfLength = 10.0;     // m, along x
constexpr double kShelfDepth = 2.0;       // m, along y
constexpr double kAisle = 1.0;            // m
constexpr double kWarehouseEnd = 50.0;    // m of open floor left and right of the shelves
constexpr double kWarehouseRadius = 0.3;  // m, the robots' discs: 0.2 m clear in an aisle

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

// x of the centre of vertical aisle c (0 .. kShelfColumns) and y of horizontal aisle k
// (0 .. kShelfRows) of the warehouse, m.
double aisle_x(int c) { return kWarehouseEnd + (kShelfLength + kAisle) * c + 0.5 * kAisle; }
double aisle_y(int k) { return kAisle + (kShelfDepth + kAisle) * k - 0.5 * kAisle; }

// The warehouse's shelves as obstacles; every robot loops for kMovingSeconds along its own
// circuit: from the open end along a horizontal aisle to a vertical one, up or down it to a
// second horizontal aisle and back to the open end, each a chain of back-to-back travels.
std::pair<Scenario, Plan> warehouse_case(int robots) {
  Scenario s;
  const double width = 2.0 * kWarehouseEnd + kShelfColumns * (kShelfLength + kAisle) + kAisle;
  const double height = kShelfRows * (kShelfDepth + kAisle) + kAisle + 2.0;
  s.workspace = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  for (int c = 0; c < kShelfColumns; ++c) {
    for (int k = 0; k < kShelfRows; ++k) {
      const double x = aisle_x(c) + 0.5 * kAisle;
      const double y = aisle_y(k) + 0.5 * kAisle;
      const double x1 = x + kShelfLength;
      const double y1 = y + kShelfDepth;
      s.obstacles.push_back({{x, y}, {x1, y}, {x1, y1}, {x, y1}});
    }
  }
  s.robot_radius = kWarehouseRadius;
  s.depot = {5.0, 5.0};
  s.speed = 1.5;
  s.capacity = 1;
  s.world = "warehouse";
  Plan plan;
  plan.method = "warehouse";
  for (int r = 0; r < robots; ++r) {
    const int k0 = r % (kShelfRows + 1);
    const int k1 = (k0 + 7 + r / (kShelfRows + 1)) % (kShelfRows + 1);
    const double x_end = r % 2 == 0 ? 0.5 * kWarehouseEnd - 0.1 * r : width - 0.5 * kWarehouseEnd;
    const double x_turn = aisle_x(1 + (r * 7) % (kShelfColumns - 1));
    const Vec2 start{x_end, aisle_y(k0)};
    s.robots.push_back(start);
    schedule::TimelineBuilder tb(r, start, s.speed, 0.0);
    while (tb.time() < kMovingSeconds) {
      tb.travel({x_turn, aisle_y(k0)});
      tb.travel({x_turn, aisle_y(k1)});
      tb.travel({x_end, aisle_y(k1)});
      tb.travel(start);
    }
    plan.timelines.push_back(tb.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  return {std::move(s), std::move(plan)};
}

// The plan's actions that begin before `horizon` (s): stepping Box2D through a whole relay
// mission of 1,000 robots would take most of an hour, and its speed per simulated second shows
// in the first part already. Packages left on board show as undelivered.
Plan cut_at(Plan plan, double horizon) {
  for (Timeline& tl : plan.timelines) {
    std::erase_if(tl.actions, [horizon](const Action& a) { return a.t_start >= horizon; });
  }
  return plan;
}

struct Case {
  int robots = 0;
  std::string plan;  // a method, "all-moving" or "warehouse"
  bool collisions = false;
};

struct Timed {
  sim::SimSummary summary;
  double wall = 0.0;  // s
  sim::SimTiming timing;
};

Timed timed_run(const Scenario& s, const Plan& plan, const sim::SimConfig& config) {
  sim::DropLines drop;
  Timed t;
  const auto t0 = Clock::now();
  t.summary = sim::simulate(s, plan, config, &drop, &t.timing).summary;
  t.wall = seconds_since(t0);
  return t;
}

std::string target_of(const Case& c, double x_real, double ratio, double rss) {
  const auto mark = [](const std::string& what, bool met) {
    return what + ": " + (met ? "met" : "missed");
  };
  if (c.plan == "all-moving" && c.robots == 100 && !c.collisions) {
    return mark(">= " + fixed(kTargetMovingOff, 0) + "x", x_real >= kTargetMovingOff);
  }
  if (c.plan == "all-moving" && c.robots == 1000 && !c.collisions) {
    return mark(">= " + fixed(kTargetLargeOff, 0) + "x", x_real >= kTargetLargeOff);
  }
  if (c.plan == "all-moving" && c.robots == 100 && c.collisions) {
    return mark("<= " + fixed(kTargetStepRatio, 1) + " Step", ratio <= kTargetStepRatio);
  }
  if (c.plan == "warehouse" && c.robots == 100) {
    return mark(">= " + fixed(kTargetWarehouse, 0) + "x", x_real >= kTargetWarehouse);
  }
  if (c.plan == "vcst-rcp" && c.robots == 500 && !c.collisions) {
    return mark("<= " + fixed(kTargetRssMb, 0) + " MB", rss <= kTargetRssMb);
  }
  return "-";
}

// One table row, measured in the calling process: plans (unless all-moving), simulates with the
// log's lines dropped as they come, and times Box2D's Step for the same bodies (the run itself
// with contacts on, a run stepped at dt otherwise).
std::vector<std::string> measure(const Case& c) {
  Scenario s;
  Plan plan;
  const auto t0 = Clock::now();
  if (c.plan == "all-moving") {
    std::tie(s, plan) = moving_case(c.robots);
  } else if (c.plan == "warehouse") {
    std::tie(s, plan) = warehouse_case(c.robots);
  } else {
    s = distribution_scenario(c.robots);
    plan = plan_with(c.plan, s);
  }
  const double plan_wall = seconds_since(t0);
  sim::SimConfig config;
  config.collisions = c.collisions;
  // Stepped runs of long relay missions: their first kSteppedHorizon seconds.
  const bool cut = plan.predicted.makespan > kSteppedHorizon;
  const Plan stepped_plan = cut ? cut_at(plan, kSteppedHorizon) : plan;
  reset_peak_rss();
  const Timed run = timed_run(s, c.collisions ? stepped_plan : plan, config);
  const double rss = peak_rss_mb();
  Timed box2d = run;
  if (!c.collisions) {
    sim::SimConfig fixed_steps = config;
    fixed_steps.fixed_steps = true;
    box2d = timed_run(s, stepped_plan, fixed_steps);
  }
  const double x_real = run.summary.sim_seconds / run.wall;
  const double box2d_x_real = box2d.summary.sim_seconds / box2d.timing.box2d_seconds;
  // With contacts on: wall time of the run over the time Box2D's Step took in it.
  const double ratio = c.collisions ? run.wall / run.timing.box2d_seconds : 0.0;
  std::cerr << "  " << c.robots << " robots " << c.plan << (c.collisions ? " solid" : "")
            << ": plan " << fixed(plan_wall, 2) << " s, sim " << fixed(run.wall, 3) << " s ("
            << fixed(x_real, 0) << "x real time, " << run.summary.violations
            << " violations; Box2D " << box2d.summary.violations << ")\n";
  return {std::to_string(c.robots),
          c.plan,
          c.collisions ? "on" : "off",
          std::to_string(s.packages()),
          fixed(plan_wall, 2),
          fixed(run.summary.sim_seconds, 0) + (c.collisions && cut ? "*" : ""),
          fixed(run.wall, 3),
          fixed(x_real, 0),
          std::to_string(run.summary.steps),
          fixed(box2d.timing.box2d_seconds, 3),
          fixed(box2d_x_real, 0) + (cut ? "*" : ""),
          c.collisions ? fixed(ratio, 2) : "-",
          fixed(rss, 1),
          target_of(c, x_real, ratio, rss)};
}

// Runs measure(c) in a child process, so that its peak memory is its own; the row comes back
// through a pipe, one cell per line.
std::vector<std::string> measure_in_child(const Case& c) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    int status = 0;
    std::string text;
    try {
      for (const std::string& cell : measure(c)) text += cell + "\n";
    } catch (const std::exception& e) {
      std::cerr << "  " << c.robots << " robots " << c.plan << ": " << e.what() << "\n";
      status = 1;
    }
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fds[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    std::cerr.flush();
    ::_exit(status);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  ssize_t n = 0;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::vector<std::string> row;
  std::istringstream lines(text);
  for (std::string cell; std::getline(lines, cell);) row.push_back(cell);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || row.empty()) {
    row = {std::to_string(c.robots), c.plan, c.collisions ? "on" : "off", "failed"};
  }
  return row;
}

}  // namespace

void bench_sim(bool quick, const std::vector<int>& robots) {
  std::vector<int> fleets = quick ? std::vector<int>{20, 100} : std::vector<int>{20, 100, 500, 1000};
  if (!robots.empty()) fleets = robots;
  std::vector<Case> cases;
  for (const bool collisions : {false, true}) {
    for (const int fleet : fleets) {
      for (const std::string plan : {"hungarian-batched", "vcst-rcp", "all-moving"}) {
        cases.push_back({fleet, plan, collisions});
      }
      // Discs in 1 m aisles cannot pass each other: the warehouse is for contacts off.
      if (!collisions) cases.push_back({fleet, "warehouse", false});
    }
  }
  std::vector<std::vector<std::string>> rows = {
      {"robots", "plan", "contacts", "goals", "plan_wall_s", "sim_s", "sim_wall_s", "x_real_time",
       "box2d_steps", "box2d_step_s", "box2d_x_real", "wall_per_step", "peak_rss_mb", "target"}};
  for (const Case& c : cases) rows.push_back(measure_in_child(c));
  std::cout << format_table(rows);
  std::cout
      << "dt " << fixed(sim::SimConfig{}.dt, 3) << " s; large-distribution seed 1 (7.5 goals per"
      << " robot); all-moving: every robot travelling for " << fixed(kMovingSeconds, 0)
      << " s; warehouse: the same among " << kShelfColumns * kShelfRows << " shelves of "
      << fixed(kShelfLength, 0) << " x " << fixed(kShelfDepth, 0) << " m with " << fixed(kAisle, 0)
      << " m aisles (like MovingAI warehouse-20-40-10-2-1, 321 x 123 m), discs of "
      << fixed(kWarehouseRadius, 1) << " m, circuits of back-to-back travels"
      << ". Contacts off: event to event (box2d_*: the same plan with Box2D stepped at dt, its "
         "Step time alone). Contacts on: Box2D stepped at dt; box2d_step_s is the time inside "
         "its Step in the same run, wall_per_step = sim_wall_s / box2d_step_s. * = the first "
      << fixed(kSteppedHorizon, 0)
      << " s of the plan. Log lines are sampled and dropped (as in a batch); peak_rss_mb is the "
         "simulation's peak in a process of its own.\n";
  std::cout << "targets: 100 robots all moving, contacts off >= " << fixed(kTargetMovingOff, 0)
            << "x, on <= " << fixed(kTargetStepRatio, 1)
            << "x Box2D's Step; 1000 robots all moving, contacts off >= "
            << fixed(kTargetLargeOff, 0)
            << "x; 100 robots in the warehouse >= " << fixed(kTargetWarehouse, 0)
            << "x; 500 robots vcst-rcp (64,000 s) <= " << fixed(kTargetRssMb, 0) << " MB\n";
}

}  // namespace relayfleet::cli
