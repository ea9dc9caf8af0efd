#pragma once
// Shortest collision-free paths (docs/design.md §12): the one distance service of every method,
// bound and check. Without obstacles a path is the straight line; with them it runs on the
// visibility graph of free space's corners, each query point joined on demand, which is exact
// for polygonal free space. Distances between the scenario's own points (depot, goals,
// origins, starts, ends, transfer points) are a matrix when there are few enough of them and
// are otherwise computed per source point and cached; points a method invents (handoff
// points) are joined and cached the same way.

#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/geometry/free_space.hpp"

namespace relayfleet::paths {

/// A corner of free space seen from a point, and how far it is (m).
struct Join {
  int corner = -1;
  double length = 0.0;
};

class Metric {
 public:
  /// `points`: the places queried most (their distances come from one table).
  Metric(geometry::FreeSpace space, const std::vector<Vec2>& points);
  ~Metric();
  Metric(const Metric&) = delete;
  Metric& operator=(const Metric&) = delete;

  const geometry::FreeSpace& space() const { return space_; }

  /// Length of a shortest path from a to b through free space, m; the straight line when the
  /// segment is clear; infinity when b cannot be reached from a. Symmetric. Thread-safe.
  double distance(Vec2 a, Vec2 b) const;
  /// The corners of that path in order, a first and b last (two points when the segment is
  /// clear; empty when unreachable). Thread-safe.
  std::vector<Vec2> path(Vec2 a, Vec2 b) const;

  /// The visibility graph's size: corners and (directed) edges.
  std::size_t graph_nodes() const { return space_.corners().size(); }
  std::size_t graph_edges() const { return edge_to_.size(); }

 private:
  struct Tree;  // shortest distances from one point to every corner, with predecessors
  Tree grow(const std::vector<Join>& joins) const;
  std::shared_ptr<const std::vector<Join>> joins_from(Vec2 p) const;
  std::shared_ptr<const Tree> tree_from(Vec2 p) const;
  // The shortest distance from the tree's root to b, and the corner before b (-1: none).
  std::pair<double, int> via(const Tree& tree, Vec2 b) const;

  geometry::FreeSpace space_;
  // The visibility graph over space_.corners(), compressed rows.
  std::vector<std::size_t> edge_start_;
  std::vector<int> edge_to_;
  std::vector<double> edge_length_;
  // The most-queried points, with a table of their pairwise distances.
  struct PointHash {
    std::size_t operator()(Vec2 p) const;
  };
  std::unordered_map<Vec2, int, PointHash> point_id_;
  std::size_t table_size_ = 0;
  std::vector<double> table_;  // table_size_^2, row-major; empty beyond kTablePoints
  mutable std::mutex mutex_;
  mutable std::unordered_map<Vec2, std::shared_ptr<const std::vector<Join>>, PointHash> joins_;
  mutable std::unordered_map<Vec2, std::shared_ptr<const Tree>, PointHash> trees_;
};

/// The most points whose pairwise distances are tabled in one matrix (8 bytes a pair).
inline constexpr std::size_t kTablePoints = 4000;

/// True when robots of `scenario` cannot drive in straight lines: it has obstacles or a
/// workspace that is not convex.
bool has_obstacles(const Scenario& scenario);

/// The scenario's metric, built once and shared by its copies; nullptr when it has no obstacles
/// (every distance is then the straight line). Thread-safe.
const Metric* metric_of(const Scenario& scenario);

/// The distance a robot of `scenario` travels from a to b, m: distance(a, b) without obstacles,
/// the shortest path around them with.
double travel_distance(const Scenario& scenario, Vec2 a, Vec2 b);
/// The same through a metric_of result, for loops: the straight line when `metric` is nullptr.
inline double travel_distance(const Metric* metric, Vec2 a, Vec2 b) {
  return metric == nullptr ? distance(a, b) : metric->distance(a, b);
}

}  // namespace relayfleet::paths
