#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "planner/vcst/relay_graph.hpp"
#include "tests/support/steiner_reference.hpp"

using relayfleet::TrunkEdge;
using relayfleet::Vec2;
using relayfleet::testing::steiner_trunk_reference;
using relayfleet::vcst::build_trunk;
using relayfleet::vcst::common_cell;
using relayfleet::vcst::edge_cost;
using relayfleet::vcst::RelayGraph;
using relayfleet::vcst::steiner_trunk;
using relayfleet::vcst::Trunk;

namespace {

struct InstanceSpec {
  int goals = 10;
  int cells = 4;
  double relay_penalty = 0.0;  // s
  double speed = 1.0;          // m/s
  bool confined = false;       // terminals only in a random half of the cells
  bool scattered = false;      // relays anywhere in the square, not near their cells
};

Vec2 random_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 100.0);
  const double x = u(rng);
  return {x, u(rng)};
}

int nearest(const std::vector<Vec2>& generators, Vec2 p) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(generators.size()); ++i) {
    if (distance(generators[i], p) < distance(generators[best], p)) best = i;
  }
  return best;
}

// A terminal in an allowed cell, by rejection; after many misses, next to its generator.
Vec2 sample_terminal(std::mt19937_64& rng, const std::vector<Vec2>& generators,
                     const std::vector<char>& allowed) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 p = random_point(rng);
    if (allowed[nearest(generators, p)]) return p;
  }
  const int c = static_cast<int>(std::find(allowed.begin(), allowed.end(), 1) - allowed.begin());
  return generators[c] + 1e-3 * random_point(rng);
}

// Cells of Voronoi generators; a relay for every Gabriel pair (no generator is closer to the
// pair's midpoint than the pair), which keeps the cell adjacency connected.
RelayGraph make_instance(std::mt19937_64& rng, const InstanceSpec& spec) {
  std::vector<Vec2> generators(spec.cells);
  for (Vec2& p : generators) p = random_point(rng);
  std::vector<char> allowed(spec.cells, 1);
  if (spec.confined) {
    for (int c = 1; c < spec.cells; ++c) allowed[c] = static_cast<char>(rng() % 2);
  }
  RelayGraph g;
  g.terminals = spec.goals + 1;
  g.num_cells = spec.cells;
  g.speed = spec.speed;
  g.relay_penalty = spec.relay_penalty;
  for (int v = 0; v < g.terminals; ++v) {
    const Vec2 p = sample_terminal(rng, generators, allowed);
    g.position.push_back(p);
    g.cells.push_back({nearest(generators, p), -1});
  }
  std::uniform_real_distribution<double> jitter(-2.0, 2.0);
  for (int i = 0; i < spec.cells; ++i) {
    for (int j = i + 1; j < spec.cells; ++j) {
      const Vec2 mid = 0.5 * (generators[i] + generators[j]);
      const double r = distance(mid, generators[i]);
      bool gabriel = true;
      for (int k = 0; k < spec.cells; ++k) {
        if (k != i && k != j && distance(mid, generators[k]) < r) gabriel = false;
      }
      if (!gabriel) continue;
      const double dx = jitter(rng);
      g.position.push_back(spec.scattered ? random_point(rng) : mid + Vec2{dx, jitter(rng)});
      g.cells.push_back({i, j});
    }
  }
  return g;
}

bool cells_connected(const RelayGraph& g) {
  std::vector<int> label(g.num_cells);
  for (int c = 0; c < g.num_cells; ++c) label[c] = c;
  // Relabel to the minimum over relay links until stable; instances are small.
  for (bool changed = true; changed;) {
    changed = false;
    for (int v = g.terminals; v < g.size(); ++v) {
      const int m = std::min(label[g.cells[v][0]], label[g.cells[v][1]]);
      for (int c : g.cells[v]) {
        if (label[c] == m) continue;
        label[c] = m;
        changed = true;
      }
    }
  }
  return std::all_of(label.begin(), label.end(), [](int l) { return l == 0; });
}

// Every structural promise of a trunk (docs/design.md §3.5–3.6).
void check_trunk(const RelayGraph& g, const Trunk& trunk) {
  const int n = g.size();
  REQUIRE(static_cast<int>(trunk.parent.size()) == n);
  REQUIRE(static_cast<int>(trunk.in_tree.size()) == n);
  REQUIRE(trunk.parent[0] == -1);
  int nodes = 0;
  for (int v = 0; v < n; ++v) nodes += trunk.in_tree[v] ? 1 : 0;
  REQUIRE(static_cast<int>(trunk.edges.size()) == nodes - 1);
  for (int t = 0; t < g.terminals; ++t) REQUIRE(trunk.in_tree[t]);

  std::vector<int> in_flow(n, 0), out_flow(n, 0), children(n, 0);
  double cost = 0.0;
  for (const TrunkEdge& e : trunk.edges) {
    REQUIRE(trunk.in_tree[e.from]);
    REQUIRE(trunk.in_tree[e.to]);
    REQUIRE(trunk.parent[e.to] == e.from);
    REQUIRE(common_cell(g, e.from, e.to) >= 0);
    REQUIRE(e.flow >= 1);
    in_flow[e.to] += e.flow;
    out_flow[e.from] += e.flow;
    ++children[e.from];
    cost += edge_cost(g, e.from, e.to);
  }
  REQUIRE(trunk.cost == Approx(cost).epsilon(1e-12));
  REQUIRE(out_flow[0] == g.terminals - 1);
  for (int v = 0; v < n; ++v) {
    if (!trunk.in_tree[v]) {
      REQUIRE(trunk.parent[v] == -1);
      continue;
    }
    // Parent pointers reach the root without a cycle.
    int u = v, steps = 0;
    for (; u != 0 && steps <= n; ++steps) u = trunk.parent[u];
    REQUIRE(u == 0);
    if (v == 0) continue;
    const int goal = v < g.terminals ? 1 : 0;
    REQUIRE(in_flow[v] == out_flow[v] + goal);
    if (children[v] == 0) REQUIRE(v < g.terminals);
  }
}

std::vector<std::tuple<int, int, int>> edge_list(const Trunk& trunk) {
  std::vector<std::tuple<int, int, int>> edges;
  for (const TrunkEdge& e : trunk.edges) edges.emplace_back(e.from, e.to, e.flow);
  std::sort(edges.begin(), edges.end());
  return edges;
}

// A graph whose nodes all lie in cell 0 (no relays).
RelayGraph one_cell(const std::vector<Vec2>& terminals, double speed) {
  RelayGraph g;
  g.position = terminals;
  g.cells.assign(terminals.size(), {0, -1});
  g.terminals = static_cast<int>(terminals.size());
  g.num_cells = 1;
  g.speed = speed;
  return g;
}

// Prim on the complete Euclidean graph, m.
double euclidean_mst_length(const std::vector<Vec2>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  key[0] = 0.0;
  double total = 0.0;
  for (int step = 0; step < n; ++step) {
    int best = -1;
    for (int i = 0; i < n; ++i) {
      if (!done[i] && (best < 0 || key[i] < key[best])) best = i;
    }
    done[best] = 1;
    total += key[best];
    for (int i = 0; i < n; ++i) key[i] = std::min(key[i], distance(points[i], points[best]));
  }
  return total;
}

// Cells 0-1-2-3 in a row, 10 m wide, one relay on each shared boundary; the depot in cell 0,
// all goals clustered in cell 3, so every package must cross all three relays.
RelayGraph make_chain(std::mt19937_64& rng, int goals, double relay_penalty) {
  RelayGraph g;
  g.terminals = goals + 1;
  g.num_cells = 4;
  g.relay_penalty = relay_penalty;
  g.position.push_back({5.0, 5.0});
  g.cells.push_back({0, -1});
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < goals; ++k) {
    const double dx = u(rng);
    g.position.push_back({35.0 + dx, 5.0 + u(rng)});
    g.cells.push_back({3, -1});
  }
  for (int c = 0; c < 3; ++c) {
    g.position.push_back({10.0 * (c + 1), 5.0 + u(rng)});
    g.cells.push_back({c, c + 1});
  }
  return g;
}

}  // namespace

TEST_CASE("steiner: common_cell and edge_cost follow cell membership", "[vcst]") {
  RelayGraph g;
  g.position = {{0, 0}, {3, 4}, {10, 0}, {5, 0}, {7, 7}};
  g.cells = {{0, -1}, {0, -1}, {1, -1}, {0, 1}, {1, 2}};
  g.terminals = 3;
  g.num_cells = 3;
  g.speed = 2.0;
  g.relay_penalty = 0.5;
  CHECK(common_cell(g, 0, 1) == 0);
  CHECK(common_cell(g, 0, 2) == -1);
  CHECK(common_cell(g, 3, 2) == 1);
  CHECK(common_cell(g, 3, 4) == 1);
  CHECK(common_cell(g, 0, 4) == -1);
  CHECK(edge_cost(g, 0, 1) == Approx(2.5));
  CHECK(edge_cost(g, 0, 3) == Approx(2.5 + 0.5));
  CHECK(edge_cost(g, 3, 4) == Approx(std::hypot(2.0, 7.0) / 2.0 + 1.0));
}

TEST_CASE("steiner: scalable trunk equals the reference on random instances", "[vcst]") {
  const std::array<double, 3> penalties = {0.0, 0.7, 60.0};
  for (int seed = 0; seed < 360; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    InstanceSpec spec;
    spec.goals = static_cast<int>(rng() % 41);
    spec.cells = 1 + static_cast<int>(rng() % 8);
    spec.relay_penalty = penalties[seed % 3];
    spec.speed = 0.5 + 0.25 * static_cast<double>(rng() % 7);
    spec.confined = seed % 4 == 1;
    spec.scattered = seed % 4 == 3;
    const RelayGraph g = make_instance(rng, spec);
    INFO("seed " << seed << ", goals " << spec.goals << ", cells " << spec.cells);
    REQUIRE(cells_connected(g));
    const Trunk fast = steiner_trunk(g);
    const Trunk slow = steiner_trunk_reference(g);
    check_trunk(g, fast);
    check_trunk(g, slow);
    REQUIRE(fast.cost == Approx(slow.cost).epsilon(1e-9).margin(1e-12));
    REQUIRE(edge_list(fast) == edge_list(slow));
  }
}

TEST_CASE("steiner: larger random trunks are valid rooted trees", "[vcst]") {
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(5000 + seed);
    InstanceSpec spec;
    spec.goals = 100 + static_cast<int>(rng() % 400);
    spec.cells = 10 + static_cast<int>(rng() % 30);
    spec.relay_penalty = seed % 2 == 0 ? 0.0 : 3.0;
    spec.confined = seed % 3 == 0;
    const RelayGraph g = make_instance(rng, spec);
    INFO("seed " << seed);
    REQUIRE(cells_connected(g));
    check_trunk(g, steiner_trunk(g));
  }
}

TEST_CASE("steiner: one cell gives the Euclidean MST scaled by 1/speed", "[vcst]") {
  for (int seed = 0; seed < 30; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<Vec2> points(2 + rng() % 30);
    for (Vec2& p : points) p = random_point(rng);
    const double speed = 1.5;
    const RelayGraph g = one_cell(points, speed);
    const double expected = euclidean_mst_length(points) / speed;
    for (const Trunk& trunk : {steiner_trunk(g), steiner_trunk_reference(g)}) {
      check_trunk(g, trunk);
      CHECK(trunk.cost == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("steiner: an equilateral triangle costs two sides", "[vcst]") {
  const double side = 3.0, speed = 2.0;
  const RelayGraph g = one_cell({{0, 0}, {side, 0}, {side / 2, side * std::sqrt(3.0) / 2}}, speed);
  for (const Trunk& trunk : {steiner_trunk(g), steiner_trunk_reference(g)}) {
    check_trunk(g, trunk);
    CHECK(trunk.edges.size() == 2);
    CHECK(trunk.cost == Approx(2 * side / speed).epsilon(1e-12));
  }
}

TEST_CASE("steiner: goals inside the tree carry their subtree's packages", "[vcst]") {
  // Depot and three goals almost on a line: the trunk is the path 0-1-2-3.
  const RelayGraph g = one_cell({{0, 0}, {1, 0.01}, {2, -0.01}, {3, 0.02}}, 1.0);
  const std::vector<std::tuple<int, int, int>> expected = {{0, 1, 3}, {1, 2, 2}, {2, 3, 1}};
  CHECK(edge_list(steiner_trunk(g)) == expected);
  CHECK(edge_list(steiner_trunk_reference(g)) == expected);
}

TEST_CASE("steiner: a chain of cells sends every package across every relay", "[vcst]") {
  std::mt19937_64 rng(7);
  const int goals = 12;
  const RelayGraph g = make_chain(rng, goals, 0.0);
  const Trunk trunk = steiner_trunk(g);
  check_trunk(g, trunk);
  CHECK(edge_list(trunk) == edge_list(steiner_trunk_reference(g)));
  for (int r = g.terminals; r < g.size(); ++r) {
    REQUIRE(trunk.in_tree[r]);
    const auto into = std::find_if(trunk.edges.begin(), trunk.edges.end(),
                                   [r](const TrunkEdge& e) { return e.to == r; });
    REQUIRE(into != trunk.edges.end());
    CHECK(into->flow == goals);
  }
}

TEST_CASE("steiner: relay penalty leaves a trunk with unavoidable relays unchanged", "[vcst]") {
  std::mt19937_64 rng_a(11), rng_b(11);
  const double penalty = 40.0;
  const RelayGraph free_relays = make_chain(rng_a, 9, 0.0);
  const RelayGraph costly_relays = make_chain(rng_b, 9, penalty);
  const Trunk a = steiner_trunk(free_relays);
  const Trunk b = steiner_trunk(costly_relays);
  CHECK(edge_list(a) == edge_list(b));
  CHECK(edge_list(b) == edge_list(steiner_trunk_reference(costly_relays)));
  // Three relays on one path, two trunk edges each.
  CHECK(b.cost == Approx(a.cost + 6 * penalty).epsilon(1e-12));
}

TEST_CASE("steiner: build_trunk breaks cycles and prunes relay leaves", "[vcst]") {
  // Triangle 0-1-2 (sides 0-1 = 4, 1-2 = 3, 0-2 = 5) in cell 0, whose MST drops 0-2, an edge a
  // plain BFS from the depot would keep; goal 3 in cell 1 behind relay 4; relays 5 and 6 hang off
  // goal 3 as a dead-end chain.
  RelayGraph g;
  g.position = {{0, 0}, {4, 0}, {4, 3}, {10, 0}, {7, 0}, {10, 5}, {10, 9}};
  g.cells = {{0, -1}, {0, -1}, {0, -1}, {1, -1}, {0, 1}, {1, 2}, {2, 3}};
  g.terminals = 4;
  g.num_cells = 4;
  g.relay_penalty = 0.5;
  const Trunk trunk =
      build_trunk(g, {{0, 1}, {1, 2}, {2, 0}, {1, 4}, {4, 3}, {3, 5}, {5, 6}, {1, 0}, {4, 1}});
  check_trunk(g, trunk);
  const std::vector<std::tuple<int, int, int>> expected = {
      {0, 1, 3}, {1, 2, 1}, {1, 4, 1}, {4, 3, 1}};
  CHECK(edge_list(trunk) == expected);
  CHECK_FALSE(trunk.in_tree[5]);
  CHECK_FALSE(trunk.in_tree[6]);
  CHECK(trunk.cost == Approx(4 + 3 + 3 + 3 + 2 * 0.5));
  // Edges are listed by child id.
  for (std::size_t i = 1; i < trunk.edges.size(); ++i) {
    CHECK(trunk.edges[i - 1].to < trunk.edges[i].to);
  }
}

TEST_CASE("steiner: build_trunk breaks equal-cost ties by node ids", "[vcst]") {
  // A unit square: all four sides cost exactly 1, so Kruskal drops the largest pair, 2-3.
  const RelayGraph g = one_cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0);
  const Trunk trunk = build_trunk(g, {{2, 3}, {3, 0}, {1, 2}, {0, 1}});
  const std::vector<std::tuple<int, int, int>> expected = {{0, 1, 2}, {0, 3, 1}, {1, 2, 1}};
  CHECK(edge_list(trunk) == expected);
  CHECK(trunk.cost == 3.0);
}

TEST_CASE("steiner: no goals gives the depot alone", "[vcst]") {
  std::mt19937_64 rng(3);
  InstanceSpec spec;
  spec.goals = 0;
  spec.cells = 5;
  const RelayGraph g = make_instance(rng, spec);
  for (const Trunk& trunk : {steiner_trunk(g), steiner_trunk_reference(g)}) {
    check_trunk(g, trunk);
    CHECK(trunk.edges.empty());
    CHECK(trunk.cost == 0.0);
    CHECK(std::count(trunk.in_tree.begin(), trunk.in_tree.end(), 1) == 1);
  }
}

TEST_CASE("steiner: the same graph gives the same trunk", "[vcst]") {
  std::mt19937_64 rng(99);
  InstanceSpec spec;
  spec.goals = 300;
  spec.cells = 25;
  spec.relay_penalty = 1.0;
  const RelayGraph g = make_instance(rng, spec);
  const Trunk a = steiner_trunk(g);
  const Trunk b = steiner_trunk(g);
  CHECK(a.parent == b.parent);
  CHECK(a.in_tree == b.in_tree);
  CHECK(edge_list(a) == edge_list(b));
  CHECK(a.cost == b.cost);
}
