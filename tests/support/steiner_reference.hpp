#pragma once
// Test oracle: the metric-closure/MST Steiner heuristic (docs/design.md §3.5) by brute force, the
// yardstick the library's steiner_trunk is checked against. O(V^2) memory and O(T V^2 log V) time
// for T terminals and V nodes; small inputs only.

#include "planner/vcst/relay_graph.hpp"

namespace relayfleet::testing {

/// Dijkstra from every terminal on the explicit graph, MST of the closure, union of expanded
/// shortest paths, then the library's build_trunk (MST of the union, pruning of non-terminal
/// leaves, flows). Preconditions as for vcst::steiner_trunk.
vcst::Trunk steiner_trunk_reference(const vcst::RelayGraph& g);

}  // namespace relayfleet::testing
