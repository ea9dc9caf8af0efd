#include "planner/baselines/cvrp_method.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <numeric>

#include "planner/assign/lap.hpp"
#include "planner/baselines/cvrp_trips.hpp"
#include "planner/core/point_text.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::baselines {

Trip make_trip(const Scenario& s, std::vector<int> packages) {
  Trip t;
  t.packages = std::move(packages);
  Vec2 at = s.depot;
  for (int k : t.packages) {
    t.closed += paths::travel_distance(s, at, s.goals[k]);
    at = s.goals[k];
  }
  t.closed += paths::travel_distance(s, at, s.depot);
  // Ending at the far end skips the longer of the two depot legs.
  const double first = paths::travel_distance(s, s.depot, s.goals[t.packages.front()]);
  const double last = paths::travel_distance(s, s.goals[t.packages.back()], s.depot);
  if (first > last) std::reverse(t.packages.begin(), t.packages.end());
  t.saving = std::max(first, last);
  t.duration = t.closed / s.speed + static_cast<double>(t.packages.size() + 1) * s.service_time;
  return t;
}

Scenario part_scenario(const Scenario& s, Vec2 depot, const std::vector<int>& robots,
                       std::vector<Vec2> goals, bool with_ranges, double deadline) {
  Scenario sub;
  sub.workspace = s.workspace;
  sub.depot = depot;
  sub.capacity = s.capacity;
  sub.speed = s.speed;
  sub.service_time = s.service_time;
  sub.seed = s.seed;
  sub.world = s.world;
  sub.deadline = deadline;
  for (int m : robots) {
    sub.robots.push_back(s.robots[m]);
    if (with_ranges && !s.range.empty()) sub.range.push_back(s.range[m]);
  }
  sub.goals = std::move(goals);
  return sub;
}

double solve_time_limit(const CvrpMethodParams& p, int solves) {
  if (p.clock == nullptr || !p.clock->limited()) return p.time_limit;
  const double share = p.clock->share(solves);
  return p.time_limit > 0.0 ? std::min(p.time_limit, share) : share;
}

double shared_solve_time_limit(const SearchClock& call, const CvrpMethodParams& p, int solves) {
  CvrpMethodParams share = p;
  share.time_limit = call.limited() ? call.share(solves) : 0.0;
  return solve_time_limit(share, solves);
}

std::vector<std::vector<int>> solve_routes(Vec2 depot, const std::vector<Vec2>& points,
                                           const std::vector<int>& demand, int capacity,
                                           const CvrpMethodParams& p, const paths::Metric* metric) {
  cvrp::CvrpProblem prob;
  prob.num_customers = static_cast<int>(points.size());
  prob.capacity = capacity;
  prob.demand.push_back(0);
  prob.demand.insert(prob.demand.end(), demand.begin(), demand.end());
  prob.coordinates.push_back(depot);
  prob.coordinates.insert(prob.coordinates.end(), points.begin(), points.end());
  const auto& pts = prob.coordinates;
  prob.distance_fn = [&pts, metric](int i, int j) {
    return paths::travel_distance(metric, pts[i], pts[j]);
  };
  cvrp::CvrpParams cp;
  cp.seed = p.seed;
  cp.max_iterations_without_improvement = p.iterations;
  cp.restart_after = p.iterations;
  cp.time_limit_seconds = solve_time_limit(p, 1);
  if (p.clock != nullptr && p.clock->reporting()) {
    SearchClock* clock = p.clock;
    cp.on_progress = [clock](const cvrp::CvrpProgress& progress) {
      clock->report("route solver", progress.best_cost);
    };
  }
  const cvrp::CvrpResult r = cvrp::solve_cvrp(prob, cp);
  if (r.status == cvrp::CvrpStatus::kTimeLimit && p.clock != nullptr) p.clock->note_stopped_by_time();
  std::vector<std::vector<int>> routes;
  if (r.status == cvrp::CvrpStatus::kInfeasible || !cvrp::validate_solution(prob, r.solution).empty()) {
    return routes;
  }
  for (const auto& route : r.solution.routes) {
    routes.emplace_back();
    for (int c : route) routes.back().push_back(c - 1);
  }
  return routes;
}

std::vector<Trip> solve_trips(const Scenario& s, const CvrpMethodParams& p) {
  const auto routes = solve_routes(s.depot, s.goals, std::vector<int>(s.goals.size(), 1),
                                   s.capacity, p, paths::metric_of(s));
  assert(!routes.empty());
  std::vector<Trip> trips;
  for (const auto& route : routes) trips.push_back(make_trip(s, route));
  return trips;
}

// A robot's cost for a last trip is its distance to the depot minus the trip's saving:
// separable, so the best total takes the robots nearest the depot and the trips with the largest
// savings, as many pairs as lower the total (and at least `used`), whichever robot gets which of
// the chosen trips. Here the nearest robot gets the largest saving; ties by robot and trip index.
std::vector<int> choose_last_trips_sorted(const Scenario& s, const std::vector<Trip>& trips,
                                          bool ret, int used) {
  const int m = s.fleet_size(), k = static_cast<int>(trips.size());
  std::vector<int> robots(m), order(k);
  std::iota(robots.begin(), robots.end(), 0);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> start(m);
  for (int r = 0; r < m; ++r) start[r] = paths::travel_distance(s, s.robots[r], s.depot);
  std::stable_sort(robots.begin(), robots.end(), [&](int a, int b) { return start[a] < start[b]; });
  const auto saving = [&](int t) { return ret ? 0.0 : trips[t].saving; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return saving(a) > saving(b); });
  std::vector<int> last(m, -1);
  const int pairs = std::min(m, k);
  for (int i = 0; i < pairs; ++i) {
    // At least max(used, 1) robots go, and more while a pair lowers the total.
    if (i >= std::max(used, 1) && start[robots[i]] - saving(order[i]) >= 0.0) break;
    last[robots[i]] = order[i];
  }
  return last;
}

std::vector<int> choose_last_trips_by_assignment(const Scenario& s, const std::vector<Trip>& trips,
                                                 bool ret, int used) {
  const int m = s.fleet_size(), k = static_cast<int>(trips.size());
  // Columns: trips, then "unused" dummies (cost 0). Fewer dummies force more robots in.
  const int dummies = used > 0 ? m - used : m;
  assign::CostMatrix cm{m, k + dummies, {}};
  for (int r = 0; r < m; ++r) {
    const double start = paths::travel_distance(s, s.robots[r], s.depot);
    for (int t = 0; t < k; ++t) cm.cost.push_back(start - (ret ? 0.0 : trips[t].saving));
    for (int d = 0; d < dummies; ++d) cm.cost.push_back(0.0);
  }
  const auto a = assign::solve_assignment(cm);
  std::vector<int> last(m, -1);
  int count = 0;
  for (int r = 0; r < m; ++r) {
    if (a[r] >= 0 && a[r] < k) {
      last[r] = a[r];
      ++count;
    }
  }
  if (count == 0 && k > 0) {
    // Every robot costs more than it saves: still one robot must go, the cheapest pair.
    int best_r = 0, best_t = 0;
    for (int r = 0; r < m; ++r) {
      for (int t = 0; t < k; ++t) {
        if (cm.at(r, t) < cm.at(best_r, best_t)) best_r = r, best_t = t;
      }
    }
    last[best_r] = best_t;
  }
  return last;
}

namespace {

// Above this many matrix entries (robots x (trips + robots)) the last trips are chosen by
// sorting instead of by the assignment solver: 500 robots and 5,000 trips took it 3.9 s.
constexpr double kSortedChoiceEntries = 1e6;

std::vector<int> choose_last_trips(const Scenario& s, const std::vector<Trip>& trips, bool ret,
                                   int used) {
  const double entries = static_cast<double>(s.fleet_size()) * static_cast<double>(trips.size() + s.robots.size());
  return entries > kSortedChoiceEntries ? choose_last_trips_sorted(s, trips, ret, used)
                                        : choose_last_trips_by_assignment(s, trips, ret, used);
}

// Distance-neutral: the middle trips go, longest first, to the robot that finishes earliest.
Schedule balance(const Scenario& s, const std::vector<Trip>& trips, const std::vector<int>& last) {
  const int m = s.fleet_size();
  Schedule sch;
  sch.trips_of.assign(m, {});
  std::vector<double> busy(m, 0.0);
  std::vector<char> is_last(trips.size(), 0);
  std::vector<int> used;
  for (int r = 0; r < m; ++r) {
    if (last[r] < 0) continue;
    is_last[last[r]] = 1;
    used.push_back(r);
    const Trip& t = trips[last[r]];
    busy[r] =
        paths::travel_distance(s, s.robots[r], s.depot) / s.speed + t.duration - t.saving / s.speed;
  }
  std::vector<int> middle;
  for (int t = 0; t < static_cast<int>(trips.size()); ++t) {
    if (!is_last[t]) middle.push_back(t);
  }
  std::stable_sort(middle.begin(), middle.end(),
                   [&](int a, int b) { return trips[a].duration > trips[b].duration; });
  for (int t : middle) {
    const int r = *std::min_element(used.begin(), used.end(), [&](int a, int b) { return busy[a] < busy[b]; });
    sch.trips_of[r].push_back(t);
    busy[r] += trips[t].duration;
  }
  for (int r : used) {
    sch.trips_of[r].push_back(last[r]);
    sch.makespan = std::max(sch.makespan, busy[r]);
  }
  return sch;
}

}  // namespace

Schedule assign_trips(const Scenario& s, const std::vector<Trip>& trips, const CvrpMethodParams& p,
                      double max_makespan, bool* met) {
  const int k = static_cast<int>(trips.size()), m = s.fleet_size();
  const int all = std::min(m, k);
  auto last = choose_last_trips(s, trips, p.return_to_depot, p.fleet == CvrpFleet::kAll ? all : 0);
  Schedule sch = balance(s, trips, last);
  *met = true;
  if (max_makespan > 0.0 && sch.makespan > max_makespan) {
    // More robots shorten the makespan at a distance cost: take the fewest that meet it.
    int used = static_cast<int>(std::count_if(last.begin(), last.end(), [](int t) { return t >= 0; }));
    *met = false;
    for (++used; used <= all; ++used) {
      last = choose_last_trips(s, trips, p.return_to_depot, used);
      sch = balance(s, trips, last);
      if (sch.makespan <= max_makespan) {
        *met = true;
        break;
      }
    }
  }
  return sch;
}

Plan build_trip_plan(const Scenario& s, const std::vector<Trip>& trips, const Schedule& sch,
                     bool ret) {
  Plan plan;
  for (int r = 0; r < s.fleet_size(); ++r) {
    schedule::TimelineBuilder b(r, s.robots[r], s.speed, s.service_time, paths::metric_of(s));
    for (std::size_t i = 0; i < sch.trips_of[r].size(); ++i) {
      const Trip& t = trips[sch.trips_of[r][i]];
      b.travel(s.depot);
      b.service(ActionKind::kPickup, t.packages);
      for (int k : t.packages) {
        b.travel(s.goals[k]);
        b.service(ActionKind::kDeliver, {k});
      }
      if (ret && i + 1 == sch.trips_of[r].size()) b.travel(s.depot);
    }
    plan.timelines.push_back(b.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  return plan;
}

bool uses_general_form(const Scenario& s) {
  // Transfer points alone change nothing for a method without handoffs.
  for (const FeatureUse& use : find_features(s)) {
    if (use.feature != Feature::kTransferPoints) return true;
  }
  return false;
}

std::string cvrp_refusal(const Scenario& s) {
  for (int k = 1; k < s.packages(); ++k) {
    if (!(s.origin_of(k) == s.origin_of(0))) {
      return "cvrp needs one origin for every package: package " + std::to_string(k) +
             " starts at " + point_text(s.origin_of(k)) + ", package 0 at " +
             point_text(s.origin_of(0));
    }
  }
  if (s.has_limits() && uses_general_form(s)) {
    for (const FeatureUse& use : find_features(s)) {
      if (use.feature == Feature::kTransferPoints) continue;
      return "cvrp plans the general form only without zones, range or deadline: " + use.what;
    }
  }
  return "";
}

Plan plan_cvrp(const Scenario& s, const CvrpMethodParams& p) {
  if (uses_general_form(s)) return plan_cvrp_general(s, p);
  if (s.has_limits()) return plan_cvrp_within_limits(s, p);
  if (s.goals.empty()) {
    Plan plan;
    for (int r = 0; r < s.fleet_size(); ++r) plan.timelines.push_back({r, {}});
    plan.predicted = schedule::predict(s, plan.timelines);
    return plan;
  }
  const auto trips = solve_trips(s, p);
  bool met = true;
  const Schedule sch = assign_trips(s, trips, p, p.max_makespan, &met);
  Plan plan = build_trip_plan(s, trips, sch, p.return_to_depot);
  if (!met) {
    plan.status = PlanStatus::kInfeasible;
    plan.reason = makespan_reason(plan.predicted.makespan, p.max_makespan);
    plan.reason_kind = ReasonKind::kMakespan;
  }
  return plan;
}

std::string makespan_reason(double makespan, double max_makespan) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "even with every robot the makespan is %.1f s, more than max_makespan %.1f s",
                makespan, max_makespan);
  return buf;
}

}  // namespace relayfleet::baselines
