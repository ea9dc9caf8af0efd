#pragma once
// The Voronoi-constrained graph and its Steiner trunk (docs/design.md §3.4–3.6).

#include <array>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::vcst {

/// V = {S} ∪ G ∪ Q. Node 0 is the depot, 1..N the goals of packages 0..N-1, N+1+r relay r.
/// Two nodes are joined iff they belong to a common cell; the depot and each goal belong to
/// one cell, a relay to its two. Edges are implicit (a cell's nodes form a clique).
struct RelayGraph {
  std::vector<Vec2> position;            // m, per node
  std::vector<std::array<int, 2>> cells; // per node: {cell, -1} for terminals, {i, j} for relays
  int terminals = 1;                     // N + 1: nodes 0..N are terminals
  int num_cells = 0;                     // generators
  double speed = 1.0;                    // m/s
  double relay_penalty = 0.0;            // s, lambda_svc * T_s / 2 added per relay endpoint

  int size() const { return static_cast<int>(position.size()); }
  bool is_relay(int v) const { return v >= terminals; }
};

/// The cell both nodes belong to, or -1 when they share none (no edge). Two distinct relays
/// share at most one cell.
int common_cell(const RelayGraph& g, int u, int v);

/// c(u, w) = |u - w| / v + lambda_svc * sigma(u, w) (s). Precondition: common_cell >= 0.
double edge_cost(const RelayGraph& g, int u, int v);

/// A Steiner trunk rooted at the depot: a tree over graph nodes containing every terminal.
struct Trunk {
  std::vector<int> parent;          // per node: parent in the tree, -1 for the root and for
                                    // nodes not in the tree
  std::vector<char> in_tree;        // per node
  std::vector<TrunkEdge> edges;     // parent -> child, flow = goals in the child's subtree
  double cost = 0.0;                // s, sum of edge_cost over the edges
};

/// The shared last step of both heuristics (docs/design.md §3.5–3.6): from the union of expanded
/// shortest paths (graph edges {u, v}, duplicates allowed), takes its minimum spanning tree
/// (Kruskal, ties by cost then ids), drops non-terminal leaves until none is left, roots the
/// tree at the depot and sets flow = goals in the child's subtree. Edges come sorted by child.
/// Precondition: every edge joins nodes with a common cell; the union connects all terminals.
Trunk build_trunk(const RelayGraph& g, std::vector<std::array<int, 2>> union_edges);

/// The metric-closure/MST heuristic (docs/design.md §3.5) in near-linear time (Mehlhorn's
/// construction on the implicit graph); it gives the same trunk as the brute-force oracle in
/// tests/support/steiner_reference.hpp (tested on random instances). Time O((N + R * cell size)
/// log N + sum over cells of n_c^2) for R relays and n_c terminals in cell c. Preconditions:
/// speed > 0, relay_penalty >= 0, the graph connects all terminals (asserted).
Trunk steiner_trunk(const RelayGraph& g);

}  // namespace relayfleet::vcst
