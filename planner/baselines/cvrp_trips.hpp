#pragma once
// Internal to the cvrp method (docs/cvrp.md): the trips the route solver gives, their
// assignment to robots, the repair under the operating limits and the timelines built from them.

#include <string>
#include <vector>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/paths.hpp"

namespace relayfleet::baselines {

struct Trip {
  std::vector<int> packages;  // visiting order; the longer depot leg is the last one
  double closed = 0.0;        // m, depot -> goals -> depot
  double saving = 0.0;        // m, the return leg an open (last) trip skips
  double duration = 0.0;      // s, as a closed trip: travel plus pickup and deliveries
};

struct Schedule {
  std::vector<std::vector<int>> trips_of;  // per robot, trip ids in execution order
  double makespan = 0.0;                   // s, estimated (end of the last delivery)
};

/// The trip through `packages` in that order or reversed, whichever ends on the longer depot leg.
Trip make_trip(const Scenario& scenario, std::vector<int> packages);

/// The scenario of a part of the fleet: the scenario's workspace, capacity, speed, service time,
/// seed and world name, with `depot`, the starts of `robots` (and their ranges when
/// `with_ranges`), `goals` and `deadline` (s). No zones.
Scenario part_scenario(const Scenario& scenario, Vec2 depot, const std::vector<int>& robots,
                       std::vector<Vec2> goals, bool with_ranges, double deadline);

/// The time limit of a route solve: params.time_limit, but no more than an even share of what the
/// clock has left when `solves` (>= 1) solves, this one included, are still to come; 0 = none.
double solve_time_limit(const CvrpMethodParams& params, int solves);

/// The time limit of the next of `solves` (>= 1) solves that share one call's limit: an even
/// share of what `call` has left (none without a limit on it), within the method's clock as
/// solve_time_limit has it.
double shared_solve_time_limit(const SearchClock& call, const CvrpMethodParams& params, int solves);

/// Closed routes from `depot` through `points` (point i demands demand[i] packages, each at most
/// `capacity`) by the route solver, each a list of point indices; empty when the solver ends
/// without a feasible solution (a small iteration budget can, with many points on one spot).
/// Distances are shortest paths through `metric` (paths::metric_of; nullptr: straight lines).
std::vector<std::vector<int>> solve_routes(Vec2 depot, const std::vector<Vec2>& points,
                                           const std::vector<int>& demand, int capacity,
                                           const CvrpMethodParams& params,
                                           const paths::Metric* metric);

/// Closed CVRP on the depot and every goal of the scenario, by the route solver.
/// Precondition: at least one goal.
std::vector<Trip> solve_trips(const Scenario& scenario, const CvrpMethodParams& params);

/// Robot -> its last trip (-1 = unused): as many robots as minimise the fleet distance, but at
/// least `used` (and at least one). By the assignment solver, and by sorting (the
/// same total: the costs are separable), which assign_trips uses for large fleets.
std::vector<int> choose_last_trips_by_assignment(const Scenario& scenario,
                                                 const std::vector<Trip>& trips, bool ret, int used);
std::vector<int> choose_last_trips_sorted(const Scenario& scenario, const std::vector<Trip>& trips,
                                          bool ret, int used);

/// Trips to robots: the distance-optimal last trips (every robot with fleet=all), the other trips
/// balanced over the robots used; while the makespan exceeds `max_makespan` (s, 0 = none) one
/// robot more. *met is false when even every robot cannot meet it (the last schedule tried is
/// returned).
Schedule assign_trips(const Scenario& scenario, const std::vector<Trip>& trips,
                      const CvrpMethodParams& params, double max_makespan, bool* met);

/// Every robot's timeline: to the depot, then its trips in order, the last one open unless `ret`.
Plan build_trip_plan(const Scenario& scenario, const std::vector<Trip>& trips,
                     const Schedule& schedule, bool ret);

/// The repair step (docs/cvrp.md, "Operating limits"): takes trips off robots whose range or the
/// deadline they break, then gives each to the robot that can take it within its range and the
/// deadline at the least extra distance, splitting a trip in two when no robot can take it whole.
/// Every robot of `scenario` may serve every trip (zones are dealt with before). Trips may be
/// appended to `trips`. Returns the packages no robot can take even alone, increasing.
std::vector<int> repair_schedule(const Scenario& scenario, bool ret, std::vector<Trip>* trips,
                                 Schedule* schedule);

/// The reason of a plan whose makespan (s) stays above max_makespan (s) with every robot.
std::string makespan_reason(double makespan, double max_makespan);

/// plan_cvrp for a one-origin scenario of the general form without operating limits (docs/cvrp.md,
/// "Mixed fleets and ends"): sizes, robot capacities and speeds, robot ends, no depot.
Plan plan_cvrp_general(const Scenario& scenario, const CvrpMethodParams& params);

/// plan_cvrp for a scenario with operating limits (docs/cvrp.md, "Operating limits").
Plan plan_cvrp_within_limits(const Scenario& scenario, const CvrpMethodParams& params);

}  // namespace relayfleet::baselines
