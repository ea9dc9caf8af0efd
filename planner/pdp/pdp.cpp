#include "planner/pdp/pdp.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "planner/baselines/unserved.hpp"
#include "planner/core/point_text.hpp"
#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"
#include "planner/pdp/problem.hpp"
#include "planner/pdp/search.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::pdp {
namespace {

// Why no robot can serve package k alone, in the direct-reach terms report_unserved reads: no
// zone holds its origin and goal with room for its size, else the range of the best placed
// robot, else the deadline.
limits::PackageReach reach_of(const Scenario& s, const Problem& p, int k) {
  limits::PackageReach out;
  const Request& q = p.requests[k];
  out.alone = !q.robots.empty();
  out.needs_handoff = !out.alone;
  if (out.alone) return out;
  const std::string head = "package " + std::to_string(k) + " (from " + point_text(q.pickup) +
                           " to goal " + point_text(q.delivery) + ")";
  int best = -1, fastest = -1;
  double spare = -kUnlimited, earliest = kUnlimited;
  for (int m = 0; m < s.fleet_size(); ++m) {
    const Vehicle& v = p.vehicles[m];
    if (q.size > v.capacity || !limits::robot_may_be_at(s, m, q.pickup) ||
        !limits::robot_may_be_at(s, m, q.delivery)) {
      continue;
    }
    const DirectTrip t = direct_trip(p, m, k);
    if (best < 0 || v.range - t.distance > spare) {
      best = m;
      spare = v.range - t.distance;
      out.best_robot = m;
      out.needed = t.distance;
      out.available = v.range;
    }
    if (limits::within_limit(t.distance, v.range) && t.delivered < earliest) {
      fastest = m;
      earliest = t.delivered;
    }
  }
  if (best < 0) {
    out.reason_kind = ReasonKind::kZone;
    out.reason = head +
                 ": no robot whose zone holds both its origin and its goal can carry its "
                 "size " +
                 std::to_string(q.size);
  } else if (fastest < 0) {
    out.reason_kind = ReasonKind::kRange;
    out.reason = head + ": robot " + std::to_string(best) + ", the best placed, would need " +
                 limits::metres_text(out.needed) + " of its " + limits::metres_text(out.available) +
                 " range to deliver it alone";
  } else {
    out.reason_kind = ReasonKind::kDeadline;
    out.reason = head + ": the earliest a robot with the range for it can deliver it is " +
                 limits::seconds_text(earliest) + " (robot " + std::to_string(fastest) +
                 "), after the deadline of " + limits::seconds_text(s.deadline);
  }
  return out;
}

// One robot's route as untimed actions: a pickup at each origin (relay -1) or at a leg's hub,
// consecutive pickups at one place merged into one action, a delivery at each goal, a deposit at
// the hub that ends a first leg, then the drive to its end. relay_of[h]: hub h's relay id.
Timeline route_actions(const Problem& p, const Route& route, const std::vector<int>& relay_of) {
  Timeline t;
  t.robot = route.robot;
  for (const Stop& stop : route.stops) {
    const Vec2 at = stop_point(p, stop);
    const int relay = at_hub(stop) ? relay_of[stop.hub] : -1;
    const ActionKind kind = stop.pickup     ? ActionKind::kPickup
                            : at_hub(stop)  ? ActionKind::kDeposit
                                            : ActionKind::kDeliver;
    if (stop.pickup && !t.actions.empty() && t.actions.back().kind == ActionKind::kPickup &&
        t.actions.back().to == at && t.actions.back().relay == relay) {
      t.actions.back().packages.push_back(stop.request);
      continue;
    }
    t.actions.push_back(make_action(ActionKind::kTravel, at));
    t.actions.push_back(make_action(kind, at, {stop.request}, relay));
  }
  const Vehicle& v = p.vehicles[route.robot];
  if (v.has_end) t.actions.push_back(make_action(ActionKind::kTravel, v.end));
  return t;
}

}  // namespace

Plan plan_of(const Scenario& s, const Problem& problem, const Solution& solution) {
  // The hubs some leg uses become the plan's relays, in hub order.
  std::vector<int> relay_of(problem.hubs.size(), -1);
  for (const Route& route : solution.routes) {
    for (const Stop& stop : route.stops) {
      if (stop.leg != 0) relay_of[stop.hub] = 0;
    }
  }
  Plan plan;
  for (std::size_t h = 0; h < relay_of.size(); ++h) {
    if (relay_of[h] < 0) continue;
    relay_of[h] = static_cast<int>(plan.relays.size());
    plan.relays.push_back(problem.hubs[h]);
  }
  std::vector<Timeline> skeleton;
  for (const Route& route : solution.routes) {
    skeleton.push_back(route_actions(problem, route, relay_of));
  }
  plan.timelines = schedule::retime(s, skeleton);
  plan.predicted = schedule::predict(s, plan.timelines);
  if (!solution.unassigned.empty()) {
    std::vector<limits::PackageReach> reach;
    for (int k = 0; k < s.packages(); ++k) reach.push_back(reach_of(s, problem, k));
    baselines::report_unserved(s, solution.unassigned, reach, false, &plan);
  }
  return plan;
}

Plan plan_pdp(const Scenario& s, const PdpParams& params, SearchClock& clock) {
  const Problem problem = make_problem(s, params.neighbours);
  SearchParams sp;
  sp.seed = params.seed;
  sp.iterations = params.iterations;
  return plan_of(s, problem, search(problem, sp, clock));
}

}  // namespace relayfleet::pdp
