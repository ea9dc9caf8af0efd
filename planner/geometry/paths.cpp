#include "planner/geometry/paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <queue>
#include <thread>
#include <utility>

#include "planner/geometry/polygon.hpp"

namespace relayfleet::paths {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Of several targets in one direction from `from`, a shortest path only ever needs the nearest:
// a farther one on the same ray is reached through it at the same length. Keeps, for each
// direction, the nearest of `joins` (sorted by direction, then distance).
void keep_nearest_per_direction(Vec2 from, const std::vector<Vec2>& corners,
                                std::vector<Join>* joins) {
  auto& js = *joins;
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(js.size());
  for (std::size_t k = 0; k < js.size(); ++k) {
    const Vec2 d = corners[js[k].corner] - from;
    order.emplace_back(std::atan2(d.y, d.x), k);
  }
  std::sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    if (x.first != y.first) return x.first < y.first;
    return js[x.second].length < js[y.second].length;
  });
  std::vector<Join> kept;
  kept.reserve(js.size());
  std::vector<char> dropped(js.size(), 0);
  // Within a run of (nearly) equal angles, drop every join collinear with a nearer kept one.
  for (std::size_t a = 0; a < order.size(); ++a) {
    const std::size_t ka = order[a].second;
    if (dropped[ka]) continue;
    const Vec2 da = corners[js[ka].corner] - from;
    for (std::size_t b = a + 1; b < order.size() && order[b].first - order[a].first < 1e-6; ++b) {
      const std::size_t kb = order[b].second;
      const Vec2 db = corners[js[kb].corner] - from;
      if (js[kb].length > js[ka].length && std::abs(cross(da, db)) <= 1e-12 * norm(da) * norm(db) &&
          dot(da, db) > 0.0) {
        dropped[kb] = 1;
      }
    }
  }
  for (const Join& j : js) {
    if (!dropped[static_cast<std::size_t>(&j - js.data())]) kept.push_back(j);
  }
  std::sort(kept.begin(), kept.end(),
            [](const Join& x, const Join& y) { return x.corner < y.corner; });
  js = std::move(kept);
}

// Runs f(i) for i in [0, n) on up to two threads (results must go to disjoint places).
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f) {
  const unsigned threads = std::min<unsigned>(2, std::max(1u, std::thread::hardware_concurrency()));
  if (threads < 2 || n < 64) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::thread other([&] {
    for (std::size_t i = 1; i < n; i += 2) f(i);
  });
  for (std::size_t i = 0; i < n; i += 2) f(i);
  other.join();
}

}  // namespace

struct Metric::Tree {
  std::vector<double> dist;  // per corner, m
  std::vector<int> pred;     // per corner: the corner before it, -1 = the root
};

std::size_t Metric::PointHash::operator()(Vec2 p) const {
  std::uint64_t x = 0;
  std::uint64_t y = 0;
  const double px = p.x == 0.0 ? 0.0 : p.x;  // -0 and +0 alike
  const double py = p.y == 0.0 ? 0.0 : p.y;
  std::memcpy(&x, &px, sizeof x);
  std::memcpy(&y, &py, sizeof y);
  return std::hash<std::uint64_t>{}(x * 0x9E3779B97F4A7C15ULL ^ (y + 0x632BE59BD9B4E019ULL));
}

namespace {

std::vector<Join> joins_of(const geometry::FreeSpace& space, Vec2 p) {
  std::vector<Join> joins;
  const auto& corners = space.corners();
  for (std::size_t j = 0; j < corners.size(); ++j) {
    const int c = static_cast<int>(j);
    if (corners[j] == p) {
      joins.push_back({c, 0.0});
      continue;
    }
    if (!space.tangent(p, c) || !space.clear(p, corners[j])) continue;
    joins.push_back({c, relayfleet::distance(p, corners[j])});
  }
  keep_nearest_per_direction(p, corners, &joins);
  return joins;
}

}  // namespace

Metric::Metric(geometry::FreeSpace space, const std::vector<Vec2>& points)
    : space_(std::move(space)) {
  const auto& corners = space_.corners();
  const std::size_t n = corners.size();
  // The visibility graph: corner pairs that see each other with both ends tangent.
  std::vector<std::vector<Join>> later(n);  // later[i]: the pairs (i, j > i)
  parallel_for(n, [&](std::size_t i) {
    const int ci = static_cast<int>(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      const int cj = static_cast<int>(j);
      if (!space_.tangent(corners[i], cj) || !space_.tangent(corners[j], ci)) continue;
      if (!space_.clear(corners[i], corners[j])) continue;
      later[i].push_back({cj, relayfleet::distance(corners[i], corners[j])});
    }
  });
  std::vector<std::vector<Join>> adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const Join& j : later[i]) {
      adj[i].push_back(j);
      adj[static_cast<std::size_t>(j.corner)].push_back({static_cast<int>(i), j.length});
    }
  }
  parallel_for(n, [&](std::size_t i) { keep_nearest_per_direction(corners[i], corners, &adj[i]); });
  edge_start_.assign(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (const Join& j : adj[i]) {
      edge_to_.push_back(j.corner);
      edge_length_.push_back(j.length);
    }
    edge_start_.push_back(edge_to_.size());
  }

  // The table of the given points' pairwise distances.
  std::vector<Vec2> unique;
  for (const Vec2& p : points) {
    if (point_id_.emplace(p, static_cast<int>(unique.size())).second) unique.push_back(p);
  }
  if (unique.size() > kTablePoints) {
    point_id_.clear();
    return;
  }
  table_size_ = unique.size();
  table_.assign(table_size_ * table_size_, 0.0);
  std::vector<std::vector<Join>> joins(table_size_);
  parallel_for(table_size_, [&](std::size_t i) { joins[i] = joins_of(space_, unique[i]); });
  for (std::size_t i = 0; i < table_size_; ++i) {
    joins_.emplace(unique[i], std::make_shared<const std::vector<Join>>(joins[i]));
  }
  parallel_for(table_size_, [&](std::size_t i) {
    const Tree tree = grow(joins[i]);
    for (std::size_t k = i + 1; k < table_size_; ++k) {
      double best = kInf;
      for (const Join& j : joins[k]) best = std::min(best, tree.dist[j.corner] + j.length);
      const double straight = relayfleet::distance(unique[i], unique[k]);
      if (best > straight && space_.clear(unique[i], unique[k])) best = straight;
      table_[i * table_size_ + k] = best;
      table_[k * table_size_ + i] = best;
    }
  });
}

Metric::~Metric() = default;

Metric::Tree Metric::grow(const std::vector<Join>& joins) const {
  // Dijkstra with a binary heap of corners that supports decrease-key: each corner enters once.
  const std::size_t n = space_.corners().size();
  Tree tree;
  tree.dist.assign(n, kInf);
  tree.pred.assign(n, -1);
  std::vector<int> heap;
  std::vector<int> pos(n, -1);  // index in heap, -1 = not in it
  heap.reserve(n);
  const auto& dist = tree.dist;
  auto sift_up = [&](std::size_t i) {
    const int u = heap[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!(dist[u] < dist[heap[parent]])) break;
      heap[i] = heap[parent];
      pos[heap[i]] = static_cast<int>(i);
      i = parent;
    }
    heap[i] = u;
    pos[u] = static_cast<int>(i);
  };
  auto sift_down = [&](std::size_t i) {
    const int u = heap[i];
    const std::size_t size = heap.size();
    while (true) {
      std::size_t child = 2 * i + 1;
      if (child >= size) break;
      if (child + 1 < size && dist[heap[child + 1]] < dist[heap[child]]) ++child;
      if (!(dist[heap[child]] < dist[u])) break;
      heap[i] = heap[child];
      pos[heap[i]] = static_cast<int>(i);
      i = child;
    }
    heap[i] = u;
    pos[u] = static_cast<int>(i);
  };
  auto lower = [&](int v, double d, int pred) {
    tree.dist[v] = d;
    tree.pred[v] = pred;
    if (pos[v] < 0) {
      heap.push_back(v);
      sift_up(heap.size() - 1);
    } else {
      sift_up(static_cast<std::size_t>(pos[v]));
    }
  };
  for (const Join& j : joins) {
    if (j.length < tree.dist[j.corner]) lower(j.corner, j.length, -1);
  }
  while (!heap.empty()) {
    const int u = heap.front();
    pos[u] = -2;  // settled
    heap.front() = heap.back();
    heap.pop_back();
    if (!heap.empty()) sift_down(0);
    const double d = tree.dist[u];
    for (std::size_t e = edge_start_[u]; e < edge_start_[u + 1]; ++e) {
      const int v = edge_to_[e];
      const double nd = d + edge_length_[e];
      if (nd < tree.dist[v]) lower(v, nd, u);
    }
  }
  return tree;
}

std::shared_ptr<const std::vector<Join>> Metric::joins_from(Vec2 p) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = joins_.find(p); it != joins_.end()) return it->second;
  }
  auto joins = std::make_shared<const std::vector<Join>>(joins_of(space_, p));
  const std::lock_guard<std::mutex> lock(mutex_);
  return joins_.emplace(p, std::move(joins)).first->second;
}

std::shared_ptr<const Metric::Tree> Metric::tree_from(Vec2 p) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = trees_.find(p); it != trees_.end()) return it->second;
  }
  auto tree = std::make_shared<const Tree>(grow(*joins_from(p)));
  const std::lock_guard<std::mutex> lock(mutex_);
  return trees_.emplace(p, std::move(tree)).first->second;
}

std::pair<double, int> Metric::via(const Tree& tree, Vec2 b) const {
  // The best last corner before b among the corners b sees.
  std::pair<double, int> best{kInf, -1};
  for (const Join& j : *joins_from(b)) {
    const double d = tree.dist[j.corner] + j.length;
    if (d < best.first) best = {d, j.corner};
  }
  return best;
}

double Metric::distance(Vec2 a, Vec2 b) const {
  if (a == b) return 0.0;
  if (!table_.empty()) {
    const auto ia = point_id_.find(a);
    if (ia != point_id_.end()) {
      const auto ib = point_id_.find(b);
      if (ib != point_id_.end()) {
        return table_[static_cast<std::size_t>(ia->second) * table_size_ + ib->second];
      }
    }
  }
  if (space_.clear(a, b)) return relayfleet::distance(a, b);
  return via(*tree_from(a), b).first;
}

std::vector<Vec2> Metric::path(Vec2 a, Vec2 b) const {
  if (a == b || space_.clear(a, b)) return {a, b};
  const auto tree = tree_from(a);
  const int last = via(*tree, b).second;
  if (last < 0) return {};
  std::vector<Vec2> out{b};
  for (int c = last; c >= 0; c = tree->pred[c]) {
    if (space_.corners()[c] != out.back()) out.push_back(space_.corners()[c]);
  }
  if (out.back() != a) out.push_back(a);
  std::reverse(out.begin(), out.end());
  return out;
}

bool has_obstacles(const Scenario& scenario) {
  return !scenario.obstacles.empty() || !geometry::is_convex(scenario.workspace);
}

namespace {

std::vector<Vec2> named_points(const Scenario& s) {
  std::vector<Vec2> points;
  if (s.has_depot) points.push_back(s.depot);
  points.insert(points.end(), s.goals.begin(), s.goals.end());
  points.insert(points.end(), s.origins.begin(), s.origins.end());
  points.insert(points.end(), s.robots.begin(), s.robots.end());
  for (const auto& e : s.ends) {
    if (e) points.push_back(*e);
  }
  points.insert(points.end(), s.transfer_points.begin(), s.transfer_points.end());
  return points;
}

std::mutex& cache_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

const Metric* metric_of(const Scenario& scenario) {
  if (!has_obstacles(scenario)) return nullptr;
  const std::lock_guard<std::mutex> lock(cache_mutex());
  const Metric* cached = scenario.metric_cache.get();
  // A copy whose obstacles or radius changed builds its own.
  if (cached == nullptr || cached->space().radius() != scenario.robot_radius ||
      cached->space().obstacles().size() != scenario.obstacles.size() ||
      cached->space().workspace().size() != scenario.workspace.size()) {
    scenario.metric_cache = std::make_shared<const Metric>(
        geometry::FreeSpace(scenario.workspace, scenario.obstacles, scenario.robot_radius),
        named_points(scenario));
  }
  return scenario.metric_cache.get();
}

double travel_distance(const Scenario& scenario, Vec2 a, Vec2 b) {
  return travel_distance(metric_of(scenario), a, b);
}

}  // namespace relayfleet::paths
