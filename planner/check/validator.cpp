#include "planner/check/validator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "planner/geometry/paths.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::check {
namespace {

// One change of custody of a package, for the global chain check.
struct Custody {
  enum Kind { kDepotPickup = 0, kDeposit = 1, kRelayPickup = 2, kDeliver = 3 };
  Kind kind;
  double t_start;
  double t_end;
  int robot;
  int action;
  int relay;
};

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

std::string point(Vec2 p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

class Validator {
 public:
  Validator(const Scenario& s, const Plan& p, const ValidationOptions& o)
      : s_(s), p_(p), o_(o), custody_(s.goals.size()), metric_(paths::metric_of(s)) {
    workspace_ = geometry::counter_clockwise(s.workspace);
    const auto box = geometry::bounding_box(workspace_);
    scale_ = std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  }

  std::vector<Violation> run() {
    if (!check_timeline_set()) return std::move(out_);
    for (const Timeline& tl : p_.timelines) check_robot(tl);
    mark_unserved();
    for (int k = 0; k < s_.packages(); ++k) check_package(k);
    check_unserved();
    check_limits();
    check_predictions();
    return std::move(out_);
  }

 private:
  void add(std::string kind, int robot, int action, int package, std::string message) {
    out_.push_back({std::move(kind), robot, action, package, std::move(message)});
  }

  bool near(Vec2 a, Vec2 b) const { return distance(a, b) <= o_.position_tolerance * scale_; }

  bool check_timeline_set() {
    if (static_cast<int>(p_.timelines.size()) != s_.fleet_size()) {
      add("timelines", -1, -1, -1,
          "plan has " + std::to_string(p_.timelines.size()) + " timelines for " +
              std::to_string(s_.fleet_size()) + " robots");
      return false;
    }
    for (int m = 0; m < s_.fleet_size(); ++m) {
      if (p_.timelines[m].robot != m) {
        add("timelines", m, -1, -1,
            "timeline " + std::to_string(m) + " is labelled robot " +
                std::to_string(p_.timelines[m].robot));
        return false;
      }
    }
    return true;
  }

  void check_robot(const Timeline& tl) {
    const int r = tl.robot;
    Vec2 at = s_.robots[r];
    double now = 0.0;
    std::set<int> carried;
    for (int i = 0; i < static_cast<int>(tl.actions.size()); ++i) {
      const Action& a = tl.actions[i];
      check_timing(r, i, a, now, at);
      now = std::max(now, a.t_end);
      if (!geometry::polygon_contains(workspace_, a.to, o_.position_tolerance * scale_)) {
        add("outside-workspace", r, i, -1, "action goes to " + point(a.to) + " outside the workspace");
      }
      if (a.kind == ActionKind::kTravel) {
        check_clear(r, i, at, a.to);
        at = a.to;
        continue;
      }
      if (!near(a.to, at)) {
        add("off-position", r, i, -1,
            std::string(to_string(a.kind)) + " at " + point(a.to) + " but the robot is at " +
                point(at));
      }
      check_place(r, i, a, at);
      for (int k : a.packages) {
        if (k < 0 || k >= s_.packages()) {
          add("package-id", r, i, k, "no package " + std::to_string(k));
          continue;
        }
        apply_package(r, i, a, k, at, &carried);
      }
      check_load(r, i, carried);
    }
    check_end(r, at);
  }

  // The load is the sum of the carried packages' sizes (their count without sizes).
  void check_load(int r, int i, const std::set<int>& carried) {
    int load = 0;
    for (int k : carried) load += s_.size_of(k);
    const int capacity = s_.capacity_of(r);
    if (load <= capacity) return;
    if (s_.sizes.empty()) {
      add("over-capacity", r, i, -1,
          "carries " + std::to_string(carried.size()) + " packages, capacity is " +
              std::to_string(capacity));
      return;
    }
    std::string ids, sizes;
    for (int k : carried) {
      ids += (ids.empty() ? "" : ", ") + std::to_string(k);
      sizes += (sizes.empty() ? "" : " + ") + std::to_string(s_.size_of(k));
    }
    add("over-capacity", r, i, -1,
        "carries a load of " + sizes + " = " + std::to_string(load) + " (package(s) " + ids +
            "), capacity is " + std::to_string(capacity));
  }

  // A robot with an end finishes there (docs/formats.md, "ends").
  void check_end(int r, Vec2 at) {
    const std::optional<Vec2> end = s_.end_of(r);
    if (!end || near(at, *end)) return;
    add("missed-end", r, -1, -1,
        "robot " + std::to_string(r) + " finishes at " + point(at) + ", its end is " +
            point(*end));
  }

  void check_timing(int r, int i, const Action& a, double now, Vec2 at) {
    const double tol = o_.time_tolerance;
    if (!(a.t_start >= now - tol)) {
      add("time-order", r, i, -1,
          "starts at " + fmt(a.t_start) + " s before the previous action ends at " + fmt(now) + " s");
    }
    if (!(a.t_end >= a.t_start)) {
      add("time-order", r, i, -1, "ends at " + fmt(a.t_end) + " s before it starts");
    }
    const double duration = a.t_end - a.t_start;
    if (a.kind == ActionKind::kTravel) {
      const double speed = s_.speed_of(r);
      const double need = distance(at, a.to) / speed;
      if (duration < need - tol) {
        add("too-fast", r, i, -1,
            "travel of " + fmt(distance(at, a.to)) + " m in " + fmt(duration) +
                " s exceeds the speed " + fmt(speed) + " m/s");
      }
    } else if (a.kind != ActionKind::kWait && duration < s_.service_time - tol) {
      add("short-service", r, i, -1,
          std::string(to_string(a.kind)) + " lasts " + fmt(duration) + " s, service time is " +
              fmt(s_.service_time) + " s");
    }
  }

  // A travel keeps the robot's disc off every obstacle: the segment passes through no obstacle
  // grown by the robot radius (docs/design.md §12).
  void check_clear(int r, int i, Vec2 from, Vec2 to) {
    if (metric_ == nullptr) return;
    const auto c = metric_->space().crossing(from, to);
    if (!c) return;
    const std::string what = c->obstacle == geometry::kOutside
                                 ? std::string("the outside of the workspace")
                                 : "obstacle " + std::to_string(c->obstacle);
    add("obstacle", r, i, -1,
        "travel from " + point(from) + " to " + point(to) + " passes through " + what +
            " (grown by the robot radius " + fmt(s_.robot_radius) + " m) at " + point(c->point));
  }

  // Depot pickups happen at the depot, relay actions at their relay.
  void check_place(int r, int i, const Action& a, Vec2 at) {
    if (a.relay >= 0) {
      if (a.relay >= static_cast<int>(p_.relays.size())) {
        add("relay-id", r, i, -1, "no relay " + std::to_string(a.relay));
      } else if (!near(at, p_.relays[a.relay])) {
        add("off-position", r, i, -1,
            "relay " + std::to_string(a.relay) + " is at " + point(p_.relays[a.relay]) +
                " but the robot is at " + point(at));
      }
      if (a.kind == ActionKind::kDeliver) {
        add("relay-id", r, i, -1, "a delivery names relay " + std::to_string(a.relay));
      } else if (a.kind != ActionKind::kWait) {
        check_transfer_point(r, i, a);
      }
    } else if (a.kind == ActionKind::kPickup && s_.origins.empty() && !near(at, s_.depot)) {
      add("off-position", r, i, -1, "depot pickup at " + point(at) + " away from the depot " +
                                        point(s_.depot));
    } else if (a.kind == ActionKind::kDeposit) {
      add("relay-id", r, i, -1, "a deposit must name its relay");
    }
  }

  // With fixed transfer points, every handoff (deposit, relay pickup) happens at one of them.
  void check_transfer_point(int r, int i, const Action& a) {
    if (s_.transfer_points.empty() || a.relay >= static_cast<int>(p_.relays.size())) return;
    const Vec2 relay = p_.relays[a.relay];
    const auto& points = s_.transfer_points;
    if (std::any_of(points.begin(), points.end(), [&](Vec2 h) { return near(relay, h); })) return;
    const auto closest = std::min_element(points.begin(), points.end(), [&](Vec2 x, Vec2 y) {
      return distance(x, relay) < distance(y, relay);
    });
    add("off-transfer-point", r, i, a.packages.empty() ? -1 : a.packages.front(),
        std::string(to_string(a.kind)) + " at relay " + std::to_string(a.relay) + " " +
            point(relay) + ", which is no transfer point (the closest is " + point(*closest) +
            ", " + fmt(distance(*closest, relay)) + " m away)");
  }

  void apply_package(int r, int i, const Action& a, int k, Vec2 at, std::set<int>* carried) {
    const Custody::Kind kind = [&] {
      switch (a.kind) {
        case ActionKind::kPickup:
          return a.relay >= 0 ? Custody::kRelayPickup : Custody::kDepotPickup;
        case ActionKind::kDeposit: return Custody::kDeposit;
        default: return Custody::kDeliver;
      }
    }();
    if (a.kind == ActionKind::kWait) return;  // waiting moves nothing
    if (kind == Custody::kDepotPickup && !s_.origins.empty() && !near(at, s_.origin_of(k))) {
      add("wrong-origin", r, i, k,
          "picks up package " + std::to_string(k) + " at " + point(at) + ", its origin is " +
              point(s_.origin_of(k)));
    }
    if (kind == Custody::kDepotPickup || kind == Custody::kRelayPickup) {
      if (!carried->insert(k).second) {
        add("pickup-carried", r, i, k, "picks up package " + std::to_string(k) + " it already carries");
      }
    } else {
      if (carried->erase(k) == 0) {
        add("not-carried", r, i, k,
            std::string(to_string(a.kind)) + "s package " + std::to_string(k) +
                " which it does not carry");
      }
      if (kind == Custody::kDeliver && !near(at, s_.goals[k])) {
        add("wrong-goal", r, i, k,
            "delivers package " + std::to_string(k) + " at " + point(at) + ", its goal is " +
                point(s_.goals[k]));
      }
    }
    custody_[k].push_back({kind, a.t_start, a.t_end, r, i, a.relay});
  }

  void mark_unserved() {
    unserved_.assign(s_.goals.size(), false);
    for (int k : p_.unserved) {
      if (k >= 0 && k < s_.packages()) unserved_[k] = true;
    }
  }

  // An infeasible plan lists the packages it does not serve: they stay at the depot untouched.
  void check_unserved() {
    std::set<int> seen;
    for (int k : p_.unserved) {
      if (k < 0 || k >= s_.packages() || !seen.insert(k).second) {
        add("unserved", -1, -1, k, "the plan lists package " + std::to_string(k) +
                                       " as unserved, but it is not a package of the scenario or is listed twice");
      } else if (!custody_[k].empty()) {
        add("unserved", -1, -1, k, "package " + std::to_string(k) + " is listed as unserved but the plan moves it");
      }
    }
  }

  // Where packages wait from time 0, for messages: "the depot" or "its origin".
  std::string home() const { return s_.origins.empty() ? "the depot" : "its origin"; }

  // The package's custody chain, in time order: origin -> robot -> (relay -> robot)* -> goal.
  void check_package(int k) {
    if (unserved_[k] && custody_[k].empty()) return;  // not served, by the plan's own account
    auto events = custody_[k];
    std::stable_sort(events.begin(), events.end(), [](const Custody& x, const Custody& y) {
      if (x.t_start != y.t_start) return x.t_start < y.t_start;
      return x.kind < y.kind;
    });
    const std::string name = "package " + std::to_string(k);
    enum class Where { kDepot, kRobot, kRelay, kGoal } where = Where::kDepot;
    int holder = -1;            // robot or relay holding it
    double available = 0.0;     // s, when a deposit makes it available
    for (const Custody& e : events) {
      switch (e.kind) {
        case Custody::kDepotPickup:
          if (where != Where::kDepot) {
            add("depot-twice", e.robot, e.action, k,
                name + " leaves " + home() + " more than once");
          }
          where = Where::kRobot;
          holder = e.robot;
          break;
        case Custody::kDeposit:
        case Custody::kDeliver:
          if (where != Where::kRobot || holder != e.robot) {
            add("custody", e.robot, e.action, k,
                name + " is handed on by robot " + std::to_string(e.robot) +
                    " which does not hold it then");
          }
          if (e.kind == Custody::kDeliver) {
            if (where == Where::kGoal) add("delivered-twice", e.robot, e.action, k, name + " is delivered twice");
            where = Where::kGoal;
          } else {
            where = Where::kRelay;
            holder = e.relay;
            available = e.t_end;
          }
          break;
        case Custody::kRelayPickup:
          if (where != Where::kRelay || holder != e.relay) {
            const auto later = std::find_if(events.begin(), events.end(), [&](const Custody& d) {
              return d.kind == Custody::kDeposit && d.relay == e.relay && d.t_start > e.t_start;
            });
            if (later != events.end()) {
              add("not-yet-available", e.robot, e.action, k,
                  name + " is picked up at relay " + std::to_string(e.relay) + " at " +
                      fmt(e.t_start) + " s, before it is deposited there at " +
                      fmt(later->t_start) + " s");
            } else {
              add("not-at-relay", e.robot, e.action, k,
                  name + " is picked up at relay " + std::to_string(e.relay) +
                      " where it has not been deposited");
            }
          } else if (e.t_start < available - o_.time_tolerance) {
            add("not-yet-available", e.robot, e.action, k,
                name + " is picked up at " + fmt(e.t_start) + " s, available only from " +
                    fmt(available) + " s");
          }
          where = Where::kRobot;
          holder = e.robot;
          break;
      }
    }
    if (events.empty() || events.front().kind != Custody::kDepotPickup) {
      add("never-picked", -1, -1, k, name + " never leaves " + home());
    }
    if (where != Where::kGoal) add("undelivered", -1, -1, k, name + " is not delivered");
  }

  // Zones, ranges and the deadline (docs/design.md §9): each breach is a violation of the same
  // kind ("zone", "range", "late"). The time tolerance serves for metres and seconds alike.
  void check_limits() {
    for (limits::LimitBreach& b : limits::find_limit_breaches(s_, p_, o_.time_tolerance)) {
      add(std::move(b.kind), b.robot, b.action, b.package, std::move(b.message));
    }
  }

  void check_predictions() {
    const Predictions want = schedule::predict(s_, p_.timelines);
    const Predictions& got = p_.predicted;
    auto close = [&](double a, double b) {
      return std::abs(a - b) <= o_.distance_tolerance * std::max({1.0, std::abs(a), std::abs(b)});
    };
    auto mismatch = [&](const std::string& what, double predicted, double actual) {
      add("prediction", -1, -1, -1,
          "predicted " + what + " " + fmt(predicted) + " but the actions give " + fmt(actual));
    };
    if (!close(got.fleet_distance, want.fleet_distance)) {
      mismatch("fleet_distance", got.fleet_distance, want.fleet_distance);
    }
    if (!close(got.makespan, want.makespan)) mismatch("makespan", got.makespan, want.makespan);
    if (!close(got.packages_per_km, want.packages_per_km)) {
      mismatch("packages_per_km", got.packages_per_km, want.packages_per_km);
    }
    if (got.handoffs != want.handoffs) mismatch("handoffs", got.handoffs, want.handoffs);
    if (got.robot_distance.size() != want.robot_distance.size()) {
      add("prediction", -1, -1, -1, "robot_distance has " + std::to_string(got.robot_distance.size()) +
                                        " entries for " + std::to_string(want.robot_distance.size()) +
                                        " robots");
      return;
    }
    for (std::size_t m = 0; m < want.robot_distance.size(); ++m) {
      if (!close(got.robot_distance[m], want.robot_distance[m])) {
        mismatch("robot_distance[" + std::to_string(m) + "]", got.robot_distance[m],
                 want.robot_distance[m]);
      }
    }
  }

  const Scenario& s_;
  const Plan& p_;
  const ValidationOptions& o_;
  std::vector<Vec2> workspace_;
  double scale_ = 1.0;
  std::vector<std::vector<Custody>> custody_;  // per package
  const paths::Metric* metric_;                // the scenario's obstacles, nullptr: none
  std::vector<bool> unserved_;                 // per package: listed in plan.unserved
  std::vector<Violation> out_;
};

}  // namespace

std::vector<Violation> validate_plan(const Scenario& scenario, const Plan& plan,
                                     const ValidationOptions& options) {
  return Validator(scenario, plan, options).run();
}

}  // namespace relayfleet::check
