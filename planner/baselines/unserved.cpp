#include "planner/baselines/unserved.hpp"

#include <algorithm>
#include <string>

#include "planner/geometry/paths.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::baselines {
namespace {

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
// closest to taking one more trip for it at the end of the plan, and what it lacks (the first of
// which is *kind; kMethod when it lacks nothing).
std::string left_over_reason(const Scenario& s, const Plan& plan, int k, bool ret,
                             ReasonKind* kind) {
  const Vec2 origin = s.origin_of(k);
  const double haul = paths::travel_distance(s, origin, s.goals[k]);
  int best = -1;
  double best_score = kUnlimited, best_used = 0.0, best_extra = 0.0, best_time = 0.0;
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (!limits::may_serve(s, m, k)) continue;
    const Vec2 end = end_position(s, plan, m);
    const double used = plan.predicted.robot_distance[m];
    // One more trip from where it stops (its end, when it has one, and back there).
    const double extra =
        paths::travel_distance(s, end, origin) + haul + limits::final_drive(s, m, s.goals[k], ret);
    const double t = plan.predicted.robot_finish[m] +
                     (paths::travel_distance(s, end, origin) + haul) / s.speed_of(m) +
                     2.0 * s.service_time;
    const double score = std::max(excess(used + extra, s.range_of(m)), excess(t, s.deadline));
    if (best < 0 || score < best_score) {
      best = m, best_score = score, best_used = used, best_extra = extra, best_time = t;
    }
  }
  const std::string head = "goal " + std::to_string(k) + " is left undelivered";
  *kind = ReasonKind::kZone;
  if (best < 0) {
    const bool depot = s.has_depot && origin == s.depot;
    return head + (depot ? ": no robot may serve it from the depot"
                         : ": no robot may serve it from its origin");
  }
  const std::string who = "robot " + std::to_string(best);
  std::vector<std::string> lacks;
  const bool out_of_range = excess(best_used + best_extra, s.range_of(best)) > 0.0;
  *kind = out_of_range ? ReasonKind::kRange : ReasonKind::kDeadline;
  if (out_of_range) {
    lacks.push_back("would need " + limits::metres_text(best_extra) + " more with " +
                    limits::metres_text(std::max(0.0, s.range_of(best) - best_used)) + " of its " +
                    limits::metres_text(s.range_of(best)) + " range left");
  }
  if (excess(best_time, s.deadline) > 0.0) {
    lacks.push_back("would deliver it at " + limits::seconds_text(best_time) +
                    ", after the deadline of " + limits::seconds_text(s.deadline));
  }
  if (lacks.empty()) {
    *kind = ReasonKind::kMethod;
    return head + " by this method although " + who + " could still take it";
  }
  std::string text = head +
                     ": the robots that may serve it have spent their range or time on "
                     "other packages; " +
                     who + ", the best placed, " + lacks.front();
  if (lacks.size() > 1) text += " and " + lacks.back();
  return text;
}

}  // namespace

void report_unserved(const Scenario& s, std::vector<int> unserved,
                     const std::vector<limits::PackageReach>& reach, bool ret, Plan* plan) {
  if (unserved.empty()) return;
  std::sort(unserved.begin(), unserved.end());
  unserved.erase(std::unique(unserved.begin(), unserved.end()), unserved.end());
  const int k = unserved.front();
  ReasonKind kind = reach[k].reason_kind;
  std::string reason = reach[k].alone ? left_over_reason(s, *plan, k, ret, &kind) : reach[k].reason;
  if (unserved.size() > 1) {
    const std::size_t more = unserved.size() - 1;
    reason += " (and " + std::to_string(more) + (more == 1 ? " more package" : " more packages") +
              " unserved)";
  }
  plan->status = PlanStatus::kInfeasible;
  plan->reason = std::move(reason);
  plan->reason_kind = kind;
  plan->unserved = std::move(unserved);
}

}  // namespace relayfleet::baselines
