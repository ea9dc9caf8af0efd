#pragma once
// The relay method's structured plans (docs/relay.md, "Zone trees"): packages flow from the
// depot's zone through a tree of zones; each zone's robots route multi-trip from their entry
// (the depot, or handoff points on the edge shared with the parent zone) to their own goals and
// to the handoff points of the child zones' trips, by the CVRP engine.

#include <cstdint>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/core/search_clock.hpp"

namespace relayfleet::relay {

struct TreeOptions {
  std::uint64_t seed = 1;      // route solver seed
  long long iterations = 100;  // route solver iterations without improvement, per zone
  // s of route-solver wall time for the whole tree, shared evenly by the zones still to route;
  // 0 = what the clock has left (none without a clock or a limit on it).
  double time_limit = 0.0;
  SearchClock* clock = nullptr;  // the method's budget (docs/budgets.md), or null
  bool fleet_all = false;      // each zone gives every one of its robots a trip (shorter makespan)
  // < 0: one handoff point per tree edge, where the parent's path meets the shared edge.
  // >= 0: each child trip picks its own point on the shared edge, minimising its closed tour
  // plus this weight times the parent's round trip share (2 |h - a| n / C) to reach it.
  double handoff_weight = -1.0;
  // m: with handoff_weight >= 0, handoff points keep this far from the zones' edges that meet
  // their shared edge at its ends (handoff_span): kHandoffClearance on the scenario's zones,
  // where solid robots stand beside them; 0 (the whole edge) on virtual zones, which bind no one.
  double handoff_clearance = 0.0;
  // True: trips a robot cannot take within its range go to another of the zone's robots, or are
  // left unserved. False: ranges are ignored (to measure how much each robot would need).
  bool respect_range = true;
  // True: a zone may also be entered from neighbours other than its tree parent, for its own
  // goals that are nearer the depot that way (side entries, docs/relay.md).
  bool side_entries = false;
};

/// The zone tree's plan for `zones` (convex, covering the depot and the goals, robots listed per
/// zone; real zones of the scenario or virtual ones). Packages no zone tree can serve (goals in
/// zones cut off from the depot, or beyond every robot's range inside its zone) are left out and
/// listed in Plan::unserved with status kInfeasible; the limits are not otherwise checked here.
Plan plan_zone_tree(const Scenario& scenario, const std::vector<Zone>& zones,
                    const TreeOptions& options);

}  // namespace relayfleet::relay
