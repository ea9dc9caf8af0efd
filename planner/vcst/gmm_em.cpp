// The goals' Gaussian mixture: closed-form 2-D EM on Eigen arrays, greedy k-means++ start,
// covariance floor and BIC choice of K (docs/method.md §2.1).

#include "planner/vcst/gmm_em.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>

#include "planner/world/world.hpp"

namespace relayfleet::vcst {
namespace {

constexpr double kLog2Pi = 1.83787706640934548356;  // ln(2 pi), the 2-D normal's constant
// Covariance floor relative to the data spread: negligible for a real cluster, but it keeps a
// component fitted to repeated or collinear points positive definite.
constexpr double kRelativeFloor = 1e-6;
// A component whose responsibilities sum to less than this share of the points is dropped.
constexpr double kMinWeight = 1e-12;

using Eigen::ArrayXd;
using Eigen::ArrayXXd;
using Eigen::Index;

// The points relative to their mean: EM's sums stay accurate far from the origin.
struct CentredPoints {
  ArrayXd x;     // m
  ArrayXd y;     // m
  Vec2 centre;   // m, the points' mean
  double floor;  // m^2, the smallest eigenvalue a component covariance may have
};

CentredPoints centre_points(const std::vector<Vec2>& points) {
  const auto n = static_cast<Index>(points.size());
  CentredPoints c;
  c.x.resize(n);
  c.y.resize(n);
  for (Index i = 0; i < n; ++i) {
    c.x(i) = points[static_cast<std::size_t>(i)].x;
    c.y(i) = points[static_cast<std::size_t>(i)].y;
  }
  c.centre = {c.x.mean(), c.y.mean()};
  c.x -= c.centre.x;
  c.y -= c.centre.y;
  const double mean_variance = 0.5 * (c.x.square().mean() + c.y.square().mean());
  c.floor = kRelativeFloor * (mean_variance + 1.0);
  return c;
}

// Raises the covariance's eigenvalues to at least `floor`, keeping its eigenvectors: the
// maximiser of the M-step over covariances whose eigenvalues are >= floor. With l_lo < l_hi the
// eigenvalues, (l_hi I - S) / (l_hi - l_lo) projects onto l_lo's eigenvector.
void clamp_covariance(Gaussian2& g, double floor) {
  const double half_sum = 0.5 * (g.cxx + g.cyy);
  const double radius = std::hypot(0.5 * (g.cxx - g.cyy), g.cxy);
  const double lo = half_sum - radius;
  const double hi = half_sum + radius;
  if (lo >= floor) return;
  if (hi <= floor || !(radius > 0.0)) {
    g.cxx = g.cyy = floor;
    g.cxy = 0.0;
    return;
  }
  const double s = (floor - lo) / (hi - lo);
  g.cxx += s * (hi - g.cxx);
  g.cyy += s * (hi - g.cyy);
  g.cxy -= s * g.cxy;
}

// Responsibility-weighted sums of one component over the points, taken about `shift` (the
// component's current mean): the covariance then needs no E[x^2] - mean^2 cancellation.
struct WeightedSums {
  Vec2 shift;                              // m
  double w = 0.0;                          // sum of responsibilities (N_k)
  double sx = 0.0, sy = 0.0;               // m
  double sxx = 0.0, sxy = 0.0, syy = 0.0;  // m^2
};

// Points per block of the sweep: a block's n x K log-densities stay in the L1 cache.
constexpr Index kBlock = 256;

// One E-step fused with the M-step's sums: for every point the components' log-densities,
// their log-sum-exp (far from every mean the densities underflow, their logs do not) and the
// responsibilities, which are summed into `sums` at once. Returns the log-likelihood of comps.
double sweep(const CentredPoints& d, const std::vector<Gaussian2>& comps,
             std::vector<WeightedSums>& sums) {
  const auto k_count = static_cast<Index>(comps.size());
  const Index n = d.x.size();
  // Per component: the closed-form inverse of [cxx cxy; cxy cyy], [cyy -cxy; -cxy cxx] / det,
  // and ln(w / (2 pi sqrt(det))).
  ArrayXXd coef(4, k_count);
  sums.assign(comps.size(), WeightedSums{});
  for (Index k = 0; k < k_count; ++k) {
    const Gaussian2& g = comps[static_cast<std::size_t>(k)];
    const double det = g.cxx * g.cyy - g.cxy * g.cxy;
    coef.col(k) << g.cyy / det, -2.0 * g.cxy / det, g.cxx / det,
        std::log(g.weight) - kLog2Pi - 0.5 * std::log(det);
    sums[static_cast<std::size_t>(k)].shift = g.mean;
  }
  ArrayXXd resp(kBlock, k_count);
  ArrayXd top(kBlock), total(kBlock);
  double log_l = 0.0;
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const Index b = std::min(kBlock, n - i0);
    const auto x = d.x.segment(i0, b);
    const auto y = d.y.segment(i0, b);
    auto r = resp.topRows(b);
    for (Index k = 0; k < k_count; ++k) {
      const Vec2 mu = sums[static_cast<std::size_t>(k)].shift;
      const auto dx = x - mu.x;  // lazy expressions, evaluated in the line below
      const auto dy = y - mu.y;
      r.col(k) = coef(3, k) -
                 0.5 * (coef(0, k) * dx.square() + coef(1, k) * dx * dy + coef(2, k) * dy.square());
    }
    top.head(b) = r.rowwise().maxCoeff();
    // The C library's exp and log, element by element: faster than Eigen's SSE2 packet versions.
    r = (r.colwise() - top.head(b)).unaryExpr([](double v) { return std::exp(v); });
    total.head(b) = r.rowwise().sum();
    log_l += (top.head(b) + total.head(b).unaryExpr([](double v) { return std::log(v); })).sum();
    r.colwise() *= total.head(b).inverse();
    for (Index k = 0; k < k_count; ++k) {
      WeightedSums& s = sums[static_cast<std::size_t>(k)];
      const auto rk = r.col(k);
      const auto dx = x - s.shift.x;
      const auto dy = y - s.shift.y;
      s.w += rk.sum();
      s.sx += (rk * dx).sum();
      s.sy += (rk * dy).sum();
      s.sxx += (rk * dx.square()).sum();
      s.sxy += (rk * dx * dy).sum();
      s.syy += (rk * dy.square()).sum();
    }
  }
  return log_l;
}

// M-step: weights N_k / n, responsibility-weighted means and covariances (divided by N_k),
// the covariances clamped to the floor. A component with (almost) no responsibility is dropped
// and the remaining weights renormalised.
std::vector<Gaussian2> components_from(const std::vector<WeightedSums>& sums, Index n_points,
                                       double floor) {
  const auto n = static_cast<double>(n_points);
  std::vector<Gaussian2> comps;
  double total = 0.0;
  for (const WeightedSums& s : sums) {
    if (!(s.w > kMinWeight * n)) continue;
    const double ux = s.sx / s.w;  // mean - shift
    const double uy = s.sy / s.w;
    Gaussian2 g;
    g.weight = s.w / n;
    g.mean = s.shift + Vec2{ux, uy};
    g.cxx = s.sxx / s.w - ux * ux;
    g.cxy = s.sxy / s.w - ux * uy;
    g.cyy = s.syy / s.w - uy * uy;
    clamp_covariance(g, floor);
    total += g.weight;
    comps.push_back(g);
  }
  for (Gaussian2& g : comps) g.weight /= total;
  return comps;
}

// splitmix64 finaliser: spreads (seed, K) over the whole 64-bit state.
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Index drawn with probability proportional to weight[i] (the cumulative sums `cum`), using
// the world sampler's portable uniform. Never an index of weight 0 while the total is > 0.
Index draw_weighted(const std::vector<double>& cum, std::mt19937_64& rng) {
  const double u = world::uniform01(rng) * cum.back();
  auto it = std::upper_bound(cum.begin(), cum.end(), u);
  if (it == cum.end()) it = std::lower_bound(cum.begin(), cum.end(), cum.back());  // u rounded up
  return static_cast<Index>(it - cum.begin());
}

// Greedy k-means++ (docs/method.md §2.1): the first centre is a uniform point; each next one is
// the best, by the sum of squared distances to the nearest centre, of 2 + floor(ln K) points
// drawn with probability proportional to that squared distance. Stops early when every point
// sits on a centre (fewer distinct points than K).
std::vector<Index> seed_centres(const CentredPoints& d, int k, std::mt19937_64& rng) {
  const Index n = d.x.size();
  const auto dist2 = [&](Index c) { return (d.x - d.x(c)).square() + (d.y - d.y(c)).square(); };
  std::vector<Index> centres = {
      std::min<Index>(static_cast<Index>(world::uniform01(rng) * static_cast<double>(n)), n - 1)};
  ArrayXd nearest = dist2(centres[0]);
  const int candidates = 2 + static_cast<int>(std::log(static_cast<double>(k)));
  std::vector<double> cum(static_cast<std::size_t>(n));
  while (static_cast<int>(centres.size()) < k) {
    std::partial_sum(nearest.begin(), nearest.end(), cum.begin());
    if (!(cum.back() > 0.0)) break;
    Index best = -1;
    double best_potential = std::numeric_limits<double>::infinity();
    ArrayXd best_nearest;
    for (int t = 0; t < candidates; ++t) {
      const Index c = draw_weighted(cum, rng);
      ArrayXd updated = nearest.min(dist2(c));
      const double potential = updated.sum();
      if (potential < best_potential) {
        best = c;
        best_potential = potential;
        best_nearest = std::move(updated);
      }
    }
    if (best < 0) break;  // non-finite distances
    centres.push_back(best);
    nearest = std::move(best_nearest);
  }
  return centres;
}

// The starting mixture: every point assigned to its nearest k-means++ centre (lowest index on
// ties), then the M-step on those hard responsibilities.
std::vector<Gaussian2> initial_mixture(const CentredPoints& d, int k, std::mt19937_64& rng) {
  const std::vector<Index> centres = seed_centres(d, k, rng);
  std::vector<WeightedSums> sums(centres.size());
  for (std::size_t j = 0; j < centres.size(); ++j)
    sums[j].shift = {d.x(centres[j]), d.y(centres[j])};
  for (Index i = 0; i < d.x.size(); ++i) {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < sums.size(); ++j) {
      const double dx = d.x(i) - sums[j].shift.x;
      const double dy = d.y(i) - sums[j].shift.y;
      if (dx * dx + dy * dy < best_d2) {
        best_d2 = dx * dx + dy * dy;
        best = j;
      }
    }
    WeightedSums& s = sums[best];
    const double dx = d.x(i) - s.shift.x;
    const double dy = d.y(i) - s.shift.y;
    s.w += 1.0;
    s.sx += dx;
    s.sy += dy;
    s.sxx += dx * dx;
    s.sxy += dx * dy;
    s.syy += dy * dy;
  }
  return components_from(sums, d.x.size(), d.floor);
}

std::optional<GmmFit> run_em(const CentredPoints& d, int k, const GmmParams& params) {
  assert(k >= 1 && d.x.size() > 0);
  std::mt19937_64 rng(mix64(params.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(k)));
  std::vector<Gaussian2> comps = initial_mixture(d, k, rng);
  if (comps.empty()) return std::nullopt;  // non-finite input
  GmmFit fit;
  std::vector<WeightedSums> sums;
  const auto n = static_cast<double>(d.x.size());
  for (int it = 0;; ++it) {
    const double log_l = sweep(d, comps, sums);
    if (!std::isfinite(log_l)) return std::nullopt;
    fit.log_likelihood.push_back(log_l);
    if (it > 0 &&
        log_l - fit.log_likelihood[fit.log_likelihood.size() - 2] <= params.tolerance * n) {
      fit.converged = true;
      break;
    }
    if (it >= params.max_iterations) break;
    comps = components_from(sums, d.x.size(), d.floor);
  }
  // World coordinates, in an order that does not depend on the initialisation.
  for (Gaussian2& g : comps) g.mean = g.mean + d.centre;
  std::sort(comps.begin(), comps.end(), [](const Gaussian2& a, const Gaussian2& b) {
    if (a.mean.x != b.mean.x) return a.mean.x < b.mean.x;
    if (a.mean.y != b.mean.y) return a.mean.y < b.mean.y;
    return a.weight < b.weight;
  });
  fit.gmm.components = std::move(comps);
  // Free parameters of a 2-D full-covariance mixture: K-1 weights, 2K means, 3K covariances.
  const double p = 6.0 * static_cast<double>(fit.gmm.components.size()) - 1.0;
  fit.gmm.bic = -2.0 * fit.log_likelihood.back() + p * std::log(n);
  return fit;
}

int count_distinct(std::vector<Vec2> points) {
  const auto less = [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::sort(points.begin(), points.end(), less);
  return static_cast<int>(std::unique(points.begin(), points.end()) - points.begin());
}

// `m` of the points drawn without replacement by a partial Fisher–Yates shuffle seeded with
// `seed` (a stride would alias with periodic input orders), kept in their original order.
std::vector<Vec2> random_subset(const std::vector<Vec2>& points, std::size_t m,
                                std::uint64_t seed) {
  std::vector<std::size_t> idx(points.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::mt19937_64 rng(mix64(seed ^ 0x5EEDu));
  for (std::size_t i = 0; i < m; ++i) {
    // 64 random bits modulo n - i: the bias is below 2^-32 for any realistic n.
    const std::size_t span = idx.size() - i;
    const auto pick = static_cast<std::size_t>(rng() % span);
    std::swap(idx[i], idx[i + pick]);
  }
  idx.resize(m);
  std::sort(idx.begin(), idx.end());
  std::vector<Vec2> out;
  out.reserve(m);
  for (std::size_t i : idx) out.push_back(points[i]);
  return out;
}

}  // namespace

double gmm_covariance_floor(const std::vector<Vec2>& points) { return centre_points(points).floor; }

std::optional<GmmFit> fit_gmm_k(const std::vector<Vec2>& points, int k, const GmmParams& params) {
  assert(!points.empty());
  return run_em(centre_points(points), k, params);
}

Gmm fit_gmm(const std::vector<Vec2>& all_points, const GmmParams& params) {
  assert(!all_points.empty());
  std::vector<Vec2> thinned;
  if (params.max_points > 0 && all_points.size() > static_cast<std::size_t>(params.max_points)) {
    thinned = random_subset(all_points, static_cast<std::size_t>(params.max_points), params.seed);
  }
  const std::vector<Vec2>& points = thinned.empty() ? all_points : thinned;
  const CentredPoints d = centre_points(points);
  const int distinct = count_distinct(points);

  std::optional<GmmFit> best;
  if (params.k > 0) {
    best = run_em(d, std::min(params.k, distinct), params);
  } else {
    // A K whose fit is not finite is skipped, so the choice falls to another K.
    const int k_hi = std::max(1, std::min(params.k_max, distinct));
    for (int k = 1; k <= k_hi; ++k) {
      auto fit = run_em(d, k, params);
      if (fit && (!best || fit->gmm.bic < best->gmm.bic)) best = std::move(fit);
    }
  }
  if (best) return std::move(best->gmm);
  // Only reachable with non-finite input: an isotropic blob at the mean.
  Gmm gmm;
  Gaussian2 g;
  g.mean = d.centre;
  g.cxx = g.cyy = d.floor;
  g.cxy = 0.0;
  gmm.components.push_back(g);
  gmm.bic = std::numeric_limits<double>::infinity();
  return gmm;
}

}  // namespace relayfleet::vcst
