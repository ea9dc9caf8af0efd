#include "planner/limits/reach.hpp"

#include <algorithm>
#include <cstdio>

#include "planner/core/point_text.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/geometry/vec2.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::limits {
namespace {

// True when some robot's zone holds package k's origin and goal (whatever its capacity).
bool some_zone_holds(const Scenario& s, int k) {
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (robot_may_be_at(s, m, s.origin_of(k)) && robot_may_be_at(s, m, s.goals[k])) return true;
  }
  return false;
}

// Robot m carrying package k alone: from its start to the package's origin, pickup, to the
// goal, delivery, then to its end when it has one.
struct DirectTrip {
  double one_way = 0.0;    // m, |p_m - o_k| + |o_k - g_k| + |g_k - e_m| (the last with an end)
  double back = 0.0;       // m, the drive back |g_k - S| when the robot must return, else 0
  double delivered = 0.0;  // s, the end of the delivery at the robot's own speed
};

DirectTrip direct_trip(const Scenario& s, int robot, int package, bool ret) {
  const Vec2 origin = s.origin_of(package);
  const Vec2 goal = s.goals[package];
  DirectTrip t;
  const double to_goal =
      paths::travel_distance(s, s.robots[robot], origin) + paths::travel_distance(s, origin, goal);
  t.one_way = to_goal + final_drive(s, robot, goal, false);
  t.back = final_drive(s, robot, goal, ret) - final_drive(s, robot, goal, false);
  t.delivered = to_goal / s.speed_of(robot) + 2.0 * s.service_time;
  return t;
}

// True when package k waits at the depot (today's special case), so reasons say "the depot".
bool at_depot(const Scenario& s, int k) { return s.has_depot && s.origin_of(k) == s.depot; }

// Why no robot can deliver package k alone, from what the search found: the handoff reasons
// (no zone, no range one way), then the drive back, then the deadline (the earliest delivery of
// a robot with the range, `fastest`, at `earliest` s). *kind receives what the reason is about.
std::string lone_trip_reason(const Scenario& s, int k, const PackageReach& r, bool one_way,
                             int fastest, double earliest, ReasonKind* kind) {
  const std::string goal = "goal " + std::to_string(k);
  const bool depot = at_depot(s, k);
  *kind = ReasonKind::kZone;
  if (r.best_robot < 0) {
    if (some_zone_holds(s, k)) {
      return "package " + std::to_string(k) + " (size " + std::to_string(s.size_of(k)) +
             ") is larger than the capacity of every robot whose zone holds its origin and goal";
    }
    return goal + " lies in no zone that also holds " +
           (depot ? std::string("the depot") : "its origin " + point_text(s.origin_of(k))) +
           ": it needs a handoff between zones";
  }
  *kind = ReasonKind::kRange;
  const double haul = paths::travel_distance(s, s.origin_of(k), s.goals[k]);
  const std::string head = goal + " is " + metres_text(haul) + " from " +
                           (depot ? std::string("the depot") : "its origin " + point_text(s.origin_of(k)));
  const std::string best =
      "; robot " + std::to_string(r.best_robot) + ", the best placed, would need at least ";
  if (!one_way) {
    const bool end = s.end_of(r.best_robot).has_value();
    return head + best + metres_text(r.needed) + " of its " + metres_text(r.available) +
           (end ? " range to deliver it and reach its end without a handoff"
                : " range to deliver it without a handoff");
  }
  if (fastest < 0) {
    const double back = paths::travel_distance(s, s.goals[k], s.depot);
    return head + best + metres_text(r.needed + back) + " of its " + metres_text(r.available) +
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
  return s.size_of(package) <= s.capacity_of(robot) &&
         robot_may_be_at(s, robot, s.origin_of(package)) &&
         robot_may_be_at(s, robot, s.goals[package]);
}

double final_drive(const Scenario& s, int robot, Vec2 from, bool return_to_depot) {
  if (const auto end = s.end_of(robot)) return paths::travel_distance(s, from, *end);
  return return_to_depot && s.has_depot ? paths::travel_distance(s, from, s.depot) : 0.0;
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
