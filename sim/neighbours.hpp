#pragma once
// Which robots are near a point, for local avoidance with solid robots (sim/motion.hpp): a uniform
// grid rebuilt every step in time linear in the fleet, so a step costs O(robots) rather than
// O(robots^2) however large the fleet.

#include <cstdint>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::sim {

class NeighbourGrid {
 public:
  /// `reach` (m, > 0): queries find every robot within it.
  explicit NeighbourGrid(double reach);

  /// Files every robot at its position (m).
  void rebuild(const std::vector<Vec2>& positions);
  /// Every robot within `reach` of p (and some a little farther), in increasing index, into
  /// *out (cleared first).
  void near(Vec2 p, std::vector<int>* out) const;

 private:
  struct Cell {
    std::int64_t x;
    std::int64_t y;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  };
  Cell cell_of(Vec2 p) const;
  std::size_t bucket_of(Cell c) const;

  double cell_;                        // m, side of a cell (twice the reach)
  std::size_t mask_ = 0;               // buckets - 1 (a power of two)
  std::vector<Cell> cells_;            // per robot
  std::vector<std::uint32_t> buckets_; // per robot
  std::vector<std::uint32_t> starts_;  // per bucket, into members_ (buckets + 1 entries)
  std::vector<int> members_;           // robots by bucket, increasing index within each
  std::vector<std::uint32_t> fill_;    // scratch for rebuild()
};

}  // namespace relayfleet::sim
