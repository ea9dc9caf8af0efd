#pragma once
// Stage 2 of VCST-RCP (docs/design.md §3.7–3.8): roles, batches, tours and asynchronous relay
// timing, compiled into one timeline per robot.

#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/vcst/relay_graph.hpp"

namespace relayfleet::vcst {

struct Stage2Params {
  bool improve_tours = false;  // 2-opt and Or-opt after the MST-preorder (tour=2opt)
};

/// Timelines for every robot (indexed by robot) realising the trunk's flows: the robot of
/// each edge's cell carries it; packages are batched (<= C) per entry point in the trunk's
/// DFS order; entries are served nearest the depot first; relay pickups wait for every
/// package of their batch. cell_robot[c] is the robot serving cell c.
std::vector<Timeline> build_timelines(const Scenario& scenario, const RelayGraph& graph,
                                      const Trunk& trunk, const std::vector<int>& cell_robot,
                                      const Stage2Params& params);

}  // namespace relayfleet::vcst
