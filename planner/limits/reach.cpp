#include "planner/limits/reach.hpp"

#include <cmath>
#include <cstdio>

#include "planner/limits/zones.hpp"

namespace relayfleet::limits {
namespace {

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string metres(double m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f m", m);
  return buf;
}

}  // namespace

std::vector<PackageReach> direct_reach(const Scenario& s) {
  std::vector<PackageReach> out(s.goals.size());
  for (std::size_t k = 0; k < s.goals.size(); ++k) {
    PackageReach& r = out[k];
    const double haul = dist(s.depot, s.goals[k]);
    bool some_zone = !s.has_zones();
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (s.has_zones() && !(robot_may_be_at(s, m, s.depot) && robot_may_be_at(s, m, s.goals[k]))) continue;
      some_zone = true;
      const double need = dist(s.robots[m], s.depot) + haul;
      // The robot that would need the least range, relative to what it has.
      const double slack = s.range_of(m) - need;
      const double best_slack = r.best_robot < 0 ? -kUnlimited : r.available - r.needed;
      if (r.best_robot < 0 || slack > best_slack) {
        r.best_robot = m;
        r.needed = need;
        r.available = s.range_of(m);
      }
    }
    const std::string goal = "goal " + std::to_string(k);
    if (!some_zone) {
      r.needs_handoff = true;
      r.reason = goal + " lies in no zone that also holds the depot: it needs a handoff between zones";
    } else if (r.needed > r.available) {
      r.needs_handoff = true;
      r.reason = goal + " is " + metres(haul) + " from the depot; robot " + std::to_string(r.best_robot) +
                 ", the best placed, would need at least " + metres(r.needed) + " of its " +
                 metres(r.available) + " range to deliver it without a handoff";
    }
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
