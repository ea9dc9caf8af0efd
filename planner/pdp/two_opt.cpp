#include "planner/pdp/two_opt.hpp"

#include <algorithm>
#include <vector>

#include "planner/limits/reach.hpp"

namespace relayfleet::pdp {
namespace {

constexpr double kImprovement = 1e-9;  // m

struct Reversal {
  double delta = 0.0;  // m, < 0 when it helps
  int from = -1;       // first stop reversed
  int to = -1;         // last stop reversed
};

// The best reversal of stops [a, b]: prev(a) -> s_b ... s_a -> next(b) replaces
// prev(a) -> s_a ... s_b -> next(b); the stretch's own length is the same either way.
Reversal best_reversal(const Problem& p, const Route& r, int max_length) {
  const Vehicle& v = p.vehicles[r.robot];
  const int n = static_cast<int>(r.stops.size());
  thread_local std::vector<int> picked_at;  // position of each request's pickup in the stretch
  if (picked_at.size() != p.requests.size()) picked_at.assign(p.requests.size(), -1);
  Reversal best;
  for (int a = 0; a + 1 < n; ++a) {
    const Vec2 before = a == 0 ? v.start : stop_point(p, r.stops[a - 1]);
    const Vec2 first = stop_point(p, r.stops[a]);
    const int load_in = a == 0 ? 0 : r.load[a - 1];
    int peak = load_in;  // highest load on the reversed stretch so far (none yet: the load in)
    std::vector<int> opened;
    for (int b = a; b < n && b - a < max_length; ++b) {
      const Stop s = r.stops[b];
      const int size = p.requests[s.request].size;
      if (!s.pickup && picked_at[s.request] >= 0) break;  // its pickup is in the stretch
      if (s.pickup) {
        picked_at[s.request] = b;
        opened.push_back(s.request);
      }
      // Reversed, s_b comes first: every later load on the stretch shifts by its change.
      const int change = s.pickup ? size : -size;
      peak = change + std::max(load_in, peak);
      if (peak > v.capacity) continue;  // a later delivery may bring it down again
      if (b == a) continue;
      const Vec2 last = stop_point(p, s);
      double delta = p.dist(before, last) - p.dist(before, first);
      if (b + 1 < n) {
        const Vec2 next = stop_point(p, r.stops[b + 1]);
        delta += p.dist(first, next) - p.dist(last, next);
      } else if (v.has_end) {
        delta += p.dist(first, v.end) - p.dist(last, v.end);
      }
      if (delta >= best.delta - kImprovement) continue;
      if (b + 1 == n && p.deadline < kUnlimited) {
        // The last stop changes: the time to it may grow though the route shortens.
        const double end_new = v.has_end ? p.dist(first, v.end) : 0.0;
        const double to_last = r.distance + delta - end_new;
        const double t = to_last / v.speed + static_cast<double>(n) * p.service_time;
        if (!limits::within_limit(t, p.deadline)) continue;
      }
      best = {delta, a, b};
    }
    for (int k : opened) picked_at[k] = -1;
  }
  return best;
}

}  // namespace

double two_opt(const Problem& p, int max_length, Route* r) {
  double saved = 0.0;
  while (true) {
    const Reversal best = best_reversal(p, *r, max_length);
    if (best.from < 0) break;
    std::reverse(r->stops.begin() + best.from, r->stops.begin() + best.to + 1);
    refresh(p, r);
    saved -= best.delta;
  }
  return saved;
}

}  // namespace relayfleet::pdp
