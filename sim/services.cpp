// The executor's services (docs/simulator.md, "Enforced, never assumed"): where a pickup,
// deposit or delivery must happen, what it transfers, and the checks at its end. A pickup with
// no relay takes packages from their origins (the depot without origins), each package checked
// at its own origin as a delivery is at its own goal; loads are held against each robot's
// capacity by size; with fixed transfer points a handoff elsewhere is reported.

#include <algorithm>

#include "planner/check/validator.hpp"
#include "planner/geometry/polygon.hpp"
#include "sim/executor.hpp"
#include "sim/text.hpp"

namespace relayfleet::sim {

std::string Executor::place_name(int relay) const {
  if (relay >= 0) return "relay " + std::to_string(relay);
  return scenario_.origins.empty() ? "the depot" : "its origin";
}

std::optional<Vec2> Executor::place_of(int relay) const {
  if (relay < 0) return scenario_.depot;
  if (relay >= static_cast<int>(plan_.relays.size())) return std::nullopt;
  return plan_.relays[relay];
}

double Executor::service_tolerance() const {
  return config_.collisions ? config_.service_radius : config_.service_tolerance;
}

std::vector<bool> Executor::find_off_transfer_relays() const {
  std::vector<bool> off(plan_.relays.size(), false);
  const auto& points = scenario_.transfer_points;
  if (points.empty()) return off;
  // The validator's tolerance, relative to the workspace's size as there.
  const auto box = geometry::bounding_box(scenario_.workspace);
  const double tol = check::ValidationOptions{}.position_tolerance *
                     std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  for (std::size_t r = 0; r < plan_.relays.size(); ++r) {
    off[r] = std::none_of(points.begin(), points.end(),
                          [&](Vec2 h) { return distance(h, plan_.relays[r]) <= tol; });
  }
  return off;
}

void Executor::start_service(int robot, double t) {
  RobotRun& run = runs_[robot];
  const Action& a = action_of(robot);
  run.phase = Phase::kService;
  run.since = t;
  run.until = t + scenario_.service_time;
  run.service_ok = true;
  bodies_.set_resting(robot, true);
  // A delivery's place is each package's own goal, a pickup's with origins each package's own
  // origin: checked per package when it ends.
  const bool per_package =
      a.kind == ActionKind::kDeliver ||
      (a.kind == ActionKind::kPickup && a.relay < 0 && !scenario_.origins.empty());
  if (!per_package) {
    const Vec2 at = bodies_.position(robot);
    const std::optional<Vec2> place = place_of(a.relay);
    if (!place) {
      run.service_ok = false;  // an unknown relay id, reported as such when the action began
    } else if (const double d = distance(at, *place); d > service_tolerance()) {
      violation(robot, t, "off-location",
                "robot " + std::to_string(robot) + " starts a " + to_string(a.kind) + " " +
                    format_number(d) + " m from " + place_name(a.relay) + " (tolerance " +
                    format_number(service_tolerance()) + " m); nothing is transferred",
                a.packages, a.relay);
      run.service_ok = false;
    }
  }
  if (a.relay >= 0 && a.relay < static_cast<int>(off_transfer_.size()) && off_transfer_[a.relay] &&
      a.kind != ActionKind::kDeliver) {
    violation(robot, t, "off-transfer-point",
              "robot " + std::to_string(robot) + " starts a " + to_string(a.kind) + " at relay " +
                  std::to_string(a.relay) + " " + point_text(plan_.relays[a.relay]) +
                  ", which is none of the scenario's transfer points",
              a.packages, a.relay);
  }
  schedule(robot, run.until);
}

void Executor::end_service(int robot) {
  RobotRun& run = runs_[robot];
  const Action& a = action_of(robot);
  // A pickup at a relay whose package is not there yet at its end waits up to one step past its
  // start for it (the tolerance do_pickup allows: float rounding of arrival times, and with zero
  // service times a deposit that ends at the very moment the pickup would): a planned
  // back-to-back hand-over is not a miss.
  if (a.kind == ActionKind::kPickup && a.relay >= 0 && run.service_ok &&
      run.until < run.since + config_.dt) {
    const bool absent = std::any_of(a.packages.begin(), a.packages.end(), [&](int k) {
      return custody_.exists(k) && !custody_.available_at(k, a.relay, run.since + config_.dt);
    });
    if (absent) {
      run.until = run.since + config_.dt;
      schedule(robot, run.until);
      return;
    }
  }
  std::vector<int> moved;
  if (run.service_ok) {
    if (a.kind == ActionKind::kPickup) do_pickup(robot, a, &moved);
    if (a.kind == ActionKind::kDeposit) do_deposit(robot, a, &moved);
    if (a.kind == ActionKind::kDeliver) do_deliver(robot, a, &moved);
  }
  log(robot, run.until, run.since, to_string(a.kind), std::move(moved), a.relay);
  const double t = run.until;
  if (a.kind == ActionKind::kDeposit) {
    for (int w : waiting_) {
      if (action_of(w).relay == a.relay) schedule_wait_release(w);
    }
  }
  advance(robot, t);
}

void Executor::do_pickup(int robot, const Action& a, std::vector<int>* moved) {
  const RobotRun& run = runs_[robot];
  const bool from_origins = a.relay < 0 && !scenario_.origins.empty();
  std::vector<int> left;
  for (int k : a.packages) {
    if (!custody_.exists(k)) continue;  // an unknown package id, reported when the action began
    // The package must have been there when the pickup started, within one step (the
    // simulator's time resolution: float rounding moves arrivals by microseconds, which must
    // not turn a planned back-to-back hand-over into a miss), and still be there now.
    if (!custody_.available_at(k, a.relay, run.since + config_.dt)) {
      violation(robot, run.until, "absent-package",
                "package " + std::to_string(k) + " is not available at " + place_name(a.relay) +
                    " for the pickup started at t = " + format_number(run.since) + " s: it is " +
                    custody_.describe(k),
                {k}, a.relay);
      continue;
    }
    if (from_origins) {
      const Vec2 origin = scenario_.origin_of(k);
      if (const double d = distance(bodies_.position(robot), origin); d > service_tolerance()) {
        violation(robot, run.until, "wrong-origin",
                  "robot " + std::to_string(robot) + " picks up package " + std::to_string(k) +
                      " " + format_number(d) + " m from its origin " + point_text(origin) +
                      "; it stays there",
                  {k});
        continue;
      }
    }
    if (custody_.weight(robot) + scenario_.size_of(k) > scenario_.capacity_of(robot)) {
      left.push_back(k);
    } else {
      custody_.take(k, robot);
      recorder_.note_load_change(run.until, robot, +1);
      moved->push_back(k);
    }
  }
  if (left.empty()) return;
  const std::string capacity = std::to_string(scenario_.capacity_of(robot));
  if (scenario_.sizes.empty()) {
    violation(robot, run.until, "over-capacity",
              "robot " + std::to_string(robot) + " is full (capacity " + capacity +
                  "): package(s) " + format_ids(left) + " stay at " + place_name(a.relay),
              left, a.relay);
    return;
  }
  std::string sizes;
  for (int k : left) sizes += (sizes.empty() ? "" : ", ") + std::to_string(scenario_.size_of(k));
  violation(robot, run.until, "over-capacity",
            "robot " + std::to_string(robot) + " carries " +
                std::to_string(custody_.weight(robot)) + " of its capacity " + capacity +
                ": package(s) " + format_ids(left) + " (size " + sizes + ") stay at " +
                place_name(a.relay),
            left, a.relay);
}

void Executor::do_deposit(int robot, const Action& a, std::vector<int>* moved) {
  const RobotRun& run = runs_[robot];
  for (int k : a.packages) {
    if (!custody_.exists(k)) continue;  // an unknown package id, reported when the action began
    if (!custody_.carried_by(k, robot)) {
      violation(robot, run.until, "not-carried",
                "robot " + std::to_string(robot) + " deposits package " + std::to_string(k) +
                    ", which it does not carry: it is " + custody_.describe(k),
                {k}, a.relay);
      continue;
    }
    custody_.put(k, a.relay, run.until);
    recorder_.note_load_change(run.until, robot, -1);
    moved->push_back(k);
  }
}

void Executor::do_deliver(int robot, const Action& a, std::vector<int>* moved) {
  const RobotRun& run = runs_[robot];
  const Vec2 at = bodies_.position(robot);
  for (int k : a.packages) {
    if (!custody_.exists(k)) continue;  // an unknown package id, reported when the action began
    if (custody_.state(k).holder == Holder::kDelivered) {
      violation(robot, run.until, "delivered-twice",
                "robot " + std::to_string(robot) + " delivers package " + std::to_string(k) +
                    ", which has been delivered already",
                {k});
      continue;
    }
    if (!custody_.carried_by(k, robot)) {
      violation(robot, run.until, "not-carried",
                "robot " + std::to_string(robot) + " delivers package " + std::to_string(k) +
                    ", which it does not carry: it is " + custody_.describe(k),
                {k});
      continue;
    }
    const Vec2 goal = scenario_.goals[k];
    if (const double d = distance(at, goal); d > service_tolerance()) {
      violation(robot, run.until, "wrong-goal",
                "robot " + std::to_string(robot) + " delivers package " + std::to_string(k) + " " +
                    format_number(d) + " m from its goal (" + format_number(goal.x) + ", " +
                    format_number(goal.y) + "); it stays on the robot",
                {k});
      continue;
    }
    custody_.deliver(k);
    recorder_.note_load_change(run.until, robot, -1);
    moved->push_back(k);
    ++delivered_;
    makespan_ = std::max(makespan_, run.until);
    check_deadline(robot, k, run.until);
  }
}

void Executor::check_deadline(int robot, int package, double t) {
  // One step is the simulator's time resolution: rounding of Box2D positions shifts landing
  // times by microseconds, which must not make a plan that meets the deadline exactly late.
  if (t <= scenario_.deadline + config_.dt) return;
  ++late_;
  violation(robot, t, "late",
            "robot " + std::to_string(robot) + " delivers package " + std::to_string(package) +
                " at t = " + format_number(t) + " s, " + format_number(t - scenario_.deadline) +
                " s after the deadline of " + format_number(scenario_.deadline) + " s",
            {package});
}

}  // namespace relayfleet::sim
