#include "sim/executor.hpp"

#include <algorithm>
#include <cassert>

#include "planner/check/validator.hpp"
#include "sim/text.hpp"

namespace relayfleet::sim {
namespace {

/// s, slack on the plan's stated times: the validator's, since plans' times are rounded alike.
double time_tolerance() { return check::ValidationOptions{}.time_tolerance; }

std::string action_name(int robot, int index, const Action& a) {
  return "robot " + std::to_string(robot) + "'s action " + std::to_string(index) + " (" +
         to_string(a.kind) + ")";
}

}  // namespace

Executor::Executor(const Scenario& scenario, const Plan& plan, const SimConfig& config,
                   Bodies& bodies, Recorder& recorder)
    : scenario_(scenario),
      plan_(plan),
      config_(config),
      bodies_(bodies),
      recorder_(recorder),
      stand_off_(scenario, config),
      custody_(scenario),
      timelines_(static_cast<std::size_t>(scenario.fleet_size()), nullptr),
      runs_(static_cast<std::size_t>(scenario.fleet_size())) {
  off_transfer_ = find_off_transfer_relays();
  for (const Timeline& tl : plan.timelines) {
    if (tl.robot < 0 || tl.robot >= scenario.fleet_size() || timelines_[tl.robot] != nullptr) {
      violation(-1, 0.0, "bad-timeline",
                "the plan has a timeline for robot " + std::to_string(tl.robot) +
                    ", which is not a robot of the scenario or has a timeline already; skipped");
      continue;
    }
    timelines_[tl.robot] = &tl;
  }
  for (int r = 0; r < scenario.fleet_size(); ++r) {
    bodies_.set_resting(r, true);
    schedule(r, 0.0);
  }
}

const Action& Executor::action_of(int robot) const {
  return timelines_[robot]->actions[runs_[robot].action];
}

const Action* Executor::current_action(int robot) const {
  const Timeline* tl = timelines_[robot];
  const int i = runs_[robot].action;
  return tl != nullptr && i < static_cast<int>(tl->actions.size()) ? &tl->actions[i] : nullptr;
}

void Executor::schedule(int robot, double t) {
  RobotRun& run = runs_[robot];
  ++run.version;
  queue_.push({t, robot, run.version});
}

std::optional<double> Executor::next_event_time() {
  while (!queue_.empty() && queue_.top().version != runs_[queue_.top().robot].version) {
    queue_.pop();
  }
  if (queue_.empty()) return std::nullopt;
  return queue_.top().t;
}

void Executor::settle(double horizon) {
  while (!queue_.empty() && queue_.top().t <= horizon) {
    const Pending p = queue_.top();
    queue_.pop();
    if (p.version != runs_[p.robot].version) continue;
    process(p.robot, p.t);
  }
}

void Executor::process(int robot, double t) {
  switch (runs_[robot].phase) {
    case Phase::kIdle:
      start_action(robot, t);
      break;
    case Phase::kService:
      end_service(robot);
      break;
    case Phase::kWait:
      end_wait(robot, t);
      break;
    case Phase::kTravel:
    case Phase::kDone:
      assert(false && "nothing is scheduled while travelling or done");
      break;
  }
}

void Executor::start_action(int robot, double t) {
  const Timeline* tl = timelines_[robot];
  RobotRun& run = runs_[robot];
  if (tl == nullptr || run.action >= static_cast<int>(tl->actions.size())) {
    finish(robot, t);
    return;
  }
  const Action& a = tl->actions[run.action];
  check_statements(robot, a, t);
  switch (a.kind) {
    case ActionKind::kTravel:
      run.phase = Phase::kTravel;
      run.since = t;
      run.velocity = {};
      run.leg_start = bodies_.position(robot);
      run.target = stand_off_.point(robot, a.to);
      run.best_remaining = std::numeric_limits<double>::infinity();
      run.progress_time = t;
      if (distance(bodies_.position(robot), run.target) <= config_.arrival_tolerance) {
        advance(robot, t);  // already there: a zero-length travel
      } else {
        set_traveling(robot, true);
      }
      break;
    case ActionKind::kPickup:
    case ActionKind::kDeposit:
    case ActionKind::kDeliver:
      start_service(robot, t);
      break;
    case ActionKind::kWait:
      start_wait(robot, t);
      break;
  }
}

void Executor::arrive(int robot, double t) {
  assert(runs_[robot].phase == Phase::kTravel);
  set_traveling(robot, false);
  advance(robot, t);
}

void Executor::advance(int robot, double t) {
  RobotRun& run = runs_[robot];
  ++run.action;
  run.phase = Phase::kIdle;
  run.since = t;
  bodies_.set_resting(robot, true);
  schedule(robot, t);
}

void Executor::finish(int robot, double t) {
  RobotRun& run = runs_[robot];
  run.phase = Phase::kDone;
  run.since = t;
  ++run.version;
  bodies_.set_resting(robot, true);
  log(robot, t, t, "finish", {}, -1);
  ++done_;
  last_finish_ = std::max(last_finish_, t);
}

void Executor::abandon(int robot, double t) {
  set_traveling(robot, false);
  RobotRun& run = runs_[robot];
  run.phase = Phase::kDone;
  run.since = t;
  run.velocity = {};
  ++run.version;
  bodies_.set_resting(robot, true);
  std::erase(waiting_, robot);
  ++done_;
  last_finish_ = std::max(last_finish_, t);
}

void Executor::set_traveling(int robot, bool traveling) {
  const auto it = std::lower_bound(travelers_.begin(), travelers_.end(), robot);
  const bool present = it != travelers_.end() && *it == robot;
  if (traveling && !present) {
    travelers_.insert(it, robot);
    bodies_.set_resting(robot, false);
    if (track_departures_) departures_.push_back(robot);
  } else if (!traveling && present) {
    travelers_.erase(it);
    bodies_.set_velocity(robot, {});
  }
}

double Executor::travel_slack() const {
  // Where a travel ends is known to the arrival tolerance only; with solid robots a blocked
  // travel may end anywhere within the service radius.
  return config_.collisions ? config_.service_radius : config_.arrival_tolerance;
}

void Executor::check_statements(int robot, const Action& a, double t) {
  RobotRun& run = runs_[robot];
  const double tol = time_tolerance();
  const std::string name = action_name(robot, run.action, a);
  if (a.t_start < run.stated_end - tol) {
    violation(robot, t, "time-order",
              "the plan starts " + name + " at t = " + format_number(a.t_start) +
                  " s, before its previous action ends at t = " + format_number(run.stated_end) +
                  " s");
  }
  if (a.t_end < a.t_start - tol) {
    violation(robot, t, "time-order",
              "the plan ends " + name + " at t = " + format_number(a.t_end) +
                  " s, before it starts at t = " + format_number(a.t_start) + " s");
  }
  run.stated_end = std::max(run.stated_end, a.t_end);
  const double stated = a.t_end - a.t_start;
  if (a.kind == ActionKind::kTravel) {
    const double d = distance(bodies_.position(robot), a.to);
    const double speed = scenario_.speed_of(robot);
    const double need = std::max(0.0, d - travel_slack()) / speed;
    if (stated < need - tol) {
      violation(robot, t, "too-fast",
                "the plan gives " + name + " " + format_number(stated) + " s for " +
                    format_number(d) + " m from where the robot is, which takes at least " +
                    format_number(d / speed) + " s at " + format_number(speed) +
                    " m/s; it travels at that speed");
    }
  } else if (a.kind != ActionKind::kWait && stated < scenario_.service_time - tol) {
    violation(robot, t, "short-service",
              "the plan gives " + name + " " + format_number(stated) +
                  " s, the service time is " + format_number(scenario_.service_time) +
                  " s; it lasts the service time");
  }
  std::vector<int> unknown;
  for (int k : a.packages) {
    if (!custody_.exists(k)) unknown.push_back(k);
  }
  if (!unknown.empty()) {
    violation(robot, t, "package-id",
              name + " names package(s) " + format_ids(unknown) +
                  ", not packages of the scenario (" + std::to_string(custody_.packages()) +
                  " packages); they are ignored",
              unknown, a.relay);
  }
  if (a.kind != ActionKind::kTravel &&
      (a.relay < -1 || a.relay >= static_cast<int>(plan_.relays.size()))) {
    violation(robot, t, "relay-id",
              name + " names relay " + std::to_string(a.relay) + ", not a relay of the plan (" +
                  std::to_string(plan_.relays.size()) + " relays)",
              a.packages, a.relay);
  }
}

std::vector<int> Executor::known_packages(const Action& a) const {
  std::vector<int> known;
  for (int k : a.packages) {
    if (custody_.exists(k)) known.push_back(k);
  }
  return known;
}

void Executor::start_wait(int robot, double t) {
  RobotRun& run = runs_[robot];
  run.phase = Phase::kWait;
  run.since = t;
  bodies_.set_resting(robot, true);
  waiting_.push_back(robot);
  schedule_wait_release(robot);
}

void Executor::schedule_wait_release(int robot) {
  const Action& a = action_of(robot);
  if (const auto ready = custody_.ready_time(known_packages(a), a.relay)) {
    schedule(robot, std::max(runs_[robot].since, *ready));
  }
}

void Executor::end_wait(int robot, double t) {
  const Action& a = action_of(robot);
  // Someone may have taken an awaited package since the release was scheduled.
  const auto ready = custody_.ready_time(known_packages(a), a.relay);
  if (!ready || *ready > t) return;
  std::erase(waiting_, robot);
  log(robot, t, runs_[robot].since, "wait", a.packages, a.relay);
  advance(robot, t);
}

void Executor::log(int robot, double t, double t_start, const std::string& kind,
                   std::vector<int> packages, int relay) {
  SimEvent e;
  e.t = t;
  e.t_start = t_start;
  e.robot = robot;
  e.kind = kind;
  e.packages = std::move(packages);
  e.relay = relay;
  if (robot >= 0) {
    e.pos = bodies_.position(robot);
    e.action = runs_[robot].action;
  }
  recorder_.add_event(std::move(e));
}

void Executor::violation(int robot, double t, const std::string& name, const std::string& message,
                         std::vector<int> packages, int relay) {
  SimEvent e;
  e.t = t;
  e.t_start = t;
  e.robot = robot;
  e.kind = "violation";
  e.packages = std::move(packages);
  e.relay = relay;
  if (robot >= 0) {
    e.pos = bodies_.position(robot);
    e.action = runs_[robot].action;
  }
  e.violation = name;
  e.message = message;
  recorder_.add_event(std::move(e));
  ++violations_;
  ++violation_kinds_[name];
}

void Executor::report_deadlock(double t) {
  std::string detail;
  for (int w : waiting_) {
    const Action& a = action_of(w);
    std::vector<int> missing;
    for (int k : known_packages(a)) {
      if (!custody_.available_at(k, a.relay, t)) missing.push_back(k);
    }
    detail += "; robot " + std::to_string(w) + " waits at " + place_name(a.relay) +
              " for package(s) " + format_ids(missing);
  }
  violation(-1, t, "deadlock",
            "no robot can make progress: " + std::to_string(waiting_.size()) +
                " robot(s) wait for packages that no one will bring" + detail);
}

void Executor::report_time_limit(double t, double limit) {
  const int unfinished = static_cast<int>(runs_.size()) - done_;
  violation(-1, t, "time-limit",
            "simulated time passed the limit of " + format_number(limit) + " s with " +
                std::to_string(unfinished) + " robot(s) unfinished");
}

void Executor::report_missed_ends(double t) {
  for (int r = 0; r < scenario_.fleet_size(); ++r) {
    const std::optional<Vec2> end = scenario_.end_of(r);
    if (!end) continue;
    const Vec2 at = bodies_.position(r);
    // Where a travel ends is known to its slack only (a blocked solid robot: the service radius).
    if (const double d = distance(at, *end); d > travel_slack() + config_.arrival_tolerance) {
      violation(r, t, "missed-end",
                "robot " + std::to_string(r) + " ends at (" + format_number(at.x) + ", " +
                    format_number(at.y) + "), " + format_number(d) + " m from its end (" +
                    format_number(end->x) + ", " + format_number(end->y) + ")");
    }
  }
}

void Executor::report_undelivered(double t) {
  // A package the plan itself leaves unserved is expected at the depot (summary: undelivered).
  std::vector<bool> unserved(static_cast<std::size_t>(custody_.packages()), false);
  for (int k : plan_.unserved) {
    if (k >= 0 && k < custody_.packages()) unserved[k] = true;
  }
  for (int k = 0; k < custody_.packages(); ++k) {
    const PackageState& s = custody_.state(k);
    if (s.holder == Holder::kDelivered) continue;
    if (unserved[k] && s.holder == Holder::kDepot) continue;
    const int robot = s.holder == Holder::kRobot ? s.index : -1;
    const int relay = s.holder == Holder::kRelay ? s.index : -1;
    violation(robot, t, "undelivered",
              "package " + std::to_string(k) + " was not delivered: it is " + custody_.describe(k),
              {k}, relay);
  }
}

}  // namespace relayfleet::sim
