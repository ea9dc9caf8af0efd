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

// The plan relay id of a stop that happens at a hub or a chain's relay point; -1 elsewhere.
// Relay ids: hubs first (index h), then relay points (index hubs + i).
int relay_point_of(const Problem& p, const Stop& stop) {
  if (at_hub(stop)) return stop.hub;
  const Request& q = p.requests[stop.request];
  const int point = stop.pickup ? q.from_relay : q.to_relay;
  return point >= 0 ? static_cast<int>(p.hubs.size()) + point : -1;
}

// One robot's route as untimed actions: a pickup at each origin (relay -1), at a leg's hub or at
// a chain's relay point, a delivery at each goal, a deposit at the hub or relay point that ends a
// leg (consecutive pickups, or deposits, at one place and relay merged into one action), then
// the drive to its end.
// relay_of: the relay id of each hub and relay point. A stop of a package in `dropped` is left
// out.
Timeline route_actions(const Problem& p, const Route& route, const std::vector<int>& relay_of,
                       const std::vector<char>& dropped) {
  Timeline t;
  t.robot = route.robot;
  for (const Stop& stop : route.stops) {
    const int package = p.requests[stop.request].package;
    if (dropped[package]) continue;
    const Vec2 at = stop_point(p, stop);
    const int point = relay_point_of(p, stop);
    const int relay = point >= 0 ? relay_of[point] : -1;
    const ActionKind kind = stop.pickup    ? ActionKind::kPickup
                            : relay >= 0   ? ActionKind::kDeposit
                                           : ActionKind::kDeliver;
    if (kind != ActionKind::kDeliver && !t.actions.empty() && t.actions.back().kind == kind &&
        t.actions.back().to == at && t.actions.back().relay == relay) {
      t.actions.back().packages.push_back(package);
      continue;
    }
    t.actions.push_back(make_action(ActionKind::kTravel, at));
    t.actions.push_back(make_action(kind, at, {package}, relay));
  }
  const Vehicle& v = p.vehicles[route.robot];
  if (v.has_end) t.actions.push_back(make_action(ActionKind::kTravel, v.end));
  return t;
}

}  // namespace

Plan plan_of(const Scenario& s, const Problem& problem, const Solution& solution) {
  // A package with a leg left out is left out whole: its other legs are not driven.
  std::vector<char> dropped(s.packages(), 0);
  for (int r : solution.unassigned) dropped[problem.requests[r].package] = 1;
  // The hubs and relay points some leg uses become the plan's relays, in that order.
  std::vector<int> relay_of(problem.hubs.size() + problem.relay_points.size(), -1);
  for (const Route& route : solution.routes) {
    for (const Stop& stop : route.stops) {
      const int point = relay_point_of(problem, stop);
      if (point >= 0 && !dropped[problem.requests[stop.request].package]) relay_of[point] = 0;
    }
  }
  Plan plan;
  for (std::size_t i = 0; i < relay_of.size(); ++i) {
    if (relay_of[i] < 0) continue;
    relay_of[i] = static_cast<int>(plan.relays.size());
    plan.relays.push_back(i < problem.hubs.size() ? problem.hubs[i]
                                                  : problem.relay_points[i - problem.hubs.size()]);
  }
  std::vector<Timeline> skeleton;
  for (const Route& route : solution.routes) {
    skeleton.push_back(route_actions(problem, route, relay_of, dropped));
  }
  plan.timelines = schedule::retime(s, skeleton);
  plan.predicted = schedule::predict(s, plan.timelines);
  std::vector<int> unserved;
  for (int k = 0; k < s.packages(); ++k) {
    if (dropped[k]) unserved.push_back(k);
  }
  if (!unserved.empty()) {
    const Problem whole = problem.relay_points.empty() ? Problem{} : make_problem(s, 0);
    const Problem& direct = problem.relay_points.empty() ? problem : whole;
    std::vector<limits::PackageReach> reach;
    for (int k = 0; k < s.packages(); ++k) reach.push_back(reach_of(s, direct, k));
    baselines::report_unserved(s, unserved, reach, false, &plan);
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
