// The cvrp method on one-origin scenarios of the general form (docs/cvrp.md, "Mixed fleets and
// ends"): trips from the one origin solved at the largest capacity, with the packages' sizes as
// demands; each trip goes to a robot that can carry it; a robot's last trip ends at its end when
// it has one, and a robot that serves nothing drives from its start to its end.

#include <algorithm>
#include <cmath>

#include "planner/assign/lap.hpp"
#include "planner/baselines/cvrp_trips.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::baselines {
namespace {

// The scenario and the trips as the general path sees them.
struct Fleet {
  const Scenario& s;
  Vec2 origin;              // where every package waits
  bool ret = false;         // robots without an end return to the origin (only with a depot)
  std::vector<Trip> trips;  // closed trips from `origin`
  std::vector<int> load;    // load[t]: trip t's size units
};

double start_leg(const Fleet& f, int r) {
  return paths::travel_distance(f.s, f.s.robots[r], f.origin);
}

bool can_carry(const Fleet& f, int r, int t) { return f.load[t] <= f.s.capacity_of(r); }

// The trip's packages in the order robot r drives them as its last trip: make_trip's order
// (the longer leg from the origin skipped) unless r has an end, then whichever order makes the
// way from the origin plus the drive from the last goal to the end the shorter.
std::vector<int> last_order(const Fleet& f, int r, int t) {
  std::vector<int> order = f.trips[t].packages;
  const auto end = f.s.end_of(r);
  if (!end) return order;
  const Vec2 a = f.s.goals[order.front()], b = f.s.goals[order.back()];
  if (paths::travel_distance(f.s, f.origin, b) + paths::travel_distance(f.s, a, *end) <
      paths::travel_distance(f.s, f.origin, a) + paths::travel_distance(f.s, b, *end)) {
    std::reverse(order.begin(), order.end());
  }
  return order;
}

// What robot r's distance changes by when trip t is its last, against driving it closed.
double last_adjust(const Fleet& f, int r, int t) {
  const Trip& trip = f.trips[t];
  if (const auto end = f.s.end_of(r)) {
    const Vec2 b = f.s.goals[last_order(f, r, t).back()];
    return paths::travel_distance(f.s, b, *end) - paths::travel_distance(f.s, b, f.origin);
  }
  return f.ret ? 0.0 : -trip.saving;
}

// Robot r's distance when it serves nothing: to its end, or none.
double idle_distance(const Fleet& f, int r) {
  const auto end = f.s.end_of(r);
  return end ? paths::travel_distance(f.s, f.s.robots[r], *end) : 0.0;
}

// A trip's time at robot r's speed, driven closed, with its pickup and deliveries (s).
double trip_time(const Fleet& f, int r, int t) {
  const Trip& trip = f.trips[t];
  return trip.closed / f.s.speed_of(r) +
         static_cast<double>(trip.packages.size() + 1) * f.s.service_time;
}

// Robot -> its last trip (-1 = unused) by an assignment: a robot costs its drive to the origin
// plus last_adjust for a trip it can carry, its idle distance when unused; at least `used`
// robots (and one) go.
std::vector<int> choose_last(const Fleet& f, int used) {
  const int m = f.s.fleet_size(), k = static_cast<int>(f.trips.size());
  const int dummies = used > 0 ? m - used : m;
  double worst = 0.0;
  std::vector<double> cost;
  for (int r = 0; r < m; ++r) {
    for (int t = 0; t < k; ++t) {
      cost.push_back(start_leg(f, r) + last_adjust(f, r, t));
      worst = std::max(worst, std::abs(cost.back()));
    }
    for (int d = 0; d < dummies; ++d) cost.push_back(idle_distance(f, r));
  }
  const double bar = (worst + 1.0) * (m + 1.0) * 4.0;  // above any matching without a bar
  for (int r = 0; r < m; ++r) {
    for (int t = 0; t < k; ++t) {
      if (!can_carry(f, r, t)) cost[static_cast<std::size_t>(r) * (k + dummies) + t] = bar;
    }
  }
  const assign::CostMatrix cm{m, k + dummies, cost};
  const auto a = assign::solve_assignment(cm);
  std::vector<int> last(m, -1);
  bool any = false;
  for (int r = 0; r < m; ++r) {
    if (a[r] >= 0 && a[r] < k && can_carry(f, r, a[r])) {
      last[r] = a[r];
      any = true;
    }
  }
  if (!any && k > 0) {
    // Every robot costs more than it saves: still one must go, the cheapest pair it can carry.
    int best_r = -1, best_t = -1;
    for (int r = 0; r < m; ++r) {
      for (int t = 0; t < k; ++t) {
        const double extra = cm.at(r, t) - idle_distance(f, r);
        if (can_carry(f, r, t) &&
            (best_r < 0 || extra < cm.at(best_r, best_t) - idle_distance(f, best_r))) {
          best_r = r, best_t = t;
        }
      }
    }
    last[best_r] = best_t;
  }
  return last;
}

// The middle trips, longest first, to the robot already going that can carry the trip and
// finishes earliest (at its own speed); a trip no such robot can carry goes to the robot that
// can and finishes earliest, which then goes too. The last trips end each list.
Schedule balance_general(const Fleet& f, const std::vector<int>& last) {
  const int m = f.s.fleet_size();
  Schedule sch;
  sch.trips_of.assign(m, {});
  std::vector<double> busy(m, 0.0);
  std::vector<char> going(m, 0), is_last(f.trips.size(), 0);
  for (int r = 0; r < m; ++r) {
    busy[r] = start_leg(f, r) / f.s.speed_of(r);
    if (last[r] < 0) continue;
    going[r] = 1;
    is_last[last[r]] = 1;
    // Up to its last delivery: the closed trip without the leg back from its last goal.
    const Vec2 b = f.s.goals[last_order(f, r, last[r]).back()];
    busy[r] +=
        trip_time(f, r, last[r]) - paths::travel_distance(f.s, b, f.origin) / f.s.speed_of(r);
  }
  std::vector<int> middle;
  for (int t = 0; t < static_cast<int>(f.trips.size()); ++t) {
    if (!is_last[t]) middle.push_back(t);
  }
  std::stable_sort(middle.begin(), middle.end(), [&](int a, int b) {
    return f.trips[a].duration > f.trips[b].duration;
  });
  for (int t : middle) {
    int pick = -1;
    for (int pass = 0; pass < 2 && pick < 0; ++pass) {
      for (int r = 0; r < m; ++r) {
        if (!can_carry(f, r, t) || (pass == 0 && !going[r])) continue;
        if (pick < 0 || busy[r] < busy[pick]) pick = r;
      }
    }
    sch.trips_of[pick].push_back(t);
    going[pick] = 1;
    busy[pick] += trip_time(f, pick, t);
  }
  for (int r = 0; r < m; ++r) {
    if (last[r] >= 0) sch.trips_of[r].push_back(last[r]);
    if (going[r]) sch.makespan = std::max(sch.makespan, busy[r]);
  }
  return sch;
}

Plan build_general_plan(const Fleet& f, const Schedule& sch) {
  const Scenario& s = f.s;
  Plan plan;
  for (int r = 0; r < s.fleet_size(); ++r) {
    schedule::TimelineBuilder b(r, s.robots[r], s.speed_of(r), s.service_time, paths::metric_of(s));
    const auto& list = sch.trips_of[r];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const bool final_trip = i + 1 == list.size();
      const std::vector<int> order = final_trip ? last_order(f, r, list[i]) : f.trips[list[i]].packages;
      b.travel(f.origin);
      b.service(ActionKind::kPickup, order);
      for (int k : order) {
        b.travel(s.goals[k]);
        b.service(ActionKind::kDeliver, {k});
      }
    }
    if (const auto end = s.end_of(r)) {
      b.travel(*end);
    } else if (f.ret && !list.empty()) {
      b.travel(f.origin);
    }
    plan.timelines.push_back(b.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  return plan;
}

}  // namespace

Plan plan_cvrp_general(const Scenario& s, const CvrpMethodParams& p) {
  Fleet f{s, s.packages() > 0 ? s.origin_of(0) : s.depot, p.return_to_depot && s.has_depot, {}, {}};
  if (s.goals.empty()) {
    Schedule none;
    none.trips_of.assign(s.fleet_size(), {});
    return build_general_plan(f, none);
  }
  int most = 0;  // trips are solved at the largest capacity; smaller robots take what they can
  for (int r = 0; r < s.fleet_size(); ++r) most = std::max(most, s.capacity_of(r));
  std::vector<int> demand;
  for (int k = 0; k < s.packages(); ++k) demand.push_back(s.size_of(k));
  Scenario view = s;  // make_trip measures from the depot: here the one origin
  view.depot = f.origin;
  view.has_depot = true;
  view.origins.clear();
  auto routes = solve_routes(f.origin, s.goals, demand, most, p, paths::metric_of(s));
  if (routes.empty()) {
    // The solver ended without a feasible solution (a tiny budget): one package per trip.
    for (int k = 0; k < s.packages(); ++k) routes.push_back({k});
  }
  for (const auto& route : routes) {
    f.trips.push_back(make_trip(view, route));
    int units = 0;
    for (int k : route) units += s.size_of(k);
    f.load.push_back(units);
  }
  const int all = std::min(s.fleet_size(), static_cast<int>(f.trips.size()));
  auto last = choose_last(f, p.fleet == CvrpFleet::kAll ? all : 0);
  Schedule sch = balance_general(f, last);
  bool met = true;
  if (p.max_makespan > 0.0 && sch.makespan > p.max_makespan) {
    met = false;
    int used = static_cast<int>(std::count_if(last.begin(), last.end(), [](int t) { return t >= 0; }));
    for (++used; used <= all && !met; ++used) {
      last = choose_last(f, used);
      sch = balance_general(f, last);
      met = sch.makespan <= p.max_makespan;
    }
  }
  Plan plan = build_general_plan(f, sch);
  if (!met) {
    plan.status = PlanStatus::kInfeasible;
    plan.reason = makespan_reason(plan.predicted.makespan, p.max_makespan);
    plan.reason_kind = ReasonKind::kMakespan;
  }
  return plan;
}

}  // namespace relayfleet::baselines
