#pragma once
// Internal to the relay method (docs/relay.md, "The leg search"): requests carried whole or in
// two legs through a hub, on the routes of the pdp method's solution. What the leg search adds
// to pdp's routes: the timing across robots (a second leg's pickup waits for its first leg's
// drop; routes that wait on each other in a cycle have no schedule), the cheapest way to insert
// a request whole or split, and a direct plan read back as a solution to start from.

#include <optional>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/pdp/solution.hpp"

namespace relayfleet::relay {

/// True when the routes have a schedule: every second leg's pickup can wait for its first leg's
/// drop without robots waiting on each other in a cycle, and, under a deadline, every route's
/// last stop ends by it (waits included); no request has both legs on one route (a robot does
/// not hand a package to itself); and each robot stops at each hub at most once (one visit with
/// any number of drops and pickups), as in the PDPT model (Rais et al. 2014), so that plans
/// compare with its published optima. In a chain (docs/relay.md, "Chains") a leg's pickup also
/// waits for the drop of the leg before it, and no package passes one hub twice. Range and
/// capacity are the routes' own.
bool timed_ok(const pdp::Problem& problem, const pdp::Solution& solution);

/// How to put one request into a solution: whole into route `first`, or in two legs through
/// `hub`, the first into route `first` and the second into route `second`.
struct Placement {
  double delta = kUnlimited;  // m, added distance
  int first = -1;
  pdp::Insertion first_at;
  int second = -1;  // -1: carried whole
  pdp::Insertion second_at;
  int hub = -1;
};

/// Hubs tried for each request: the few with the smallest detour origin -> hub -> goal.
std::vector<std::vector<int>> near_hubs(const pdp::Problem& problem, int count);

/// The placements of request r (not in the solution), cheapest first: whole into each candidate
/// route, and through each hub of `hubs[r]` into two different candidate routes. Each keeps the
/// capacity, range and (without waits) the deadline of its route; timing across routes is not
/// checked here. At most `keep` are returned. With `split_only`, only the splits.
std::vector<Placement> placements(const pdp::Problem& problem, const pdp::Solution& solution,
                                  int request, const std::vector<int>& hubs, int keep,
                                  bool split_only = false);

/// Applies a placement (r must be left out, and is then no longer listed so).
void apply(const pdp::Problem& problem, int request, const Placement& at,
           pdp::Solution* solution);

/// Inserts request r by the cheapest of its placements that keeps timed_ok (at most `tries`
/// tried); false, and nothing changes, when none does. With `rng`, each placement but the last
/// is skipped with chance `blink` (diversity, as pdp's recreate blinks).
bool insert_timed(const pdp::Problem& problem, int request, const std::vector<int>& hubs,
                  int tries, pdp::Solution* solution, cvrp::Rng* rng = nullptr,
                  double blink = 0.0, bool split_only = false);

/// A plan as a solution of `problem`: every robot's pickups and deliveries in order, a deposit
/// and pickup at a relay read as two legs when the relay is one of the problem's hubs. Nothing
/// when the plan does something else (a package relayed elsewhere or more than once), serves a
/// package twice, or leaves one out.
std::optional<pdp::Solution> solution_of(const pdp::Problem& problem, const Plan& plan);

/// A plan read as chains (docs/relay.md, "Chains"): each leg a package is carried, from a pickup
/// to the next deposit or delivery, one request, linked to the leg before it; the plan's relays
/// the problem's relay points, kept where they are; `hubs` the transfer points where a leg may
/// still be split. A package the plan leaves out is one request left out. Nothing when the plan
/// carries a package in legs that do not form one chain from its origin to its goal.
struct Chains {
  pdp::Problem problem;
  pdp::Solution solution;
};
std::optional<Chains> chains_of(const Scenario& scenario, const Plan& plan, int neighbour_count,
                                const std::vector<Vec2>& hubs);

}  // namespace relayfleet::relay
