#include "planner/geometry/segment_search.hpp"

namespace relayfleet::geometry {

Vec2 minimise_on_segment(Vec2 a, Vec2 b, const std::function<double(Vec2)>& f) {
  if (a == b) return a;
  const Vec2 d = b - a;
  const auto at = [&](double t) { return f(a + t * d); };

  // Golden section: f is convex in t, so on ties a minimiser lies in both halves and the
  // bracket always keeps one. ~58 evaluations bring the bracket below 1e-12.
  constexpr double kInvPhi = 0.61803398874989484820;
  constexpr double kTolerance = 1e-12;
  double lo = 0.0, hi = 1.0;
  double c = hi - kInvPhi * (hi - lo), e = lo + kInvPhi * (hi - lo);
  double fc = at(c), fe = at(e);
  for (int it = 0; it < 200 && hi - lo > kTolerance; ++it) {
    if (fc <= fe) {
      hi = e;
      e = c;
      fe = fc;
      c = hi - kInvPhi * (hi - lo);
      fc = at(c);
    } else {
      lo = c;
      c = e;
      fc = fe;
      e = lo + kInvPhi * (hi - lo);
      fe = at(e);
    }
  }
  Vec2 best = a + (0.5 * (lo + hi)) * d;
  double f_best = f(best);
  const auto consider = [&](Vec2 q) {
    const double fq = f(q);
    if (fq < f_best) {
      best = q;
      f_best = fq;
    }
  };
  consider(a + c * d);
  consider(a + e * d);
  consider(a);
  consider(b);
  return best;
}

}  // namespace relayfleet::geometry
