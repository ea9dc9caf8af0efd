// The cvrp method under the operating limits (docs/cvrp.md, "Operating limits"): packages no
// robot can deliver alone are unserved; the others are routed per zone that holds the depot,
// trips assigned to that zone's robots with the deadline as the makespan limit, then repaired
// for range and deadline.

#include <algorithm>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/baselines/unserved.hpp"
#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::baselines {
namespace {

// Robots that pick up at the depot together and the packages they serve (ids of the scenario).
struct Group {
  std::vector<int> robots;
  std::vector<int> packages;
};

// One group without zones; with zones one per zone holding the depot and a robot. A package goes
// to the first group with a robot that can deliver it alone; one no robot can (reach[k]): to none.
std::vector<Group> group_by_zone(const Scenario& s, const std::vector<limits::PackageReach>& reach,
                                 bool ret) {
  std::vector<Group> groups;
  if (!s.has_zones()) {
    groups.emplace_back();
    for (int m = 0; m < s.fleet_size(); ++m) groups.back().robots.push_back(m);
  } else {
    for (int z : limits::zones_containing(s, s.depot)) {
      if (!s.zones[z].robots.empty()) groups.push_back({s.zones[z].robots, {}});
    }
  }
  for (int k = 0; k < s.packages(); ++k) {
    if (!reach[k].alone) continue;
    for (Group& g : groups) {
      const bool can = std::any_of(g.robots.begin(), g.robots.end(),
                                   [&](int m) { return limits::can_deliver_alone(s, m, k, ret); });
      if (can) {
        g.packages.push_back(k);
        break;
      }
    }
  }
  return groups;
}

}  // namespace

Plan plan_cvrp_within_limits(const Scenario& s, const CvrpMethodParams& p) {
  const bool ret = p.return_to_depot;
  const auto reach = limits::direct_reach(s, ret);
  std::vector<int> unserved;
  for (int k = 0; k < s.packages(); ++k) {
    if (!reach[k].alone) unserved.push_back(k);
  }
  // The deadline is a makespan limit the assignment tries to meet with more robots.
  double target = s.deadline < kUnlimited ? s.deadline : 0.0;
  if (p.max_makespan > 0.0)
    target = target > 0.0 ? std::min(target, p.max_makespan) : p.max_makespan;

  std::vector<Trip> trips;
  Schedule all;
  all.trips_of.assign(s.fleet_size(), {});
  const std::vector<Group> groups = group_by_zone(s, reach, ret);
  int solves_left = static_cast<int>(
      std::count_if(groups.begin(), groups.end(), [](const Group& g) { return !g.packages.empty(); }));
  // The groups' solves share the call's time: each gets an even share of what is left.
  SearchClock call_clock(p.time_limit);
  for (const Group& g : groups) {
    if (g.packages.empty()) continue;
    std::vector<Vec2> goals;
    for (int k : g.packages) goals.push_back(s.goals[k]);
    const Scenario sub = part_scenario(s, s.depot, g.robots, std::move(goals), true, s.deadline);
    CvrpMethodParams gp = p;
    gp.time_limit = shared_solve_time_limit(call_clock, p, solves_left);
    --solves_left;
    std::vector<Trip> own = solve_trips(sub, gp);
    bool met = true;
    Schedule sch = assign_trips(sub, own, p, target, &met);
    for (int k : repair_schedule(sub, ret, &own, &sch)) unserved.push_back(g.packages[k]);
    // Back to the scenario's package and robot ids.
    const int offset = static_cast<int>(trips.size());
    for (Trip& t : own) {
      for (int& k : t.packages) k = g.packages[k];
      trips.push_back(std::move(t));
    }
    for (std::size_t r = 0; r < g.robots.size(); ++r) {
      for (int t : sch.trips_of[r]) all.trips_of[g.robots[r]].push_back(offset + t);
    }
  }
  Plan plan = build_trip_plan(s, trips, all, ret);
  report_unserved(s, unserved, reach, ret, &plan);
  if (plan.status == PlanStatus::kOk && p.max_makespan > 0.0 &&
      !limits::within_limit(plan.predicted.makespan, p.max_makespan)) {
    plan.status = PlanStatus::kInfeasible;
    plan.reason = makespan_reason(plan.predicted.makespan, p.max_makespan);
    plan.reason_kind = ReasonKind::kMakespan;
  }
  return plan;
}

}  // namespace relayfleet::baselines
