// Density, relay objective, relay point and sampling of the goals' GMM; the fit is in
// gmm_em.cpp (docs/method.md §2.1).

#include "planner/vcst/gmm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "planner/geometry/polygon.hpp"
#include "planner/geometry/segment_search.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::vcst {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Golden-section stop on the segment parameter t in [0, 1].
// Rejection sampling: tries per point before falling back to a uniform workspace point.
constexpr int kMaxGmmTries = 1000;
constexpr int kMaxUniformTries = 1000000;

double log_normal(const Gaussian2& g, Vec2 p) {
  const double det = g.cxx * g.cyy - g.cxy * g.cxy;
  const Vec2 d = p - g.mean;
  const double q = (g.cyy * d.x * d.x - 2.0 * g.cxy * d.x * d.y + g.cxx * d.y * d.y) / det;
  return -0.5 * q - std::log(2.0 * kPi) - 0.5 * std::log(det);
}

}  // namespace

double gmm_log_likelihood(const Gmm& gmm, const std::vector<Vec2>& points) {
  std::vector<double> terms(gmm.components.size());
  double total = 0.0;
  for (const Vec2& p : points) {
    // log-sum-exp: far from every mean the densities underflow, their logs do not.
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const Gaussian2& g = gmm.components[k];
      terms[k] = std::log(g.weight) + log_normal(g, p);
      top = std::max(top, terms[k]);
    }
    double sum = 0.0;
    for (const double t : terms) sum += std::exp(t - top);
    total += top + std::log(sum);
  }
  return total;
}

double gmm_density(const Gmm& gmm, Vec2 p) {
  double sum = 0.0;
  for (const Gaussian2& g : gmm.components) sum += g.weight * std::exp(log_normal(g, p));
  return sum;
}

double relay_objective(const Gmm& gmm, Vec2 q) {
  double sum = 0.0;
  for (const Gaussian2& g : gmm.components) sum += g.weight * distance(q, g.mean);
  return sum;
}

Vec2 demand_relay_point(Vec2 a, Vec2 b, const Gmm& gmm) {
  if (gmm.components.empty()) return a;
  return geometry::minimise_on_segment(a, b, [&](Vec2 q) { return relay_objective(gmm, q); });
}

namespace {

// Portable draws shared with the world sampler (planner/world/world.hpp): a 53-bit uniform and
// Marsaglia's polar normals, the same stream on every standard library.
using world::standard_normal2;
using world::uniform01;

const Gaussian2& pick_component(const Gmm& gmm, std::mt19937_64& rng) {
  double total = 0.0;
  for (const Gaussian2& g : gmm.components) total += g.weight;
  const double u = uniform01(rng) * total;
  double acc = 0.0;
  for (const Gaussian2& g : gmm.components) {
    acc += g.weight;
    if (u < acc) return g;
  }
  return gmm.components.back();  // u rounded up to the total
}

// mean + L z with L the Cholesky factor of the 2x2 covariance.
Vec2 draw_gaussian(const Gaussian2& g, std::mt19937_64& rng) {
  const Vec2 z = standard_normal2(rng);
  const double l11 = std::sqrt(std::max(g.cxx, 0.0));
  const double l21 = l11 > 0.0 ? g.cxy / l11 : 0.0;
  const double l22 = std::sqrt(std::max(g.cyy - l21 * l21, 0.0));
  return {g.mean.x + l11 * z.x, g.mean.y + l21 * z.x + l22 * z.y};
}

// Uniform point of the convex workspace by rejection from its bounding box; the vertex
// centroid (inside a convex polygon) if a sliver defeats the bounded rejection.
Vec2 uniform_in(const std::vector<Vec2>& ccw, const geometry::Box& box, std::mt19937_64& rng) {
  for (int i = 0; i < kMaxUniformTries; ++i) {
    const double x = box.lo.x + uniform01(rng) * (box.hi.x - box.lo.x);
    const double y = box.lo.y + uniform01(rng) * (box.hi.y - box.lo.y);
    if (geometry::convex_contains(ccw, {x, y}, 0.0)) return {x, y};
  }
  Vec2 sum;
  for (const Vec2& v : ccw) sum = sum + v;
  return (1.0 / static_cast<double>(ccw.size())) * sum;
}

}  // namespace

std::vector<Vec2> sample_gmm(const Gmm& gmm, int count, const std::vector<Vec2>& workspace,
                             std::mt19937_64& rng) {
  std::vector<Vec2> out;
  if (count <= 0 || workspace.empty()) return out;
  out.reserve(static_cast<std::size_t>(count));
  const std::vector<Vec2> ccw = geometry::counter_clockwise(workspace);
  const geometry::Box box = geometry::bounding_box(ccw);
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int t = 0; t < kMaxGmmTries && !placed && !gmm.components.empty(); ++t) {
      const Vec2 p = draw_gaussian(pick_component(gmm, rng), rng);
      if (geometry::convex_contains(ccw, p, 0.0)) {
        out.push_back(p);
        placed = true;
      }
    }
    if (!placed) out.push_back(uniform_in(ccw, box, rng));
  }
  return out;
}

}  // namespace relayfleet::vcst
