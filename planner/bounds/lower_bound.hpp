#pragma once
// Proven lower bounds on any plan's fleet distance (docs/design.md §4; proofs in docs/bounds.md).
// They hold for the general form too (origins, sizes, ends, mixed fleets, transfer points), with
// or without handoffs; for a scenario of the special case they are today's three.

#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::bounds {

/// Chung–Graham (1985): EMST <= 1.2134 ESMT for every planar point set, a proven bound;
/// the Gilbert–Pollak 2/sqrt(3) is only conjectured and is not used.
inline constexpr double kSteinerRatioDivisor = 1.2134;

/// Above this many packages the general `radial` tries only the depot as its centre (each centre
/// costs one pass over the packages and robots).
inline constexpr int kRadialCentreLimit = 1000;

/// With fixed transfer points, `stops` tries every subset of them as extra stops; above this many
/// points it is not computed (0).
inline constexpr int kStopsTransferPointLimit = 6;

struct LowerBounds {
  double emst = 0.0;         // m, exact Euclidean MST of {S} ∪ G (general form: docs/bounds.md)
  double steiner = 0.0;      // m, emst / kSteinerRatioDivisor (general form: less EMST of starts)
  double capacity = 0.0;     // m, L = sum_k s_k |o_k - g_k| / C_max
  double radial = 0.0;       // m, 2L - sum_m (R - min(|p_m - S|, R)), best centre (general form)
  bool general = false;      // the scenario uses the general form: the three terms below apply
  double drives = 0.0;       // m, sum_m |p_m - e_m| over the robots with an end
  double package = 0.0;      // m, max_k: nearest start to o_k + |o_k - g_k| + g_k to nearest end
  double stops = 0.0;        // m, MST of origins, goals and ends with the starts as one node
                             // (fixed transfer points only; 0 otherwise)
  double lower_bound = 0.0;  // m, the largest of the terms above
};

/// Exact Euclidean minimum spanning tree length of the points (m). O(n^2) time, O(n) memory.
double euclidean_mst_length(const std::vector<Vec2>& points);

/// Every bound of docs/bounds.md. O((N + M)^2) time for N packages and M robots (the MST; the
/// general radial tries up to 2N centres when N <= kRadialCentreLimit; `stops` one MST per subset
/// of at most kStopsTransferPointLimit transfer points).
LowerBounds compute_lower_bounds(const Scenario& scenario);

}  // namespace relayfleet::bounds
