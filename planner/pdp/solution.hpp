#pragma once
// Internal to the pdp method (docs/pdp.md): a solution (one route per robot, the requests left
// out) and the moves on it that the search shares: inserting a request at its cheapest feasible
// place among its candidate routes, taking it out again, and the local search.

#include <vector>

#include "planner/cvrp/random.hpp"
#include "planner/pdp/problem.hpp"
#include "planner/pdp/route.hpp"

namespace relayfleet::pdp {

using cvrp::Rng;

struct Solution {
  std::vector<Route> routes;    // routes[m] is robot m's
  std::vector<int> route_of;    // route_of[r]: the robot serving request r (its first leg when
                                // it is carried in two), -1 = left out
  std::vector<int> second_of;   // second_of[r]: the robot carrying r's second leg, -1 = none
                                // (r is carried whole); empty when no request can be split
  std::vector<int> unassigned;  // requests left out, in no particular order
  double distance = 0.0;        // m, sum of the routes' distances
};

/// Every route empty, every request left out.
Solution empty_solution(const Problem& problem);

/// True when a is better: fewer requests left out, then a shorter distance (by more than 1e-9 m).
bool better(const Solution& a, const Solution& b);

/// The robots whose routes are tried for request r: every servable robot in a small fleet, else
/// the routes of its nearest requests and the robots starting nearest, each servable.
void candidate_robots(const Problem& problem, const Solution& solution, int request,
                      std::vector<int>* robots);

/// Inserts request r at its cheapest feasible place among its candidate routes (all servable
/// routes when none of those has room); false, and r is listed as left out, when none has.
/// `blink` is the chance of skipping a candidate route (0 = none), for diversity.
bool insert_best(const Problem& problem, int request, double blink, Rng& rng, Solution* solution);

/// Takes request r out of its route (both routes when it is carried in two legs) and lists it
/// as left out.
void remove(const Problem& problem, int request, Solution* solution);

/// True when request r is carried in two legs.
bool is_split(const Solution& solution, int request);

/// Records that `stop` is now on robot m's route (route_of or second_of).
void assign_stop(const Stop& stop, int robot, Solution* solution);

/// Sums the routes' distances into solution->distance.
void update_distance(Solution* solution);

/// One pass of local search over `requests`: relocate each request (its pickup and delivery
/// together) to its cheapest place within or between routes, which also covers moving one of its
/// stops alone within its route, then exchange it with a near request of another route; a move
/// is taken when it shortens the plan by more than 1e-9 m and keeps every limit. Requests carried
/// in two legs are not moved (the relay method's leg search moves those); the routes' timing
/// across robots is the caller's to check when some are.
void local_search(const Problem& problem, const std::vector<int>& requests, Rng& rng,
                  Solution* solution);

}  // namespace relayfleet::pdp
