#include "planner/limits/breaches.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "planner/limits/zones.hpp"

namespace relayfleet::limits {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string point(Vec2 p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

std::string ids(const std::set<int>& packages) {
  std::string out;
  for (int k : packages) out += (out.empty() ? "" : ", ") + std::to_string(k);
  return out;
}

// "carrying package(s) 1, 4" or "with nothing on board", for messages.
std::string load_text(const std::set<int>& carried) {
  return carried.empty() ? "with nothing on board" : "carrying package(s) " + ids(carried);
}

// What action `a` does, for messages: "travels to (x, y) carrying package(s) 2",
// "deliver of package(s) 3 at (x, y)".
std::string what(const Action& a, const std::set<int>& carried) {
  if (a.kind == ActionKind::kTravel) return "travels to " + point(a.to) + " " + load_text(carried);
  const std::set<int> moved(a.packages.begin(), a.packages.end());
  return std::string(to_string(a.kind)) + (moved.empty() ? "" : " of package(s) " + ids(moved)) +
         " at " + point(a.to);
}

void update_load(const Action& a, std::set<int>* carried) {
  if (a.kind == ActionKind::kPickup) carried->insert(a.packages.begin(), a.packages.end());
  if (a.kind == ActionKind::kDeposit || a.kind == ActionKind::kDeliver) {
    for (int k : a.packages) carried->erase(k);
  }
}

// The breaches of one robot's timeline, in action order, the range breach last.
void add_timeline_breaches(const Scenario& s, const Timeline& t, double tolerance,
                           std::vector<LimitBreach>* out) {
  const int r = t.robot;
  const int zone = s.zone_of_robot(r);
  const double zone_tol = std::max(tolerance, zone_tolerance(s));
  const double range = s.range_of(r);
  const double range_tol = tolerance * std::max(1.0, range);
  const std::string who = "robot " + std::to_string(r);
  Vec2 at = s.robots[r];
  double travelled = 0.0;
  int runs_out = -1;          // the travel during which the planned distance passes the range
  std::set<int> carried;      // packages on board during the current action
  std::set<int> carried_out;  // ... during that travel
  for (std::size_t i = 0; i < t.actions.size(); ++i) {
    const Action& a = t.actions[i];
    const int index = static_cast<int>(i);
    const std::string where = who + ", action " + std::to_string(index) + ": ";
    if (zone >= 0) {
      // A zone is convex: a straight leg from inside stays in it exactly when its end does.
      const double outside = zone_excess(s.zones[zone], a.to);
      if (outside > zone_tol) {
        const int package =
            a.kind == ActionKind::kTravel
                ? (carried.empty() ? -1 : *carried.begin())
                : (a.packages.empty() ? -1
                                      : *std::min_element(a.packages.begin(), a.packages.end()));
        out->push_back({"zone", r, index, package, outside,
                        where + what(a, carried) + ", " + num(outside) + " m outside its zone " +
                            std::to_string(zone)});
      }
    }
    if (a.kind == ActionKind::kTravel) {
      travelled += distance(at, a.to);
      at = a.to;
      if (runs_out < 0 && travelled > range + range_tol) {
        runs_out = index;
        carried_out = carried;
      }
    }
    if (a.kind == ActionKind::kDeliver && a.t_end > s.deadline + tolerance) {
      for (int k : a.packages) {
        out->push_back({"late", r, index, k, a.t_end - s.deadline,
                        where + "package " + std::to_string(k) + " delivered at " + num(a.t_end) +
                            " s, " + num(a.t_end - s.deadline) + " s after the deadline of " +
                            num(s.deadline) + " s"});
      }
    }
    update_load(a, &carried);
  }
  if (runs_out >= 0) {
    const Action& a = t.actions[runs_out];
    out->push_back({"range", r, runs_out, carried_out.empty() ? -1 : *carried_out.begin(),
                    travelled - range,
                    who + " is planned to travel " + num(travelled) + " m, " +
                        num(travelled - range) + " m beyond its range of " + num(range) +
                        " m; it runs out in action " + std::to_string(runs_out) + " (travel to " +
                        point(a.to) + ", " + load_text(carried_out) + ")"});
  }
}

}  // namespace

std::vector<LimitBreach> find_limit_breaches(const Scenario& s, const Plan& plan,
                                             double tolerance) {
  std::vector<LimitBreach> out;
  if (!s.has_limits()) return out;
  for (const Timeline& t : plan.timelines) {
    if (t.robot < 0 || t.robot >= s.fleet_size()) continue;  // the validator reports unknown robots
    add_timeline_breaches(s, t, tolerance, &out);
  }
  return out;
}

std::string breach_summary(const std::vector<LimitBreach>& breaches) {
  if (breaches.empty()) return "";
  std::string text = breaches.front().message;
  if (breaches.size() > 1)
    text += " (and " + std::to_string(breaches.size() - 1) + " more limit breaches)";
  return text;
}

ReasonKind breach_reason_kind(const std::vector<LimitBreach>& breaches) {
  if (breaches.empty()) return ReasonKind::kNone;
  const std::string& kind = breaches.front().kind;
  return kind == "zone"    ? ReasonKind::kZone
         : kind == "range" ? ReasonKind::kRange
                           : ReasonKind::kDeadline;
}

bool report_breaches(const Scenario& s, Plan* plan) {
  if (!s.has_limits()) return false;
  const auto breaches = find_limit_breaches(s, *plan);
  if (breaches.empty()) return false;
  if (plan->status == PlanStatus::kOk) plan->status = PlanStatus::kInfeasible;
  if (plan->reason.empty()) {
    plan->reason = breach_summary(breaches);
    plan->reason_kind = breach_reason_kind(breaches);
  }
  return true;
}

}  // namespace relayfleet::limits
