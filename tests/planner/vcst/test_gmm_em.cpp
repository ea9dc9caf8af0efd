// The goals' GMM fit: EM on Eigen, greedy k-means++ start, covariance floor, BIC (gmm_em.cpp).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "planner/vcst/gmm.hpp"
#include "planner/vcst/gmm_em.hpp"

using namespace relayfleet;
using namespace relayfleet::vcst;

namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Box-Muller; test data only need to be reproducible on this platform.
double normal(std::mt19937_64& rng) {
  const double u = 1.0 - uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * uniform01(rng));
}

struct Blob {
  Vec2 mean;
  double sx, sy, rho;  // standard deviations (m) and correlation
};

std::vector<Vec2> draw_blobs(const std::vector<Blob>& blobs, int per_blob, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec2> pts;
  for (int i = 0; i < per_blob; ++i) {
    for (const Blob& b : blobs) {
      const double z1 = normal(rng), z2 = normal(rng);
      pts.push_back({b.mean.x + b.sx * z1,
                     b.mean.y + b.sy * (b.rho * z1 + std::sqrt(1 - b.rho * b.rho) * z2)});
    }
  }
  return pts;
}

std::vector<Vec2> uniform_points(int n, double side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) pts.push_back({side * uniform01(rng), side * uniform01(rng)});
  return pts;
}

const std::vector<Blob> kThreeBlobs = {
    {{10, 10}, 2.0, 1.0, 0.3}, {{40, 12}, 1.5, 2.5, -0.4}, {{25, 40}, 2.0, 2.0, 0.0}};

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_fit(const Gmm& a, const Gmm& b) {
  if (a.components.size() != b.components.size() || !bitwise_equal(a.bic, b.bic)) return false;
  for (std::size_t k = 0; k < a.components.size(); ++k) {
    const Gaussian2& p = a.components[k];
    const Gaussian2& q = b.components[k];
    if (!bitwise_equal(p.weight, q.weight) || !bitwise_equal(p.mean.x, q.mean.x) ||
        !bitwise_equal(p.mean.y, q.mean.y) || !bitwise_equal(p.cxx, q.cxx) ||
        !bitwise_equal(p.cxy, q.cxy) || !bitwise_equal(p.cyy, q.cyy)) {
      return false;
    }
  }
  return true;
}

double min_eigenvalue(const Gaussian2& g) {
  return 0.5 * (g.cxx + g.cyy) - std::hypot(0.5 * (g.cxx - g.cyy), g.cxy);
}

void require_valid(const Gmm& gmm, double floor) {
  REQUIRE_FALSE(gmm.components.empty());
  double total = 0.0;
  for (const Gaussian2& g : gmm.components) {
    CHECK(g.weight > 0.0);
    CHECK(g.cxx > 0.0);
    CHECK(g.cxx * g.cyy - g.cxy * g.cxy > 0.0);
    CHECK(min_eigenvalue(g) >= floor * (1.0 - 1e-9));
    CHECK(std::isfinite(g.mean.x));
    CHECK(std::isfinite(g.mean.y));
    total += g.weight;
  }
  CHECK(total == Approx(1.0).margin(1e-12));
  CHECK(std::isfinite(gmm.bic));
}

void require_valid(const Gmm& gmm, const std::vector<Vec2>& pts) {
  require_valid(gmm, gmm_covariance_floor(pts));
}

struct Expected {
  double weight;
  Vec2 mean;             // m
  double cxx, cxy, cyy;  // m^2
};

void check_matches(const Gmm& gmm, const std::vector<Expected>& expected, double bic) {
  REQUIRE(gmm.components.size() == expected.size());
  CHECK(gmm.bic == Approx(bic).margin(1e-2));
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const Gaussian2& g = gmm.components[k];
    const Expected& e = expected[k];
    INFO("component " << k);
    CHECK(g.weight == Approx(e.weight).margin(1e-4));
    CHECK(g.mean.x == Approx(e.mean.x).margin(1e-3));
    CHECK(g.mean.y == Approx(e.mean.y).margin(1e-3));
    CHECK(g.cxx == Approx(e.cxx).margin(1e-3));
    CHECK(g.cxy == Approx(e.cxy).margin(1e-3));
    CHECK(g.cyy == Approx(e.cyy).margin(1e-3));
  }
}

}  // namespace

TEST_CASE("gmm: BIC recovers three well-separated Gaussians", "[vcst][gmm]") {
  const std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 200, 7);
  const Gmm gmm = fit_gmm(pts, GmmParams{});
  require_valid(gmm, pts);
  REQUIRE(gmm.components.size() == 3);
  // Components are ordered by mean x: blob 0 (x=10), blob 2 (x=25), blob 1 (x=40).
  const int order[3] = {0, 2, 1};
  for (int k = 0; k < 3; ++k) {
    const Gaussian2& g = gmm.components[static_cast<std::size_t>(k)];
    const Blob& b = kThreeBlobs[static_cast<std::size_t>(order[k])];
    CHECK(distance(g.mean, b.mean) < 0.5);
    CHECK(g.weight == Approx(1.0 / 3.0).margin(0.02));
    CHECK(std::sqrt(g.cxx) == Approx(b.sx).epsilon(0.15));
    CHECK(std::sqrt(g.cyy) == Approx(b.sy).epsilon(0.15));
    CHECK(g.cxy / std::sqrt(g.cxx * g.cyy) == Approx(b.rho).margin(0.12));
  }
  // The fitted mixture is a density: it integrates to one.
  double sum = 0.0;
  const double h = 0.25;
  for (double x = -20; x < 70; x += h) {
    for (double y = -20; y < 70; y += h) sum += gmm_density(gmm, {x + h / 2, y + h / 2});
  }
  CHECK(sum * h * h == Approx(1.0).margin(1e-3));
}

TEST_CASE("gmm: BIC picks the number of clusters on clear data", "[vcst][gmm]") {
  std::mt19937_64 rng(17);
  for (int k_true = 1; k_true <= 6; ++k_true) {
    // Centres on a 3-wide grid 40 m apart, spreads 1.5-3 m with random correlation.
    std::vector<Blob> blobs;
    for (int i = 0; i < k_true; ++i) {
      blobs.push_back({{40.0 * (i % 3), 40.0 * (i / 3)},
                       1.5 + 1.5 * uniform01(rng),
                       1.5 + 1.5 * uniform01(rng),
                       0.8 * uniform01(rng) - 0.4});
    }
    const std::vector<Vec2> pts = draw_blobs(blobs, 60, 100 + static_cast<std::uint64_t>(k_true));
    const Gmm gmm = fit_gmm(pts, GmmParams{});
    INFO("true K = " << k_true);
    require_valid(gmm, pts);
    CHECK(static_cast<int>(gmm.components.size()) == k_true);
    for (const Gaussian2& g : gmm.components) {
      CHECK(g.weight == Approx(1.0 / k_true).margin(1e-3));
      double nearest = 1e9;
      for (const Blob& b : blobs) nearest = std::min(nearest, distance(g.mean, b.mean));
      CHECK(nearest < 1.0);
    }
    // The choice is the lowest BIC of the candidates 1..k_max.
    for (int k = 1; k <= GmmParams{}.k_max; ++k) {
      const auto fit = fit_gmm_k(pts, k, GmmParams{});
      REQUIRE(fit);
      CHECK(gmm.bic <= fit->gmm.bic);
    }
  }
}

TEST_CASE("gmm: bic is -2 logL + (6K - 1) ln n", "[vcst][gmm]") {
  const std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 50, 3);
  const Gmm gmm = fit_gmm(pts, GmmParams{});
  const double k = static_cast<double>(gmm.components.size());
  const double n = static_cast<double>(pts.size());
  CHECK(gmm.bic == Approx(-2.0 * gmm_log_likelihood(gmm, pts) + (6.0 * k - 1.0) * std::log(n)));
}

TEST_CASE("gmm: EM never lowers the log-likelihood", "[vcst][gmm]") {
  const std::vector<std::vector<Vec2>> inputs = {
      draw_blobs(kThreeBlobs, 100, 11), uniform_points(400, 100.0, 5), uniform_points(2000, 1e3, 6),
      draw_blobs({{{0, 0}, 5, 5, 0}, {{9, 3}, 1, 1, 0}}, 80, 6)};
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::vector<Vec2>& pts = inputs[i];
    for (int k = 1; k <= 8; ++k) {
      INFO("input " << i << ", K = " << k);
      const auto fit = fit_gmm_k(pts, k, GmmParams{});
      REQUIRE(fit);
      require_valid(fit->gmm, pts);
      const std::vector<double>& trace = fit->log_likelihood;
      REQUIRE(trace.size() >= 2);
      for (std::size_t t = 1; t < trace.size(); ++t) {
        CHECK(trace[t] >= trace[t - 1] - 1e-10 * std::abs(trace[t - 1]));
      }
      CHECK(fit->converged);
      CHECK(static_cast<int>(trace.size()) <= GmmParams{}.max_iterations + 1);
      // The trace's last value is the returned mixture's log-likelihood.
      CHECK(trace.back() == Approx(gmm_log_likelihood(fit->gmm, pts)).epsilon(1e-12));
      // More EM steps than the default stopping rule allows gain at most a little.
      GmmParams longer;
      longer.tolerance = 0.0;
      longer.max_iterations = 3000;
      const auto more = fit_gmm_k(pts, k, longer);
      REQUIRE(more);
      CHECK(more->log_likelihood.back() >= trace.back() - 1e-10 * std::abs(trace.back()));
      CHECK((more->log_likelihood.back() - trace.back()) / static_cast<double>(pts.size()) < 1e-3);
    }
  }
}

TEST_CASE("gmm: a fixed k is honoured", "[vcst][gmm]") {
  const std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 100, 11);
  for (int k : {1, 2, 3, 5, 8}) {
    GmmParams params;
    params.k = k;
    const Gmm gmm = fit_gmm(pts, params);
    require_valid(gmm, pts);
    CHECK(static_cast<int>(gmm.components.size()) == k);
    CHECK(same_fit(gmm, fit_gmm_k(pts, k, params)->gmm));
  }
  // More components than distinct points: K is clamped.
  GmmParams params;
  params.k = 6;
  CHECK(fit_gmm({{0, 0}, {1, 0}, {0, 1}, {1, 0}}, params).components.size() <= 3);
}

// Pinned from the cv::ml::EM fit that this EM replaced, on the same points (all of them; the
// old default thinned more than 500 points). The old fit added the floor to the diagonal
// afterwards, the new one clamps eigenvalues: covariances agree to about 2e-4 m^2 here.
TEST_CASE("gmm: the same fits as the previous OpenCV-based EM on clear data", "[vcst][gmm]") {
  const double third = 1.0 / 3.0;
  check_matches(fit_gmm(draw_blobs(kThreeBlobs, 50, 3), GmmParams{}),
                {{third, {9.997080, 10.106846}, 3.974980, 0.520370, 1.055350},
                 {third, {24.773255, 39.715980}, 4.649203, -0.012539, 3.450340},
                 {third, {39.680293, 12.275415}, 2.428177, -1.923320, 6.606995}},
                1598.880200);
  check_matches(fit_gmm(draw_blobs(kThreeBlobs, 200, 7), GmmParams{}),
                {{third, {10.131876, 9.984460}, 3.782369, 0.494542, 0.946555},
                 {third, {24.975377, 39.919961}, 3.756829, -0.213757, 5.123320},
                 {third, {40.091770, 11.883378}, 2.218780, -1.438183, 7.027872}},
                6185.286753);
  GmmParams two;
  two.k = 2;
  check_matches(fit_gmm(draw_blobs(kThreeBlobs, 100, 11), two),
                {{2 * third, {25.156254, 10.960119}, 222.505309, 12.990551, 3.459450},
                 {third, {25.166526, 40.197805}, 4.079885, -0.051376, 3.514176}},
                3693.339422);
}

TEST_CASE("gmm: the same points and seed give a bitwise identical fit", "[vcst][gmm]") {
  const std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 50, 5);
  const std::vector<Vec2> other = draw_blobs({{{0, 0}, 5, 5, 0}, {{9, 3}, 1, 1, 0}}, 40, 6);
  GmmParams params;
  params.seed = 42;
  const Gmm first = fit_gmm(pts, params);
  const Gmm second = fit_gmm(pts, params);
  CHECK(same_fit(first, second));
  (void)fit_gmm(other, params);
  (void)fit_gmm(other, GmmParams{});
  CHECK(same_fit(first, fit_gmm(pts, params)));

  // The K = 3 candidate of the BIC search is seeded like a fixed-k fit with k = 3.
  REQUIRE(first.components.size() == 3);
  GmmParams fixed = params;
  fixed.k = 3;
  CHECK(same_fit(first, fit_gmm(pts, fixed)));

  // On clear data every seed finds the same clusters.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GmmParams p;
    p.seed = seed;
    const Gmm g = fit_gmm(pts, p);
    INFO("seed " << seed);
    REQUIRE(g.components.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(distance(g.components[k].mean, first.components[k].mean) < 1e-6);
      CHECK(g.components[k].weight == Approx(first.components[k].weight).margin(1e-9));
    }
  }
}

TEST_CASE("gmm: max_points caps the fitted points, 0 fits them all", "[vcst][gmm]") {
  const std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 200, 7);
  GmmParams all;
  all.max_points = 0;
  GmmParams enough;
  enough.max_points = static_cast<int>(pts.size());
  CHECK(same_fit(fit_gmm(pts, all), fit_gmm(pts, GmmParams{})));
  CHECK(same_fit(fit_gmm(pts, enough), fit_gmm(pts, GmmParams{})));
  GmmParams capped;
  capped.max_points = 150;
  const Gmm gmm = fit_gmm(pts, capped);
  REQUIRE(gmm.components.size() == 3);
  CHECK(same_fit(gmm, fit_gmm(pts, capped)));
  CHECK_FALSE(same_fit(gmm, fit_gmm(pts, all)));
  // BIC of a capped fit counts the 150 points it saw: its ln n term is ln 150.
  CHECK(gmm.bic < fit_gmm(pts, all).bic);
}

TEST_CASE("gmm: tiny and degenerate inputs", "[vcst][gmm]") {
  SECTION("one point: one isotropic component on it, at the floor") {
    const Gmm gmm = fit_gmm({{3, 4}}, GmmParams{});
    require_valid(gmm, {{3, 4}});
    REQUIRE(gmm.components.size() == 1);
    const Gaussian2& g = gmm.components[0];
    CHECK(g.mean == Vec2{3, 4});
    CHECK(g.cxx == gmm_covariance_floor({{3, 4}}));
    CHECK(g.cyy == g.cxx);
    CHECK(g.cxy == 0.0);
    CHECK(g.cxx < 1e-3);
  }
  SECTION("identical points") {
    const std::vector<Vec2> pts(7, Vec2{-2, 5});
    const Gmm gmm = fit_gmm(pts, GmmParams{});
    require_valid(gmm, pts);
    REQUIRE(gmm.components.size() == 1);
    CHECK(gmm.components[0].mean == Vec2{-2, 5});
    CHECK(gmm.components[0].cxx < 1e-3);
  }
  SECTION("repeated goals: fewer distinct points than K") {
    std::vector<Vec2> pts;
    const std::vector<Vec2> spots = {{0, 0}, {30, 5}, {12, 40}};
    for (int i = 0; i < 10; ++i) pts.insert(pts.end(), spots.begin(), spots.end());
    for (int k : {0, 3, 8}) {
      GmmParams params;
      params.k = k;
      const Gmm gmm = fit_gmm(pts, params);
      INFO("k = " << k);
      require_valid(gmm, pts);
      REQUIRE(gmm.components.size() == 3);
      for (std::size_t c = 0; c < 3; ++c) {
        CHECK(gmm.components[c].weight == Approx(1.0 / 3.0).margin(1e-12));
        CHECK(min_eigenvalue(gmm.components[c]) == Approx(gmm_covariance_floor(pts)));
      }
      CHECK(distance(gmm.components[0].mean, spots[0]) < 1e-9);
      CHECK(distance(gmm.components[1].mean, spots[2]) < 1e-9);
      CHECK(distance(gmm.components[2].mean, spots[1]) < 1e-9);
    }
  }
  SECTION("two and three points, by BIC and with a fixed k") {
    const std::vector<std::vector<Vec2>> inputs = {
        {{0, 0}, {10, 0}}, {{0, 0}, {10, 0}, {5, 8}}, {{0, 0}, {1, 1}, {2, 2}}};
    for (const auto& pts : inputs) {
      for (int k : {0, 1, 2, 3, 8}) {
        GmmParams params;
        params.k = k;
        const Gmm gmm = fit_gmm(pts, params);
        require_valid(gmm, pts);
        CHECK(gmm.components.size() <= pts.size());
        CHECK(gmm_density(gmm, pts[0]) > 0.0);
      }
    }
  }
  SECTION("collinear points: the covariance across the line sits at the floor") {
    std::vector<Vec2> pts;
    for (int i = 0; i < 60; ++i) pts.push_back({0.5 * i, 2.0 + 0.25 * i});
    for (int k : {0, 1, 3}) {
      GmmParams params;
      params.k = k;
      const Gmm gmm = fit_gmm(pts, params);
      INFO("k = " << k);
      require_valid(gmm, pts);
      for (const Gaussian2& g : gmm.components) {
        CHECK(min_eigenvalue(g) == Approx(gmm_covariance_floor(pts)).epsilon(1e-6));
      }
    }
  }
  SECTION("far from the origin") {
    std::vector<Vec2> pts = draw_blobs(kThreeBlobs, 60, 9);
    const Gmm near = fit_gmm(pts, GmmParams{});
    for (Vec2& p : pts) p = p + Vec2{5e5, -3e5};
    const Gmm gmm = fit_gmm(pts, GmmParams{});
    require_valid(gmm, pts);
    REQUIRE(gmm.components.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(distance(gmm.components[k].mean - Vec2{5e5, -3e5}, near.components[k].mean) < 1e-6);
    }
  }
}
