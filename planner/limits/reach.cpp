#include "planner/limits/reach.hpp"

#include <algorithm>
#include <cstdio>

#include "planner/geometry/vec2.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::limits {
namespace {

// Robot m carrying package k alone: from its start to the depot, pickup, to the goal, delivery.
struct DirectTrip {
  double one_way = 0.0;    // m, |p_m - S| + |S - g_k|
  double back = 0.0;       // m, the drive back |g_k - S| when the robot must return, else 0
  double delivered = 0.0;  // s, the end of the delivery
};

DirectTrip direct_trip(const Scenario& s, int robot, int package, bool ret) {
  const double haul = distance(s.depot, s.goals[package]);
  DirectTrip t;
  t.one_way = distance(s.robots[robot], s.depot) + haul;
  t.back = ret ? haul : 0.0;
  t.delivered = t.one_way / s.speed + 2.0 * s.service_time;
  return t;
}

// Why no robot can deliver package k alone, from what the search found: the handoff reasons
// (no zone, no range one way), then the drive back, then the deadline (the earliest delivery of
// a robot with the range, `fastest`, at `earliest` s). *kind receives what the reason is about.
std::string lone_trip_reason(const Scenario& s, int k, const PackageReach& r, bool one_way,
                             int fastest, double earliest, ReasonKind* kind) {
  const std::string goal = "goal " + std::to_string(k);
  *kind = ReasonKind::kZone;
  if (r.best_robot < 0) {
    return goal + " lies in no zone that also holds the depot: it needs a handoff between zones";
  }
  *kind = ReasonKind::kRange;
  const double haul = distance(s.depot, s.goals[k]);
  const std::string head = goal + " is " + metres_text(haul) + " from the depot";
  const std::string best =
      "; robot " + std::to_string(r.best_robot) + ", the best placed, would need at least ";
  if (!one_way) {
    return head + best + metres_text(r.needed) + " of its " + metres_text(r.available) +
           " range to deliver it without a handoff";
  }
  if (fastest < 0) {
    return head + best + metres_text(r.needed + haul) + " of its " + metres_text(r.available) +
           " range to deliver it and drive back to the depot";
  }
  *kind = ReasonKind::kDeadline;
  return head + "; the earliest a robot with the range for it can deliver it is " +
         seconds_text(earliest) + " (robot " + std::to_string(fastest) +
         "), after the deadline of " + seconds_text(s.deadline);
}

}  // namespace

std::string metres_text(double m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f m", m);
  return buf;
}

std::string seconds_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

bool within_limit(double used, double limit) {
  return limit >= kUnlimited || used <= limit + kLimitSlack * std::max(1.0, limit);
}

bool may_serve(const Scenario& s, int robot, int package) {
  return robot_may_be_at(s, robot, s.depot) && robot_may_be_at(s, robot, s.goals[package]);
}

bool can_deliver_alone(const Scenario& s, int robot, int package, bool ret) {
  if (!may_serve(s, robot, package)) return false;
  const DirectTrip t = direct_trip(s, robot, package, ret);
  return within_limit(t.one_way + t.back, s.range_of(robot)) &&
         within_limit(t.delivered, s.deadline);
}

std::vector<PackageReach> direct_reach(const Scenario& s, bool ret) {
  std::vector<PackageReach> out(s.goals.size());
  for (int k = 0; k < s.packages(); ++k) {
    PackageReach& r = out[k];
    bool one_way = false;  // some robot has the range for the trip without the drive back
    int fastest = -1;      // the earliest to deliver of the robots with the range for the trip
    double earliest = kUnlimited;  // s
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (!may_serve(s, m, k)) continue;
      const DirectTrip t = direct_trip(s, m, k, ret);
      const double range = s.range_of(m);
      if (r.best_robot < 0 || range - t.one_way > r.available - r.needed) {
        r.best_robot = m;
        r.needed = t.one_way;
        r.available = range;
      }
      if (!within_limit(t.one_way, range)) continue;
      one_way = true;
      if (within_limit(t.one_way + t.back, range) && t.delivered < earliest) {
        fastest = m;
        earliest = t.delivered;
      }
    }
    r.needs_handoff = !one_way;
    r.alone = fastest >= 0 && within_limit(earliest, s.deadline);
    if (!r.alone) r.reason = lone_trip_reason(s, k, r, one_way, fastest, earliest, &r.reason_kind);
  }
  return out;
}

std::vector<int> packages_needing_handoff(const std::vector<PackageReach>& reach) {
  std::vector<int> out;
  for (std::size_t k = 0; k < reach.size(); ++k) {
    if (reach[k].needs_handoff) out.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace relayfleet::limits
