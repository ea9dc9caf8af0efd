#pragma once
// Internal to the pdp method (docs/pdp.md, "Routes"): one robot's route as a sequence of pickup
// and delivery stops, with the prefix loads and totals that let an insertion be priced and
// checked in constant time per position.

#include <vector>

#include "planner/pdp/problem.hpp"

namespace relayfleet::pdp {

struct Stop {
  int request = -1;
  bool pickup = true;  // false: the delivery (of a first leg: the drop at its hub)
  int leg = 0;         // 0: the whole request; 1: origin to hub; 2: hub to goal (relay's legs)
  int hub = -1;        // problem.hubs index of a leg's transfer point
};

/// True when the stop happens at its leg's hub: the drop of a first leg or the pickup of a
/// second one.
inline bool at_hub(const Stop& s) { return (s.leg == 1 && !s.pickup) || (s.leg == 2 && s.pickup); }

/// What an insertion places: a pickup and a delivery stop of one request (or of one of its
/// legs), the points they happen at and the size carried between them.
struct Carry {
  Stop pickup;
  Stop delivery;
  Vec2 from;  // m
  Vec2 to;    // m
  int size = 1;
};

/// The whole request r, origin to goal.
Carry whole(const Problem& problem, int request);
/// Leg 1 (origin to hub h) or leg 2 (hub h to goal) of request r.
Carry leg_of(const Problem& problem, int request, int leg, int hub);

struct Route {
  int robot = -1;
  std::vector<Stop> stops;
  // Caches set by refresh():
  std::vector<int> load;    // load[i]: size units on board after stop i
  std::vector<double> at;   // at[i]: m driven from the start to stop i
  std::vector<Vec2> point;  // point[i]: where stop i happens, m
  std::vector<double> leg;  // leg[i]: m from the stop before i (or the start) to stop i
  double distance = 0.0;    // m, start -> stops -> end (when the robot has one)
  double to_last = 0.0;     // m, start -> the last stop (no drive to the end)
  double duration = 0.0;    // s, end of the last stop's service
};

/// Where a stop happens (m).
Vec2 stop_point(const Problem& problem, Stop stop);

/// Recomputes the route's caches from its stops.
void refresh(const Problem& problem, Route* route);

/// An empty route for robot m, refreshed (its distance is the drive start -> end, if any).
Route empty_route(const Problem& problem, int robot);

/// True when the route keeps to its robot's range and the deadline (loads are kept by
/// construction).
bool within_limits(const Problem& problem, const Route& route);

/// The cheapest feasible way to put a request into a route: its pickup before stop `pickup_at`
/// and its delivery before stop `delivery_at` of the route as it is (delivery_at >= pickup_at;
/// equal means the delivery follows the pickup at once). `delta` is the added distance (m);
/// kUnlimited when no position keeps the capacity, the range and the deadline.
struct Insertion {
  double delta = kUnlimited;
  int pickup_at = -1;
  int delivery_at = -1;
};
Insertion best_insertion(const Problem& problem, const Route& route, int request);
/// The same for any carry (a whole request or one leg).
Insertion best_insertion(const Problem& problem, const Route& route, const Carry& carry);

/// Applies an insertion found by best_insertion and refreshes the route.
void insert_request(const Problem& problem, int request, const Insertion& at, Route* route);
void insert_carry(const Problem& problem, const Carry& carry, const Insertion& at, Route* route);

/// Takes a request out of the route (both its stops) and refreshes it; false when absent.
bool remove_request(const Problem& problem, int request, Route* route);

/// The distance (m) saved by taking each request of the route out, in the order of their
/// pickups: pairs (request, saving).
std::vector<std::pair<int, double>> removal_savings(const Problem& problem, const Route& route);

}  // namespace relayfleet::pdp
