#pragma once
// Demand model of VCST-RCP: a Gaussian mixture fitted to the goals (docs/design.md §3.2, §3.3).

#include <cstdint>
#include <random>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::vcst {

struct Gaussian2 {
  double weight = 1.0;      // mixture weight, the weights sum to 1
  Vec2 mean;                // m
  double cxx = 1.0;         // m^2, covariance
  double cxy = 0.0;         // m^2
  double cyy = 1.0;         // m^2
};

struct Gmm {
  std::vector<Gaussian2> components;
  double bic = 0.0;  // Bayesian information criterion of the fit (lower is better)
};

struct GmmParams {
  int k = 0;                  // components; 0 = choose by BIC over 1..k_max
  int k_max = 8;              // upper end of the BIC search
  int max_iterations = 1000;  // EM steps per K at most
  double tolerance = 1e-6;    // EM stops when the log-likelihood gains at most this per point (nats)
  int max_points = 0;         // 0 = fit every point; else at most this many (a seeded random subset)
  std::uint64_t seed = 1;     // fixes the EM initialisation: same points and seed, same fit
};

/// Fits a GMM with full covariances to the points by the project's own EM (docs/method.md
/// §2.1): greedy k-means++ start seeded from (seed, K), covariance eigenvalues floored, K chosen
/// by BIC unless fixed. With fewer distinct points than components, K is reduced. Every point
/// is used unless max_points > 0 caps them. Precondition: points is not empty.
Gmm fit_gmm(const std::vector<Vec2>& points, const GmmParams& params);

/// Mixture density at p (1/m^2).
double gmm_density(const Gmm& gmm, Vec2 p);

/// Total log-likelihood of the points under the mixture (the logL of Gmm::bic).
double gmm_log_likelihood(const Gmm& gmm, const std::vector<Vec2>& points);

/// sum_k w_k |q - mu_k|, the demand-aware relay objective (docs/design.md §3.2).
double relay_objective(const Gmm& gmm, Vec2 q);

/// The point of segment [a, b] minimising relay_objective (convex along the segment).
Vec2 demand_relay_point(Vec2 a, Vec2 b, const Gmm& gmm);

/// `count` points drawn from the mixture, each redrawn until inside the convex
/// counter-clockwise workspace (at most a bounded number of tries, then a uniform point of
/// the workspace instead).
std::vector<Vec2> sample_gmm(const Gmm& gmm, int count, const std::vector<Vec2>& workspace,
                             std::mt19937_64& rng);

struct LloydParams {
  int iterations = 20;   // Lloyd steps
  int samples = 20000;   // Monte Carlo points from the GMM for the weighted centroids
};

/// Lloyd iterations (docs/design.md §3.3): generators move to the GMM-weighted centroids of their
/// Voronoi cells, estimated from samples of the mixture. Returns the final generators (same
/// count as `start`). A generator whose cell holds no sample stays where it is.
std::vector<Vec2> lloyd_generators(const std::vector<Vec2>& start, const Gmm& gmm,
                                   const std::vector<Vec2>& workspace, const LloydParams& params,
                                   std::mt19937_64& rng);

}  // namespace relayfleet::vcst
