#include "planner/limits/breaches.hpp"

#include <cmath>
#include <cstdio>

#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::limits {
namespace {

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// How far p lies outside the convex counter-clockwise polygon (0 inside), m.
double distance_outside(const std::vector<Vec2>& poly, Vec2 p) {
  double worst = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double len = dist(a, b);
    if (len <= 0.0) continue;
    const double out = -((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
    worst = std::max(worst, out);
  }
  return worst;
}

}  // namespace

std::vector<LimitBreach> find_limit_breaches(const Scenario& s, const Plan& plan, double tolerance) {
  std::vector<LimitBreach> out;
  for (const Timeline& t : plan.timelines) {
    const int r = t.robot;
    if (r < 0 || r >= s.fleet_size()) continue;  // the validator reports unknown robots
    const int zone = s.zone_of_robot(r);
    const double zone_tol = std::max(tolerance, zone_tolerance(s));
    const std::string who = "robot " + std::to_string(r);
    Vec2 at = s.robots[r];
    double travelled = 0.0;
    for (std::size_t i = 0; i < t.actions.size(); ++i) {
      const Action& a = t.actions[i];
      const int index = static_cast<int>(i);
      if (zone >= 0) {
        // A zone is convex: a straight leg stays in it exactly when its end does.
        const double outside = distance_outside(s.zones[zone].polygon, a.to);
        if (outside > zone_tol) {
          const std::string what = a.kind == ActionKind::kTravel ? "travels to" : std::string(to_string(a.kind)) + " at";
          out.push_back({"zone", r, index, a.packages.empty() ? -1 : a.packages.front(), outside,
                         who + ", action " + std::to_string(index) + ": " + what + " (" + num(a.to.x) +
                             ", " + num(a.to.y) + "), " + num(outside) + " m outside its zone " +
                             std::to_string(zone)});
        }
      }
      if (a.kind == ActionKind::kTravel) {
        travelled += dist(at, a.to);
        at = a.to;
      }
      if (a.kind == ActionKind::kDeliver && a.t_end > s.deadline + tolerance) {
        for (int k : a.packages) {
          out.push_back({"late", r, index, k, a.t_end - s.deadline,
                         who + ", action " + std::to_string(index) + ": package " + std::to_string(k) +
                             " delivered at " + num(a.t_end) + " s, " + num(a.t_end - s.deadline) +
                             " s after the deadline of " + num(s.deadline) + " s"});
        }
      }
    }
    const double range = s.range_of(r);
    if (travelled > range + tolerance * std::max(1.0, range)) {
      out.push_back({"range", r, -1, -1, travelled - range,
                     who + " is planned to travel " + num(travelled) + " m, " + num(travelled - range) +
                         " m beyond its range of " + num(range) + " m"});
    }
  }
  return out;
}

std::string breach_summary(const std::vector<LimitBreach>& breaches) {
  if (breaches.empty()) return "";
  std::string text = breaches.front().message;
  if (breaches.size() > 1) text += " (and " + std::to_string(breaches.size() - 1) + " more limit breaches)";
  return text;
}

bool report_breaches(const Scenario& s, Plan* plan) {
  if (!s.has_limits()) return false;
  const auto breaches = find_limit_breaches(s, *plan);
  if (breaches.empty()) return false;
  if (plan->status == PlanStatus::kOk) plan->status = PlanStatus::kInfeasible;
  if (plan->reason.empty()) plan->reason = breach_summary(breaches);
  return true;
}

}  // namespace relayfleet::limits
