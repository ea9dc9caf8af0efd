#include "planner/baselines/direct_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::baselines {
namespace {

std::string amount(double v, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f %s", v, unit);
  return buf;
}

std::string seconds(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s", v);
  return buf;
}

std::string goal_text(const Scenario& s, int k) {
  return "goal " + std::to_string(k) + " is " + amount(distance(s.depot, s.goals[k]), "m") +
         " from the depot";
}

// Where robot m ends the plan: its last travel's end, or its start.
Vec2 end_position(const Scenario& s, const Plan& plan, int m) {
  Vec2 at = s.robots[m];
  for (const Action& a : plan.timelines[m].actions) {
    if (a.kind == ActionKind::kTravel) at = a.to;
  }
  return at;
}

// How far (relative) `used` lies beyond `limit`; 0 or less when within, and for kUnlimited.
double excess(double used, double limit) {
  return limit < kUnlimited ? (used - limit) / std::max(limit, 1e-12) : -kUnlimited;
}

// Why package k, which some robot could deliver alone, is left over: the robot that comes
// closest to taking one more trip for it at the end of the plan, and what it lacks.
std::string left_over_reason(const Scenario& s, const Plan& plan, int k, bool ret) {
  const double haul = distance(s.depot, s.goals[k]);
  int best = -1;
  double best_score = kUnlimited, best_used = 0.0, best_extra = 0.0, best_time = 0.0;
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (!may_serve(s, m, k)) continue;
    const Vec2 end = end_position(s, plan, m);
    const double used = plan.predicted.robot_distance[m];
    const double extra = distance(end, s.depot) + haul + (ret ? haul : 0.0);
    const double t = plan.predicted.robot_finish[m] + (distance(end, s.depot) + haul) / s.speed +
                     2.0 * s.service_time;
    const double score = std::max(excess(used + extra, s.range_of(m)), excess(t, s.deadline));
    if (best < 0 || score < best_score) {
      best = m, best_score = score, best_used = used, best_extra = extra, best_time = t;
    }
  }
  const std::string head = "goal " + std::to_string(k) + " is left undelivered";
  if (best < 0) return head + ": no robot may serve it from the depot";
  const std::string who = "robot " + std::to_string(best);
  std::vector<std::string> lacks;
  if (excess(best_used + best_extra, s.range_of(best)) > 0.0) {
    lacks.push_back("would need " + amount(best_extra, "m") + " more with " +
                    amount(std::max(0.0, s.range_of(best) - best_used), "m") + " of its " +
                    amount(s.range_of(best), "m") + " range left");
  }
  if (excess(best_time, s.deadline) > 0.0) {
    lacks.push_back("would deliver it at " + seconds(best_time) + ", after the deadline of " +
                    seconds(s.deadline));
  }
  if (lacks.empty()) return head + " by this method although " + who + " could still take it";
  std::string text = head +
                     ": the robots that may serve it have spent their range or time on "
                     "other packages; " +
                     who + ", the best placed, " + lacks.front();
  if (lacks.size() > 1) text += " and " + lacks.back();
  return text;
}

}  // namespace

bool within_limit(double used, double limit) {
  return limit >= kUnlimited || used <= limit + kLimitSlack * std::max(1.0, limit);
}

bool may_serve(const Scenario& s, int robot, int package) {
  return !s.has_zones() || (limits::robot_may_be_at(s, robot, s.depot) &&
                            limits::robot_may_be_at(s, robot, s.goals[package]));
}

bool can_deliver_alone(const Scenario& s, int robot, int package, bool ret) {
  if (!may_serve(s, robot, package)) return false;
  const double start = distance(s.robots[robot], s.depot);
  const double haul = distance(s.depot, s.goals[package]);
  return within_limit(start + haul + (ret ? haul : 0.0), s.range_of(robot)) &&
         within_limit((start + haul) / s.speed + 2.0 * s.service_time, s.deadline);
}

std::vector<std::string> lone_trip_problems(const Scenario& s, bool ret) {
  std::vector<std::string> out(s.goals.size());
  if (!s.has_limits()) return out;
  const auto reach = limits::direct_reach(s);
  for (int k = 0; k < s.packages(); ++k) {
    bool some = false;
    for (int m = 0; m < s.fleet_size() && !some; ++m) some = can_deliver_alone(s, m, k, ret);
    if (some) continue;
    const double haul = distance(s.depot, s.goals[k]);
    int roomiest = -1, fastest = -1;  // most range to spare; earliest among those with the range
    double roomiest_need = 0.0, most_spare = 0.0, earliest = kUnlimited;
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (!may_serve(s, m, k)) continue;
      const double start = distance(s.robots[m], s.depot);
      const double need = start + haul + (ret ? haul : 0.0);
      const double spare = s.range_of(m) - need;
      if (roomiest < 0 || spare > most_spare)
        roomiest = m, roomiest_need = need, most_spare = spare;
      if (!within_limit(need, s.range_of(m))) continue;
      const double t = (start + haul) / s.speed + 2.0 * s.service_time;
      if (t < earliest) fastest = m, earliest = t;
    }
    if (reach[k].needs_handoff) {
      out[k] = reach[k].reason;
    } else if (roomiest < 0) {
      out[k] = goal_text(s, k) + " and no robot may serve it from the depot";
    } else if (fastest < 0) {
      out[k] = goal_text(s, k) + "; robot " + std::to_string(roomiest) +
               ", the best placed, would need at least " + amount(roomiest_need, "m") + " of its " +
               amount(s.range_of(roomiest), "m") +
               " range to deliver it and drive back to the depot";
    } else {
      out[k] = goal_text(s, k) + "; the earliest a robot with the range for it can deliver it is " +
               seconds(earliest) + " (robot " + std::to_string(fastest) +
               "), after the deadline of " + seconds(s.deadline);
    }
  }
  return out;
}

void report_unserved(const Scenario& s, std::vector<int> unserved,
                     const std::vector<std::string>& why, bool ret, Plan* plan) {
  if (unserved.empty()) return;
  std::sort(unserved.begin(), unserved.end());
  unserved.erase(std::unique(unserved.begin(), unserved.end()), unserved.end());
  const int k = unserved.front();
  const bool known = static_cast<std::size_t>(k) < why.size() && !why[k].empty();
  std::string reason = known ? why[k] : left_over_reason(s, *plan, k, ret);
  if (unserved.size() > 1) {
    const std::size_t more = unserved.size() - 1;
    reason += " (and " + std::to_string(more) + (more == 1 ? " more package" : " more packages") +
              " unserved)";
  }
  plan->status = PlanStatus::kInfeasible;
  plan->reason = std::move(reason);
  plan->unserved = std::move(unserved);
}

}  // namespace relayfleet::baselines
