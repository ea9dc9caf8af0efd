#pragma once
// Internal to the pdp method (docs/pdp.md): the scenario as pickup-and-delivery requests and
// vehicles, read once through the Scenario accessors, with which robots may serve which request
// and the nearest requests of each (the candidate lists of the search).

#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::pdp {

/// One package as a request: picked up at its origin, delivered at its goal. In a chain (the
/// relay method's seeds, docs/relay.md "Chains") a request is one leg of a package between two
/// of its stops, the origin, relay points and the goal, and waits for the leg before it.
struct Request {
  Vec2 pickup;              // m, origin_of(k), or the relay point the leg starts at
  Vec2 delivery;            // m, goal k, or the relay point the leg ends at
  int size = 1;             // capacity units
  std::vector<int> robots;  // robots that may serve it (zone, capacity, a direct trip within
                            // range and deadline), increasing
  int package = -1;         // the package it carries
  int after = -1;           // the request whose drop its pickup waits for (-1: none)
  int from_relay = -1;      // Problem::relay_points index it starts at (-1: the origin)
  int to_relay = -1;        // Problem::relay_points index it ends at (-1: the goal)
};

/// One robot as a vehicle.
struct Vehicle {
  Vec2 start;                 // m
  bool has_end = false;       // it must finish at `end`
  Vec2 end;                   // m
  int capacity = 1;           // size units
  double speed = 1.0;         // m/s
  double range = kUnlimited;  // m, route length including the drive to the end
};

struct Problem {
  std::vector<Request> requests;              // by package id
  std::vector<Vehicle> vehicles;              // by robot id
  double service_time = 0.0;                  // s, at every pickup and delivery
  double deadline = kUnlimited;               // s, every delivery by then
  std::vector<std::vector<int>> neighbours;   // neighbours[r]: the nearest requests, nearest first
  std::vector<std::vector<int>> near_robots;  // near_robots[r]: servable robots, nearest start
                                              // to the pickup first (at most a few)
  bool zoned = false;      // robots are confined to zones: a request only on the robots listed
  bool all_routes = true;  // small fleet: every servable robot is a candidate for every request
  // Transfer points (the relay method's legs, docs/relay.md "The leg search"); empty for pdp.
  // With them, which robots may be at each request's two points and at each hub, by size and
  // zone: may_pickup[r * M + m], may_deliver[r * M + m], may_hub[h * M + m] (M robots).
  std::vector<Vec2> hubs;  // m
  std::vector<char> may_pickup, may_deliver, may_hub;
  // A chain's fixed relay points (m), where one leg of a package ends and the next begins;
  // empty when every request is a whole package.
  std::vector<Vec2> relay_points;
  int packages = 0;  // packages of the scenario (requests may be more, in a chain)
  // The scenario's shortest paths around obstacles (docs/design.md §12); nullptr: straight lines.
  const paths::Metric* metric = nullptr;

  /// The travel distance from a to b (m): the straight line, or the path around obstacles.
  double dist(Vec2 a, Vec2 b) const {
    return metric == nullptr ? fast_distance(a, b) : metric->distance(a, b);
  }
};

/// Relatedness distance of two requests (m): pickup to pickup plus delivery to delivery.
double relatedness(const Problem& problem, int a, int b);

/// The problem of a scenario; `neighbour_count` nearest requests per request. With `hubs`, a
/// request may also be carried in two legs through one of them (the relay method).
Problem make_problem(const Scenario& scenario, int neighbour_count,
                     const std::vector<Vec2>& hubs = {});

/// The problem of `requests` (each with its pickup, delivery, size, package, and for a chain
/// its links and relay points) on the scenario's robots: which robots may serve each, the
/// transfer points `hubs`, and the candidate lists. make_problem is this with one request a
/// package.
Problem problem_of(const Scenario& scenario, std::vector<Request> requests,
                   std::vector<Vec2> relay_points, int neighbour_count,
                   const std::vector<Vec2>& hubs = {});

/// The detour (m) of request r through hub h: origin -> hub -> goal less origin -> goal.
double hub_detour(const Problem& problem, int request, int hub);

/// True when robot m may carry leg `leg` (1: origin to hub, 2: hub to goal) of request r through
/// hub h: its size fits and the robot's zone holds both of the leg's points. Range and the
/// deadline are the insertion's to check.
bool may_carry_leg(const Problem& problem, int request, int leg, int hub, int robot);

/// The distance (m) and last delivery time (s) of robot m serving request r alone, straight
/// from its start (through its end when it has one: the distance counts the drive there).
struct DirectTrip {
  double distance = 0.0;
  double delivered = 0.0;
};
DirectTrip direct_trip(const Problem& problem, int robot, int request);

}  // namespace relayfleet::pdp
