// Lloyd iterations toward GMM-weighted centroids (docs/design.md §3.3).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "planner/geometry/voronoi.hpp"
#include "planner/vcst/gmm.hpp"

namespace relayfleet::vcst {

std::vector<Vec2> lloyd_generators(const std::vector<Vec2>& start, const Gmm& gmm,
                                   const std::vector<Vec2>& workspace, const LloydParams& params,
                                   std::mt19937_64& rng) {
  std::vector<Vec2> generators = start;
  if (generators.empty() || params.iterations <= 0 || params.samples <= 0) return generators;

  // One fixed sample set for all rounds: the samples follow the GMM density truncated to the
  // workspace, so the sample mean of a Voronoi cell is a Monte Carlo estimate of that cell's
  // GMM-weighted centroid. Reusing the set makes the iteration a deterministic map (no
  // sampling noise between rounds) and draws from `rng` exactly once.
  const std::vector<Vec2> samples = sample_gmm(gmm, params.samples, workspace, rng);

  std::vector<Vec2> sum(generators.size());
  std::vector<int> count(generators.size());
  for (int it = 0; it < params.iterations; ++it) {
    // Nearest generator = Voronoi cell membership, ties to the lowest index (docs/design.md §3.2).
    const geometry::GeneratorIndex index(generators);
    std::fill(sum.begin(), sum.end(), Vec2{});
    std::fill(count.begin(), count.end(), 0);
    for (const Vec2& p : samples) {
      const auto g = static_cast<std::size_t>(index.nearest(p));
      sum[g] = sum[g] + p;
      ++count[g];
    }
    // Every sample lies in the convex workspace, so each cell mean does too; a generator
    // with an empty cell keeps its position.
    bool moved = false;
    for (std::size_t g = 0; g < generators.size(); ++g) {
      if (count[g] == 0) continue;
      const Vec2 next = (1.0 / static_cast<double>(count[g])) * sum[g];
      moved = moved || !(next == generators[g]);
      generators[g] = next;
    }
    if (!moved) break;  // a fixed point: further rounds would repeat it exactly
  }
  return generators;
}

}  // namespace relayfleet::vcst
