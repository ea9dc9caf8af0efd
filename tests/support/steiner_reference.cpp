#include "tests/support/steiner_reference.hpp"

#include <array>
#include <cassert>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace relayfleet::testing {

using vcst::build_trunk;
using vcst::common_cell;
using vcst::edge_cost;
using vcst::RelayGraph;
using vcst::Trunk;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Neighbour {
  int node;
  double cost;  // s
};

// Every edge of the graph, materialised; neighbours in increasing id order.
std::vector<std::vector<Neighbour>> build_adjacency(const RelayGraph& g) {
  const int n = g.size();
  std::vector<std::vector<Neighbour>> adjacency(n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (u != v && common_cell(g, u, v) >= 0) adjacency[u].push_back({v, edge_cost(g, u, v)});
    }
  }
  return adjacency;
}

struct ShortestPaths {
  std::vector<double> dist;  // s
  std::vector<int> pred;     // -1 for the source and unreachable nodes
};

// Dijkstra with priority (dist, id) and strict improvement only, so the predecessor is the
// first settled node that attains the distance: deterministic for a given graph.
ShortestPaths run_dijkstra(const std::vector<std::vector<Neighbour>>& adjacency, int source) {
  const int n = static_cast<int>(adjacency.size());
  ShortestPaths sp{std::vector<double>(n, kInf), std::vector<int>(n, -1)};
  std::vector<char> settled(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  sp.dist[source] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const int u = queue.top().second;
    queue.pop();
    if (settled[u]) continue;
    settled[u] = 1;
    for (const Neighbour& e : adjacency[u]) {
      const double d = sp.dist[u] + e.cost;
      if (settled[e.node] || d >= sp.dist[e.node]) continue;
      sp.dist[e.node] = d;
      sp.pred[e.node] = u;
      queue.push({d, e.node});
    }
  }
  return sp;
}

// Prim on the metric closure; the next terminal is the one with the smallest (key, id).
// Returns the parent of each terminal in the closure MST, -1 for terminal 0.
std::vector<int> closure_mst(const std::vector<ShortestPaths>& from_terminal) {
  const int t = static_cast<int>(from_terminal.size());
  std::vector<double> key(t, kInf);
  std::vector<int> parent(t, -1);
  std::vector<char> done(t, 0);
  key[0] = 0.0;
  for (int step = 0; step < t; ++step) {
    int best = -1;
    for (int v = 0; v < t; ++v) {
      if (!done[v] && (best < 0 || key[v] < key[best])) best = v;
    }
    done[best] = 1;
    for (int v = 0; v < t; ++v) {
      const double d = from_terminal[best].dist[v];
      if (!done[v] && d < key[v]) {
        key[v] = d;
        parent[v] = best;
      }
    }
  }
  return parent;
}

}  // namespace

Trunk steiner_trunk_reference(const RelayGraph& g) {
  const auto adjacency = build_adjacency(g);
  std::vector<ShortestPaths> from_terminal;
  from_terminal.reserve(g.terminals);
  for (int s = 0; s < g.terminals; ++s) from_terminal.push_back(run_dijkstra(adjacency, s));

  // Expand each closure-MST edge (s, t) into the shortest s-t path found from s.
  const std::vector<int> mst_parent = closure_mst(from_terminal);
  std::vector<std::array<int, 2>> union_edges;
  for (int t = 1; t < g.terminals; ++t) {
    const int s = mst_parent[t];
    assert(s >= 0 && "terminals disconnected");
    const std::vector<int>& pred = from_terminal[s].pred;
    for (int v = t; v != s; v = pred[v]) union_edges.push_back({pred[v], v});
  }
  return build_trunk(g, std::move(union_edges));
}

}  // namespace relayfleet::testing
