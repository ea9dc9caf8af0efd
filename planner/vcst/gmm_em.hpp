#pragma once
// Internal to planner/vcst: one EM run of the goals' Gaussian mixture with a given K, used by
// fit_gmm's BIC search and exposed for its tests (docs/method.md §2.1).

#include <optional>
#include <vector>

#include "planner/vcst/gmm.hpp"

namespace relayfleet::vcst {

struct GmmFit {
  Gmm gmm;                             // world coordinates, components ordered by mean (x, then y)
  std::vector<double> log_likelihood;  // logL of the initial mixture and after every EM step
  bool converged = false;              // stopped by params.tolerance, not by max_iterations
};

/// The smallest covariance eigenvalue a component of a fit to `points` may have (m^2):
/// 1e-6 of the points' mean variance per axis plus 1 m^2 (docs/method.md §2.1).
double gmm_covariance_floor(const std::vector<Vec2>& points);

/// EM with `k` components on every point (params.k, k_max and max_points are not used):
/// greedy k-means++ start seeded from (params.seed, k), then EM steps until the log-likelihood
/// gains at most params.tolerance per point. Components whose weight vanishes are dropped, so
/// the fit may have fewer than k. nullopt when the log-likelihood is not finite (non-finite
/// input). Preconditions: points is not empty; 1 <= k <= the number of distinct points.
std::optional<GmmFit> fit_gmm_k(const std::vector<Vec2>& points, int k, const GmmParams& params);

}  // namespace relayfleet::vcst
