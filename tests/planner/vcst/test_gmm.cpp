// Density, relay objective, relay point, sampling and Lloyd on a GMM; the fit is in test_gmm_em.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "planner/geometry/polygon.hpp"
#include "planner/vcst/gmm.hpp"

using namespace relayfleet;
using namespace relayfleet::vcst;

namespace {

std::vector<Vec2> square(double side) { return {{0, 0}, {side, 0}, {side, side}, {0, side}}; }

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Gmm random_mixture(std::mt19937_64& rng, int k) {
  Gmm gmm;
  double total = 0.0;
  for (int i = 0; i < k; ++i) {
    Gaussian2 g;
    g.weight = 0.05 + uniform01(rng);
    g.mean = {100.0 * uniform01(rng), 100.0 * uniform01(rng)};
    total += g.weight;
    gmm.components.push_back(g);
  }
  for (Gaussian2& g : gmm.components) g.weight /= total;
  return gmm;
}

}  // namespace

TEST_CASE("gmm: the density integrates to one") {
  Gmm gmm;
  gmm.components = {{0.3, {10, 10}, 4.0, 0.6, 1.0}, {0.45, {40, 12}, 2.25, -1.5, 6.25},
                    {0.25, {25, 40}, 4.0, 0.0, 4.0}};
  double sum = 0.0;
  const double h = 0.25;
  for (double x = -20; x < 70; x += h) {
    for (double y = -20; y < 70; y += h) sum += gmm_density(gmm, {x + h / 2, y + h / 2});
  }
  CHECK(sum * h * h == Approx(1.0).margin(1e-3));
}

TEST_CASE("gmm: demand_relay_point matches a dense sampling of the segment") {
  std::mt19937_64 rng(2024);
  constexpr int kSamples = 100000;
  for (int trial = 0; trial < 200; ++trial) {
    const Gmm gmm = random_mixture(rng, 1 + static_cast<int>(rng() % 8));
    const Vec2 a{120.0 * uniform01(rng) - 10.0, 120.0 * uniform01(rng) - 10.0};
    const Vec2 b{120.0 * uniform01(rng) - 10.0, 120.0 * uniform01(rng) - 10.0};
    double best_t = 0.0, best_f = relay_objective(gmm, a);
    for (int i = 1; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      const double f = relay_objective(gmm, a + t * (b - a));
      if (f < best_f) {
        best_f = f;
        best_t = t;
      }
    }
    const Vec2 q = demand_relay_point(a, b, gmm);
    const double t_q = dot(q - a, b - a) / dot(b - a, b - a);
    INFO("trial " << trial);
    CHECK(relay_objective(gmm, q) <= best_f + 1e-9);
    CHECK(std::abs(t_q - best_t) <= 1.0 / kSamples);
    // On the segment, not merely near it.
    CHECK(std::abs(cross(q - a, b - a)) <= 1e-9 * dot(b - a, b - a));
  }
}

TEST_CASE("gmm: demand_relay_point special cases") {
  Gmm gmm;
  gmm.components = {{0.5, {0, 0}, 1, 0, 1}, {0.5, {2, 1}, 1, 0, 1}};
  SECTION("a segment far from all means ends at its endpoint nearest the demand") {
    CHECK(demand_relay_point({100, 0}, {200, 50}, gmm) == Vec2{100, 0});
    CHECK(demand_relay_point({200, 50}, {100, 0}, gmm) == Vec2{100, 0});
  }
  SECTION("a degenerate segment") { CHECK(demand_relay_point({7, 7}, {7, 7}, gmm) == Vec2{7, 7}); }
  SECTION("the kink at a single mean on the segment") {
    Gmm one;
    one.components = {{1.0, {3, 3}, 1, 0, 1}};
    const Vec2 q = demand_relay_point({0, 0}, {10, 10}, one);
    CHECK(distance(q, {3, 3}) < 1e-9);
  }
}

TEST_CASE("gmm: sample_gmm stays inside and matches the mixture's moments") {
  Gmm gmm;
  gmm.components = {{0.3, {30, 40}, 16, 6, 9}, {0.7, {60, 55}, 4, -1, 25}};
  const std::vector<Vec2> ws = square(100);
  std::mt19937_64 rng(99);
  const std::vector<Vec2> pts = sample_gmm(gmm, 60000, ws, rng);
  REQUIRE(pts.size() == 60000);
  // Mixture moments: mean sum w mu; covariance sum w (Sigma + mu mu^T) - m m^T.
  Vec2 m;
  double exx = 0, exy = 0, eyy = 0;
  for (const Gaussian2& g : gmm.components) {
    m = m + g.weight * g.mean;
    exx += g.weight * (g.cxx + g.mean.x * g.mean.x);
    exy += g.weight * (g.cxy + g.mean.x * g.mean.y);
    eyy += g.weight * (g.cyy + g.mean.y * g.mean.y);
  }
  Vec2 s;
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : pts) {
    CHECK(geometry::convex_contains(ws, p, 0.0));
    s = s + p;
    sxx += p.x * p.x;
    sxy += p.x * p.y;
    syy += p.y * p.y;
  }
  const double n = static_cast<double>(pts.size());
  CHECK(s.x / n == Approx(m.x).margin(0.15));
  CHECK(s.y / n == Approx(m.y).margin(0.15));
  CHECK(sxx / n - (s.x / n) * (s.x / n) == Approx(exx - m.x * m.x).epsilon(0.03));
  CHECK(sxy / n - (s.x / n) * (s.y / n) == Approx(exy - m.x * m.y).epsilon(0.03));
  CHECK(syy / n - (s.y / n) * (s.y / n) == Approx(eyy - m.y * m.y).epsilon(0.03));

  std::mt19937_64 again(99);
  CHECK(sample_gmm(gmm, 60000, ws, again) == pts);
}

TEST_CASE("gmm: sample_gmm truncates to the workspace") {
  Gmm gmm;
  gmm.components = {{1.0, {0, 0}, 400, 0, 400}};             // centred on a corner, mostly outside
  const std::vector<Vec2> tri = {{0, 0}, {0, 10}, {10, 0}};  // clockwise on purpose
  std::mt19937_64 rng(5);
  const std::vector<Vec2> pts = sample_gmm(gmm, 2000, tri, rng);
  REQUIRE(pts.size() == 2000);
  for (const Vec2& p : pts) CHECK(geometry::convex_contains(geometry::counter_clockwise(tri), p));

  // A mixture (almost) entirely outside: the uniform fallback still yields inside points.
  Gmm far;
  far.components = {{1.0, {1e4, 1e4}, 1, 0, 1}};
  const std::vector<Vec2> fallback = sample_gmm(far, 20, square(10), rng);
  REQUIRE(fallback.size() == 20);
  for (const Vec2& p : fallback) CHECK(geometry::convex_contains(square(10), p));
}

TEST_CASE("lloyd: generators move toward a single dense cluster") {
  Gmm gmm;
  gmm.components = {{1.0, {80, 75}, 9, 2, 9}};
  const std::vector<Vec2> ws = square(100);
  const std::vector<Vec2> start = {{10, 10}, {50, 20}, {20, 60}, {70, 40}, {90, 90}, {40, 45}};
  std::mt19937_64 rng(1);
  const std::vector<Vec2> out = lloyd_generators(start, gmm, ws, LloydParams{}, rng);
  REQUIRE(out.size() == start.size());
  const auto mean_distance = [](const std::vector<Vec2>& g) {
    double d = 0.0;
    for (const Vec2& p : g) d += distance(p, {80, 75});
    return d / static_cast<double>(g.size());
  };
  CHECK(mean_distance(out) < mean_distance(start));
  double nearest = 1e9;
  for (const Vec2& p : out) nearest = std::min(nearest, distance(p, {80, 75}));
  CHECK(nearest < 5.0);
  for (const Vec2& p : out) CHECK(geometry::convex_contains(ws, p));

  std::mt19937_64 rng2(1);
  CHECK(lloyd_generators(start, gmm, ws, LloydParams{}, rng2) == out);
}

TEST_CASE("lloyd: a generator whose cell holds no sample stays") {
  Gmm gmm;
  gmm.components = {{1.0, {10, 10}, 1, 0, 1}};
  std::mt19937_64 rng(3);
  const std::vector<Vec2> out =
      lloyd_generators({{12, 12}, {90, 90}}, gmm, square(100), LloydParams{}, rng);
  CHECK(out[1] == Vec2{90, 90});
  CHECK(distance(out[0], {10, 10}) < 0.1);
}

TEST_CASE("lloyd: near-uniform density over a square gives a centroidal configuration") {
  Gmm gmm;
  gmm.components = {{1.0, {50, 50}, 9e4, 0, 9e4}};  // within 1.4% of flat over the square
  const std::vector<Vec2> start = {{40, 45}, {62, 40}, {45, 57}, {55, 60}};
  LloydParams params;
  params.iterations = 60;
  params.samples = 40000;
  std::mt19937_64 rng(8);
  const std::vector<Vec2> out = lloyd_generators(start, gmm, square(100), params, rng);
  const std::vector<Vec2> quadrants = {{25, 25}, {75, 25}, {25, 75}, {75, 75}};
  for (std::size_t i = 0; i < out.size(); ++i) {
    INFO("generator " << i << " at " << out[i].x << ", " << out[i].y);
    CHECK(distance(out[i], quadrants[i]) < 1.5);
  }
}

TEST_CASE("lloyd: empty inputs") {
  std::mt19937_64 rng(1);
  Gmm gmm;
  gmm.components = {{1.0, {5, 5}, 1, 0, 1}};
  CHECK(lloyd_generators({}, gmm, square(10), LloydParams{}, rng).empty());
  LloydParams none;
  none.iterations = 0;
  CHECK(lloyd_generators({{1, 1}}, gmm, square(10), none, rng) == std::vector<Vec2>{{1, 1}});
}
