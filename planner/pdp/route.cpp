#include "planner/pdp/route.hpp"

#include <algorithm>
#include <utility>

#include "planner/limits/reach.hpp"

namespace relayfleet::pdp {
namespace {

// The point before position i (the start for i = 0).
Vec2 before(const Problem& p, const Route& r, int i) {
  return i == 0 ? p.vehicles[r.robot].start : r.point[i - 1];
}

// The leg (m) from `a` to what follows position i: stop i, else the end, else nothing.
double leg_to_next(const Problem& p, const Route& r, int i, Vec2 a) {
  if (i < static_cast<int>(r.stops.size())) return p.dist(a, r.point[i]);
  const Vehicle& v = p.vehicles[r.robot];
  return v.has_end ? p.dist(a, v.end) : 0.0;
}

// The leg (m) into position i as the route is: into stop i, else the drive to the end (0 without).
double leg_at(const Route& r, int i) {
  return i < static_cast<int>(r.stops.size()) ? r.leg[i] : r.distance - r.to_last;
}

int load_before(const Route& r, int i) { return i == 0 ? 0 : r.load[i - 1]; }

}  // namespace

Vec2 stop_point(const Problem& p, Stop s) {
  if (at_hub(s)) return p.hubs[s.hub];
  const Request& r = p.requests[s.request];
  return s.pickup ? r.pickup : r.delivery;
}

Carry whole(const Problem& p, int request) {
  const Request& r = p.requests[request];
  return {Stop{request, true}, Stop{request, false}, r.pickup, r.delivery, r.size};
}

Carry leg_of(const Problem& p, int request, int leg, int hub) {
  Carry c;
  c.pickup = Stop{request, true, leg, hub};
  c.delivery = Stop{request, false, leg, hub};
  c.from = stop_point(p, c.pickup);
  c.to = stop_point(p, c.delivery);
  c.size = p.requests[request].size;
  return c;
}

void refresh(const Problem& p, Route* r) {
  const Vehicle& v = p.vehicles[r->robot];
  r->load.resize(r->stops.size());
  r->at.resize(r->stops.size());
  r->leg.resize(r->stops.size());
  r->point.resize(r->stops.size());
  Vec2 at = v.start;
  double length = 0.0;
  int load = 0;
  for (std::size_t i = 0; i < r->stops.size(); ++i) {
    const Stop s = r->stops[i];
    const Vec2 q = stop_point(p, s);
    r->point[i] = q;
    r->leg[i] = p.dist(at, q);
    length += r->leg[i];
    at = q;
    load += s.pickup ? p.requests[s.request].size : -p.requests[s.request].size;
    r->load[i] = load;
    r->at[i] = length;
  }
  r->to_last = length;
  r->distance = length + (v.has_end ? p.dist(at, v.end) : 0.0);
  r->duration = length / v.speed + static_cast<double>(r->stops.size()) * p.service_time;
}

Route empty_route(const Problem& p, int robot) {
  Route r;
  r.robot = robot;
  refresh(p, &r);
  return r;
}

bool within_limits(const Problem& p, const Route& r) {
  const Vehicle& v = p.vehicles[r.robot];
  return limits::within_limit(r.distance, v.range) &&
         (r.stops.empty() || limits::within_limit(r.duration, p.deadline));
}

Insertion best_insertion(const Problem& p, const Route& r, int request) {
  return best_insertion(p, r, whole(p, request));
}

Insertion best_insertion(const Problem& p, const Route& r, const Carry& q) {
  const Vehicle& v = p.vehicles[r.robot];
  const int n = static_cast<int>(r.stops.size());
  const int free = v.capacity - q.size;
  if (free < 0) return {};
  // Delivery cost before position j, for j > pickup position (independent of it).
  thread_local std::vector<double> dd;
  dd.resize(n + 1);
  for (int j = 0; j <= n; ++j) {
    const Vec2 a = before(p, r, j);
    dd[j] = p.dist(a, q.to) + leg_to_next(p, r, j, q.to) - leg_at(r, j);
  }
  const double end_leg_new = v.has_end ? p.dist(q.to, v.end) : 0.0;
  const double services = 2.0 * p.service_time;
  const bool timed = p.deadline < kUnlimited;
  // Two groups: the delivery last (the drive to the end changes) or not; within each group the
  // duration grows with delta, so each group's cheapest position is the one to check.
  Insertion best[2];
  // From the last position down, the deliveries j > i that keep the load within capacity form
  // a window (i, s], s the first stop from i on with no room; its cheapest entry before the last
  // position and whether the last position is in it are carried from i + 1 to i.
  double mid = kUnlimited;  // cheapest dd[j] in the window, j < n
  int mid_at = -1;
  bool last_in = false;  // j = n in the window
  for (int i = n; i >= 0; --i) {
    if (i < n) {
      if (r.load[i] > free) {
        mid = kUnlimited;
        mid_at = -1;
        last_in = false;
      } else if (i + 1 == n) {
        last_in = true;
      } else if (dd[i + 1] < mid) {
        mid = dd[i + 1];
        mid_at = i + 1;
      }
    }
    if (load_before(r, i) > free) continue;
    const Vec2 a = before(p, r, i);
    const double direct = leg_at(r, i);
    // Delivery right after the pickup.
    const double adjacent =
        p.dist(a, q.from) + p.dist(q.from, q.to) + leg_to_next(p, r, i, q.to) - direct;
    Insertion& g0 = best[i == n ? 1 : 0];
    if (adjacent <= g0.delta) g0 = {adjacent, i, i};
    if (i == n) continue;
    const double pick = p.dist(a, q.from) + leg_to_next(p, r, i, q.from) - direct;
    if (mid_at >= 0 && pick + mid <= best[0].delta) best[0] = {pick + mid, i, mid_at};
    if (last_in && pick + dd[n] <= best[1].delta) best[1] = {pick + dd[n], i, n};
  }
  Insertion out;
  for (int g = 0; g < 2; ++g) {
    const Insertion& c = best[g];
    if (c.delta == kUnlimited) continue;
    if (!limits::within_limit(r.distance + c.delta, v.range)) continue;
    if (timed) {
      // The drive to the end is not part of the duration: the delivery last replaces it.
      const double to_last = g == 1 ? r.distance + c.delta - end_leg_new : r.to_last + c.delta;
      const double duration =
          to_last / v.speed + static_cast<double>(n) * p.service_time + services;
      if (!limits::within_limit(duration, p.deadline)) continue;
    }
    if (c.delta < out.delta) out = c;
  }
  return out;
}

void insert_request(const Problem& p, int request, const Insertion& at, Route* r) {
  insert_carry(p, whole(p, request), at, r);
}

void insert_carry(const Problem& p, const Carry& c, const Insertion& at, Route* r) {
  // Delivery first: its index refers to the route before either insertion.
  r->stops.insert(r->stops.begin() + at.delivery_at, c.delivery);
  r->stops.insert(r->stops.begin() + at.pickup_at, c.pickup);
  refresh(p, r);
}

bool remove_request(const Problem& p, int request, Route* r) {
  const auto before_size = r->stops.size();
  std::erase_if(r->stops, [request](const Stop& s) { return s.request == request; });
  if (r->stops.size() == before_size) return false;
  refresh(p, r);
  return true;
}

std::vector<std::pair<int, double>> removal_savings(const Problem& p, const Route& r) {
  const int n = static_cast<int>(r.stops.size());
  std::vector<std::pair<int, double>> out;
  // Position of each request's delivery, found by a forward scan from its pickup.
  for (int a = 0; a < n; ++a) {
    if (!r.stops[a].pickup) continue;
    const int k = r.stops[a].request;
    int b = a + 1;
    while (r.stops[b].request != k) ++b;
    const Vec2 pa = before(p, r, a);
    const Vec2 pk = stop_point(p, r.stops[a]);
    const Vec2 dk = stop_point(p, r.stops[b]);
    double saving = 0.0;
    if (b == a + 1) {
      saving = p.dist(pa, pk) + p.dist(pk, dk) + leg_to_next(p, r, b + 1, dk) -
               leg_to_next(p, r, b + 1, pa);
    } else {
      const Vec2 after_pick = stop_point(p, r.stops[a + 1]);
      const Vec2 pb = stop_point(p, r.stops[b - 1]);
      saving = p.dist(pa, pk) + p.dist(pk, after_pick) - p.dist(pa, after_pick) + p.dist(pb, dk) +
               leg_to_next(p, r, b + 1, dk) - leg_to_next(p, r, b + 1, pb);
    }
    out.emplace_back(k, saving);
  }
  return out;
}

}  // namespace relayfleet::pdp
