#include "planner/pdp/tail_swap.hpp"

#include <algorithm>
#include <vector>

#include "planner/limits/reach.hpp"

namespace relayfleet::pdp {
namespace {

constexpr double kImprovement = 1e-9;  // m

// One side of a cut after stop i (-1: before the first stop) of a route whose robot is empty
// there: its head (stops 0..i) and its tail (stops i+1..).
struct Cut {
  int i = -1;
  double head_length = 0.0;  // m, start -> stop i
  Vec2 head_last;            // stop i, or the start
  int tail_count = 0;
  double tail_length = 0.0;  // m, stop i+1 -> the last stop
  Vec2 tail_first;
  Vec2 tail_last;
  int tail_peak = 0;  // highest load on the tail
};

std::vector<Cut> cuts_of(const Problem& p, const Route& r) {
  const int n = static_cast<int>(r.stops.size());
  std::vector<int> peak(n + 1, 0);
  for (int i = n - 1; i >= 0; --i) peak[i] = std::max(peak[i + 1], r.load[i]);
  std::vector<Cut> out;
  for (int i = -1; i < n; ++i) {
    if (i >= 0 && r.load[i] != 0) continue;
    Cut c;
    c.i = i;
    c.head_length = i < 0 ? 0.0 : r.at[i];
    c.head_last = i < 0 ? p.vehicles[r.robot].start : stop_point(p, r.stops[i]);
    c.tail_count = n - 1 - i;
    if (c.tail_count > 0) {
      c.tail_length = r.at[n - 1] - r.at[i + 1];
      c.tail_first = stop_point(p, r.stops[i + 1]);
      c.tail_last = stop_point(p, r.stops[n - 1]);
      c.tail_peak = peak[i + 1];
    }
    out.push_back(c);
  }
  return out;
}

// The route of robot v made of `head` (of its own route) and `tail` (of the other), as its
// distance (m), or kUnlimited when it breaks a limit.
double joined(const Problem& p, const Vehicle& v, const Cut& head, const Cut& tail, int stops) {
  if (tail.tail_peak > v.capacity) return kUnlimited;
  double to_last = head.head_length;
  Vec2 last = head.head_last;
  if (tail.tail_count > 0) {
    to_last += p.dist(head.head_last, tail.tail_first) + tail.tail_length;
    last = tail.tail_last;
  }
  const double length = to_last + (v.has_end ? p.dist(last, v.end) : 0.0);
  if (!limits::within_limit(length, v.range)) return kUnlimited;
  if (stops > 0 && p.deadline < kUnlimited &&
      !limits::within_limit(to_last / v.speed + stops * p.service_time, p.deadline)) {
    return kUnlimited;
  }
  return length;
}

// servable[i + 1]: every request of the route's stops after i may be served by `robot`.
std::vector<char> tail_servable(const Problem& p, const Route& r, int robot) {
  const int n = static_cast<int>(r.stops.size());
  std::vector<char> ok(n + 1, 1);
  // Without zones a robot may serve any request its capacity, range and the deadline allow, and
  // the joined routes are checked against those.
  if (!p.zoned) return ok;
  for (int i = n - 1; i >= 0; --i) {
    const Stop& stop = r.stops[i];
    const auto& robots = p.requests[stop.request].robots;
    ok[i] = ok[i + 1] && (stop.leg == 0
                              ? std::binary_search(robots.begin(), robots.end(), robot)
                              : may_carry_leg(p, stop.request, stop.leg, stop.hub, robot));
  }
  return ok;
}

}  // namespace

double tail_swap(const Problem& p, int a, int b, Solution* s) {
  Route& ra = s->routes[a];
  Route& rb = s->routes[b];
  const int na = static_cast<int>(ra.stops.size()), nb = static_cast<int>(rb.stops.size());
  if (na + nb == 0) return 0.0;
  const std::vector<Cut> ca = cuts_of(p, ra), cb = cuts_of(p, rb);
  const std::vector<char> b_to_a = tail_servable(p, rb, a), a_to_b = tail_servable(p, ra, b);
  const Vehicle& va = p.vehicles[a];
  const Vehicle& vb = p.vehicles[b];
  const double before = ra.distance + rb.distance;
  double best = before - kImprovement;
  int best_i = -2, best_j = -2;
  for (const Cut& x : ca) {
    if (!a_to_b[x.i + 1]) continue;
    for (const Cut& y : cb) {
      if (x.tail_count == 0 && y.tail_count == 0) continue;
      if (!b_to_a[y.i + 1]) continue;
      const double da = joined(p, va, x, y, x.i + 1 + y.tail_count);
      if (da >= best) continue;
      const double db = joined(p, vb, y, x, y.i + 1 + x.tail_count);
      if (da + db < best) {
        best = da + db;
        best_i = x.i;
        best_j = y.i;
      }
    }
  }
  if (best_i < -1) return 0.0;
  std::vector<Stop> new_a(ra.stops.begin(), ra.stops.begin() + (best_i + 1));
  new_a.insert(new_a.end(), rb.stops.begin() + (best_j + 1), rb.stops.end());
  std::vector<Stop> new_b(rb.stops.begin(), rb.stops.begin() + (best_j + 1));
  new_b.insert(new_b.end(), ra.stops.begin() + (best_i + 1), ra.stops.end());
  ra.stops = std::move(new_a);
  rb.stops = std::move(new_b);
  refresh(p, &ra);
  refresh(p, &rb);
  for (const Stop& stop : ra.stops) assign_stop(stop, a, s);
  for (const Stop& stop : rb.stops) assign_stop(stop, b, s);
  const double saved = before - (ra.distance + rb.distance);
  s->distance -= saved;
  return saved;
}

}  // namespace relayfleet::pdp
