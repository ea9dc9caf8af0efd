#include "sim/neighbours.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace relayfleet::sim {

NeighbourGrid::NeighbourGrid(double reach) : cell_(2.0 * reach) { assert(reach > 0.0); }

NeighbourGrid::Cell NeighbourGrid::cell_of(Vec2 p) const {
  return {static_cast<std::int64_t>(std::floor(p.x / cell_)),
          static_cast<std::int64_t>(std::floor(p.y / cell_))};
}

std::size_t NeighbourGrid::bucket_of(Cell c) const {
  // Two large odd multipliers mix the cell coordinates; the mask keeps the high-quality bits.
  const auto h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ULL ^
                 static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4FULL;
  return static_cast<std::size_t>(h >> 32) & mask_;
}

void NeighbourGrid::rebuild(const std::vector<Vec2>& positions) {
  const std::size_t n = positions.size();
  std::size_t buckets = 1;
  while (buckets < 2 * n) buckets *= 2;
  mask_ = buckets - 1;
  cells_.resize(n);
  buckets_.resize(n);
  starts_.assign(buckets + 1, 0);
  for (std::size_t r = 0; r < n; ++r) {
    cells_[r] = cell_of(positions[r]);
    buckets_[r] = static_cast<std::uint32_t>(bucket_of(cells_[r]));
    ++starts_[buckets_[r] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) starts_[b + 1] += starts_[b];
  members_.resize(n);
  fill_.assign(starts_.begin(), starts_.end() - 1);
  for (std::size_t r = 0; r < n; ++r) members_[fill_[buckets_[r]]++] = static_cast<int>(r);
}

void NeighbourGrid::near(Vec2 p, std::vector<int>* out) const {
  out->clear();
  if (members_.empty()) return;
  // Cells are twice the reach wide, so a disc of radius `reach` meets at most the 2 x 2 cells
  // nearest to its centre.
  const std::int64_t x0 = static_cast<std::int64_t>(std::floor(p.x / cell_ - 0.5));
  const std::int64_t y0 = static_cast<std::int64_t>(std::floor(p.y / cell_ - 0.5));
  for (std::int64_t dx = 0; dx < 2; ++dx) {
    for (std::int64_t dy = 0; dy < 2; ++dy) {
      const Cell c{x0 + dx, y0 + dy};
      const std::size_t b = bucket_of(c);
      for (std::uint32_t i = starts_[b]; i < starts_[b + 1]; ++i) {
        const int r = members_[i];
        if (cells_[r] == c) out->push_back(r);
      }
    }
  }
  // Few robots share a neighbourhood: insertion sort.
  for (std::size_t i = 1; i < out->size(); ++i) {
    const int r = (*out)[i];
    std::size_t j = i;
    for (; j > 0 && (*out)[j - 1] > r; --j) (*out)[j] = (*out)[j - 1];
    (*out)[j] = r;
  }
}

}  // namespace relayfleet::sim
