#pragma once
// Proven lower bounds on any plan's fleet distance (docs/design.md §4; proofs in docs/bounds.md).

#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::bounds {

/// Chung–Graham (1985): EMST <= 1.2134 ESMT for every planar point set, a proven bound;
/// the Gilbert–Pollak 2/sqrt(3) is only conjectured and is not used.
inline constexpr double kSteinerRatioDivisor = 1.2134;

struct LowerBounds {
  double emst = 0.0;         // m, exact Euclidean MST of {S} ∪ G
  double steiner = 0.0;      // m, emst / kSteinerRatioDivisor
  double capacity = 0.0;     // m, L = sum_g |S - g| / C
  double radial = 0.0;       // m, 2L - sum_m (R - min(|p_m - S|, R))
  double lower_bound = 0.0;  // m, the largest of steiner, capacity and radial
};

/// Exact Euclidean minimum spanning tree length of the points (m). O(n^2) time, O(n) memory.
double euclidean_mst_length(const std::vector<Vec2>& points);

LowerBounds compute_lower_bounds(const Scenario& scenario);

}  // namespace relayfleet::bounds
