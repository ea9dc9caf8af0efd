#include "planner/vcst/relay_graph.hpp"
#include "planner/vcst/disjoint_sets.hpp"


#include <algorithm>
#include <cassert>
#include <numeric>
#include <tuple>
#include <utility>

namespace relayfleet::vcst {

namespace {

using Adjacency = std::vector<std::vector<int>>;

// Kruskal over the union. The union of shortest paths is usually already a tree; running
// Kruskal unconditionally handles the cyclic case and is a no-op otherwise.
Adjacency spanning_tree(const RelayGraph& g, std::vector<std::array<int, 2>> edges) {
  for (auto& e : edges) {
    assert(e[0] != e[1] && common_cell(g, e[0], e[1]) >= 0);
    if (e[0] > e[1]) std::swap(e[0], e[1]);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  struct Weighted {
    double cost;
    int u, v;
  };
  std::vector<Weighted> weighted;
  weighted.reserve(edges.size());
  for (const auto& e : edges) weighted.push_back({edge_cost(g, e[0], e[1]), e[0], e[1]});
  std::sort(weighted.begin(), weighted.end(), [](const Weighted& a, const Weighted& b) {
    return std::tie(a.cost, a.u, a.v) < std::tie(b.cost, b.u, b.v);
  });

  DisjointSets sets(g.size());
  Adjacency adjacency(g.size());
  for (const auto& e : weighted) {
    if (!sets.unite(e.u, e.v)) continue;
    adjacency[e.u].push_back(e.v);
    adjacency[e.v].push_back(e.u);
  }
  return adjacency;
}

// Removes non-terminal leaves until none is left; returns which nodes survive. A relay whose
// removal makes its neighbour a leaf queues that neighbour, so chains unwind in one pass.
std::vector<char> prune_steiner_leaves(const RelayGraph& g, const Adjacency& adjacency) {
  const int n = g.size();
  std::vector<int> degree(n);
  std::vector<char> alive(n, 0);
  std::vector<int> leaves;
  for (int v = 0; v < n; ++v) {
    degree[v] = static_cast<int>(adjacency[v].size());
    alive[v] = static_cast<char>(v < g.terminals || degree[v] > 0);
    if (g.is_relay(v) && degree[v] == 1) leaves.push_back(v);
  }
  while (!leaves.empty()) {
    const int v = leaves.back();
    leaves.pop_back();
    if (!alive[v]) continue;
    alive[v] = 0;
    for (int w : adjacency[v]) {
      if (!alive[w]) continue;
      if (--degree[w] <= 1 && g.is_relay(w)) leaves.push_back(w);
    }
  }
  return alive;
}

// Roots the pruned tree at the depot by BFS and counts goals per subtree in reverse BFS order.
Trunk root_trunk(const RelayGraph& g, const Adjacency& adjacency, const std::vector<char>& alive) {
  const int n = g.size();
  Trunk trunk;
  trunk.parent.assign(n, -1);
  trunk.in_tree.assign(n, 0);
  std::vector<int> order{0};
  trunk.in_tree[0] = 1;
  for (std::size_t head = 0; head < order.size(); ++head) {
    const int v = order[head];
    for (int w : adjacency[v]) {
      if (!alive[w] || trunk.in_tree[w]) continue;
      trunk.in_tree[w] = 1;
      trunk.parent[w] = v;
      order.push_back(w);
    }
  }
  std::vector<int> goals_below(n, 0);
  // Children before parents. (Reverse iterators, not std::ranges::reverse_view: clang 14, the
  // sanitizer build's compiler, cannot compile libstdc++ 12's views.)
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int v = *it;
    if (v >= 1 && v < g.terminals) ++goals_below[v];
    if (trunk.parent[v] >= 0) goals_below[trunk.parent[v]] += goals_below[v];
  }
  // Emitting by child id fixes the edge order independently of adjacency order.
  for (int v = 1; v < n; ++v) {
    if (!trunk.in_tree[v]) continue;
    trunk.edges.push_back({trunk.parent[v], v, goals_below[v]});
    trunk.cost += edge_cost(g, trunk.parent[v], v);
  }
  return trunk;
}

}  // namespace

int common_cell(const RelayGraph& g, int u, int v) {
  const auto& a = g.cells[u];
  const auto& b = g.cells[v];
  for (int c : a) {
    if (c >= 0 && (c == b[0] || c == b[1])) return c;
  }
  return -1;
}

double edge_cost(const RelayGraph& g, int u, int v) {
  const int relays = static_cast<int>(g.is_relay(u)) + static_cast<int>(g.is_relay(v));
  return distance(g.position[u], g.position[v]) / g.speed + g.relay_penalty * relays;
}

Trunk build_trunk(const RelayGraph& g, std::vector<std::array<int, 2>> union_edges) {
  const Adjacency adjacency = spanning_tree(g, std::move(union_edges));
  const std::vector<char> alive = prune_steiner_leaves(g, adjacency);
  Trunk trunk = root_trunk(g, adjacency, alive);
#ifndef NDEBUG
  for (int t = 0; t < g.terminals; ++t) assert(trunk.in_tree[t] && "terminals disconnected");
#endif
  return trunk;
}

}  // namespace relayfleet::vcst
