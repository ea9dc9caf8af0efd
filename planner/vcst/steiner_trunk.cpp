// Metric-closure/MST Steiner heuristic in near-linear time (docs/design.md §3.5), after
// K. Mehlhorn, "A faster approximation algorithm for the Steiner problem in graphs", IPL 27
// (1988): one multi-source Dijkstra splits the nodes into regions of their nearest terminal; an
// MST of the region-bridging graph G1' is an MST of the metric closure, so expanding its edges
// yields the same trunk as the brute-force oracle (tests/support/steiner_reference.cpp). The
// within-cell cliques are never materialised.

#include <algorithm>
#include <cassert>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/vcst/relay_graph.hpp"
#include "planner/vcst/disjoint_sets.hpp"

namespace relayfleet::vcst {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The nodes of each cell, split by kind, in increasing id order.
struct CellMembers {
  std::vector<std::vector<int>> terminals;
  std::vector<std::vector<int>> relays;
};

CellMembers list_members(const RelayGraph& g) {
  CellMembers m{std::vector<std::vector<int>>(g.num_cells),
                std::vector<std::vector<int>>(g.num_cells)};
  for (int v = 0; v < g.size(); ++v) {
    for (int c : g.cells[v]) {
      if (c < 0) continue;
      assert(c < g.num_cells);
      (g.is_relay(v) ? m.relays : m.terminals)[c].push_back(v);
    }
  }
  return m;
}

// Graph Voronoi regions: each node's nearest terminal (its base), the distance to it and the
// predecessor on that shortest path. Terminals are their own base at distance 0.
struct Regions {
  std::vector<double> dist;  // s
  std::vector<int> base;     // -1 when unreachable from every terminal
  std::vector<int> pred;     // -1 for terminals and unreachable nodes
};

// Multi-source Dijkstra over the relays only: all terminals sit at distance 0, so a terminal
// neighbour never improves, and relaxing a terminal means seeding the relays of its cell.
Regions grow_regions(const RelayGraph& g, const CellMembers& m) {
  const int n = g.size();
  Regions r{std::vector<double>(n, kInf), std::vector<int>(n, -1), std::vector<int>(n, -1)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int t = 0; t < g.terminals; ++t) {
    r.dist[t] = 0.0;
    r.base[t] = t;
  }
  for (int v = g.terminals; v < n; ++v) {
    for (int c : g.cells[v]) {
      for (int t : m.terminals[c]) {
        const double d = edge_cost(g, t, v);
        if (d >= r.dist[v]) continue;
        r.dist[v] = d;
        r.base[v] = r.pred[v] = t;
      }
    }
    if (r.base[v] >= 0) queue.push({r.dist[v], v});
  }
  std::vector<char> settled(n, 0);
  while (!queue.empty()) {
    const int u = queue.top().second;
    queue.pop();
    if (settled[u]) continue;
    settled[u] = 1;
    for (int c : g.cells[u]) {
      for (int w : m.relays[c]) {
        if (w == u || settled[w]) continue;
        const double d = r.dist[u] + edge_cost(g, u, w);
        if (d >= r.dist[w]) continue;
        r.dist[w] = d;
        r.base[w] = r.base[u];
        r.pred[w] = u;
        queue.push({d, w});
      }
    }
  }
  return r;
}

// An edge of G1' between regions s < t, witnessed by the graph edge (u, v), u in s, v in t.
struct Bridge {
  double weight;  // s, d(u) + c(u, v) + d(v)
  int s, t, u, v;
};

void add_bridge(const Regions& r, double cost, int u, int v, std::vector<Bridge>* out) {
  if (r.base[u] < 0 || r.base[v] < 0 || r.base[u] == r.base[v]) return;
  if (r.base[u] > r.base[v]) std::swap(u, v);
  out->push_back({r.dist[u] + cost + r.dist[v], r.base[u], r.base[v], u, v});
}

// Euclidean MST of the points as index pairs: Prim in O(k^2), one pass per step that both
// lowers the keys and picks the next point. The points still outside the tree are kept packed
// (swap-removal over parallel arrays) so the pass streams through memory; cells can be large.
std::vector<std::array<int, 2>> euclidean_mst(const std::vector<Vec2>& points) {
  std::size_t size = points.size();
  std::vector<double> x(size), y(size), key(size, kInf);  // m, m, m^2 to the tree
  std::vector<int> id(size), from(size, -1);
  for (std::size_t i = 0; i < size; ++i) {
    x[i] = points[i].x;
    y[i] = points[i].y;
    id[i] = static_cast<int>(i);
  }
  std::vector<std::array<int, 2>> mst;
  for (std::size_t at = 0; size > 1;) {
    // Move the point joining the tree out of the packed range.
    const int current = id[at];
    const double cx = x[at], cy = y[at];
    --size;
    x[at] = x[size];
    y[at] = y[size];
    key[at] = key[size];
    id[at] = id[size];
    from[at] = from[size];
    // Written so the compiler can use conditional moves: the branches are unpredictable.
    std::size_t next = 0;
    double best = kInf;
    for (std::size_t i = 0; i < size; ++i) {
      const double d = (x[i] - cx) * (x[i] - cx) + (y[i] - cy) * (y[i] - cy);
      const bool closer = d < key[i];
      from[i] = closer ? current : from[i];
      key[i] = closer ? d : key[i];
      next = key[i] < best ? i : next;
      best = std::min(best, key[i]);
    }
    mst.push_back({from[next], id[next]});
    at = next;
  }
  return mst;
}

// Terminal pairs of a cell form a clique of bridges weighing exactly c(u, v). By the cycle
// property only the cell's Euclidean MST edges can enter the MST of G1', so only those are added.
void add_terminal_bridges(const RelayGraph& g, const CellMembers& m, const Regions& r,
                          std::vector<Bridge>* out) {
  std::vector<Vec2> points;
  for (const std::vector<int>& nodes : m.terminals) {
    points.clear();
    for (int v : nodes) points.push_back(g.position[v]);
    for (const auto& [a, b] : euclidean_mst(points)) {
      add_bridge(r, edge_cost(g, nodes[a], nodes[b]), nodes[a], nodes[b], out);
    }
  }
}

// Bridges with a relay endpoint: relay-terminal and relay-relay pairs of each of its cells. A
// relay-terminal bridge (v, t) with the base b of v in t's cell is skipped: the direct bridge
// (b, t) weighs |b - t| / speed <= d(v) + c(v, t) (triangle inequality, penalty >= 0), and it or,
// when it is not a cell-EMST edge, the lighter EMST path from b to t closes a cycle on which
// (b, t) via v is the heaviest edge. This halves the bridges, which dominate the running time.
void add_relay_bridges(const RelayGraph& g, const CellMembers& m, const Regions& r,
                       std::vector<Bridge>* out) {
  for (int v = g.terminals; v < g.size(); ++v) {
    if (r.base[v] < 0) continue;
    for (int c : g.cells[v]) {
      if (g.cells[r.base[v]][0] != c) {
        for (int t : m.terminals[c]) add_bridge(r, edge_cost(g, v, t), v, t, out);
      }
      for (int w : m.relays[c]) {
        if (w > v && r.base[w] != r.base[v]) add_bridge(r, edge_cost(g, v, w), v, w, out);
      }
    }
  }
}

// Kruskal on G1' with ties broken by (weight, s, t, u, v).
std::vector<Bridge> select_mst(int terminals, std::vector<Bridge> bridges) {
  std::sort(bridges.begin(), bridges.end(), [](const Bridge& a, const Bridge& b) {
    return std::tie(a.weight, a.s, a.t, a.u, a.v) < std::tie(b.weight, b.s, b.t, b.u, b.v);
  });
  DisjointSets sets(terminals);
  std::vector<Bridge> mst;
  for (const Bridge& b : bridges) {
    if (static_cast<int>(mst.size()) + 1 == terminals) break;
    if (sets.unite(b.s, b.t)) mst.push_back(b);
  }
  return mst;
}

// Appends the edges of the path from v back to its base. Paths to a base form a tree, so once
// a node's predecessor edge is in the union, so is the rest of its path: stop there.
void append_path_to_base(const Regions& r, int v, std::vector<char>* added,
                         std::vector<std::array<int, 2>>* union_edges) {
  for (; r.pred[v] >= 0 && !(*added)[v]; v = r.pred[v]) {
    (*added)[v] = 1;
    union_edges->push_back({r.pred[v], v});
  }
}

}  // namespace

Trunk steiner_trunk(const RelayGraph& g) {
  const CellMembers members = list_members(g);
  const Regions regions = grow_regions(g, members);
  std::vector<Bridge> bridges;
  add_terminal_bridges(g, members, regions, &bridges);
  add_relay_bridges(g, members, regions, &bridges);
  const std::vector<Bridge> mst = select_mst(g.terminals, std::move(bridges));
  assert(static_cast<int>(mst.size()) + 1 == g.terminals && "terminals disconnected");

  // Each MST edge (s, t) expands to path(s..u) + (u, v) + path(v..t).
  std::vector<std::array<int, 2>> union_edges;
  std::vector<char> added(g.size(), 0);
  for (const Bridge& b : mst) {
    union_edges.push_back({b.u, b.v});
    append_path_to_base(regions, b.u, &added, &union_edges);
    append_path_to_base(regions, b.v, &added, &union_edges);
  }
  return build_trunk(g, std::move(union_edges));
}

}  // namespace relayfleet::vcst
