#include "planner/relay/relay_points.hpp"

#include <algorithm>
#include <utility>

#include "planner/geometry/segment_search.hpp"
#include "planner/limits/zones.hpp"
#include "planner/relay/handoff_span.hpp"
#include "planner/relay/legs.hpp"

namespace relayfleet::relay {
namespace {

constexpr double kImprovement = 1e-9;  // m, the least a move must save

// True when the stop happens at relay point i of its request (its leg's start or end there).
bool at_point(const pdp::Problem& p, const pdp::Stop& stop, int i) {
  const pdp::Request& q = p.requests[stop.request];
  if (stop.pickup) return stop.leg != 2 && q.from_relay == i;
  return stop.leg != 1 && q.to_relay == i;
}

// m, the route's length with relay point i at x.
double length_with(const pdp::Problem& p, const pdp::Route& route, int i, Vec2 x) {
  const pdp::Vehicle& v = p.vehicles[route.robot];
  Vec2 at = v.start;
  double d = 0.0;
  for (const pdp::Stop& stop : route.stops) {
    const Vec2 next = at_point(p, stop, i) ? x : pdp::stop_point(p, stop);
    d += distance(at, next);
    at = next;
  }
  if (v.has_end) d += distance(at, v.end);
  return d;
}

}  // namespace

int place_relay_points(const Scenario& s, pdp::Problem* p, pdp::Solution* sol) {
  if (!s.has_zones() || p->relay_points.empty()) return 0;
  const double tol = limits::zone_tolerance(s);
  const auto edges = limits::shared_edges(s.zones, 1e3 * tol);
  std::vector<std::vector<int>> zones_of(p->vehicles.size());
  for (int z = 0; z < static_cast<int>(s.zones.size()); ++z) {
    for (int r : s.zones[z].robots) zones_of[r].push_back(z);
  }
  const int points = static_cast<int>(p->relay_points.size());
  std::vector<std::vector<int>> routes_at(points);  // robots with a stop at each point
  for (const pdp::Route& route : sol->routes) {
    for (const pdp::Stop& stop : route.stops) {
      const pdp::Request& q = p->requests[stop.request];
      for (int i : {q.from_relay, q.to_relay}) {
        if (i >= 0 && at_point(*p, stop, i)) routes_at[i].push_back(route.robot);
      }
    }
  }
  int moved = 0;
  for (int i = 0; i < points; ++i) {
    auto& robots = routes_at[i];
    std::sort(robots.begin(), robots.end());
    robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
    if (robots.size() < 2) continue;
    const Vec2 here = p->relay_points[i];
    // An edge through the point between two zones that hold every robot met there.
    const limits::SharedEdge* edge = nullptr;
    for (const auto& e : edges) {
      if (distance(closest_on_segment(here, e.p, e.q), here) > 1e3 * tol) continue;
      const bool holds = std::all_of(robots.begin(), robots.end(), [&](int m) {
        return std::any_of(zones_of[m].begin(), zones_of[m].end(),
                           [&](int z) { return z == e.a || z == e.b; });
      });
      if (holds) {
        edge = &e;
        break;
      }
    }
    if (edge == nullptr) continue;
    const Span span = handoff_span(*edge, s.zones, kHandoffClearance);
    auto cost = [&](Vec2 x) {
      double d = 0.0;
      for (int m : robots) d += length_with(*p, sol->routes[m], i, x);
      return d;
    };
    const Vec2 best = geometry::minimise_on_segment(span.p, span.q, cost);
    if (cost(best) >= cost(here) - kImprovement) continue;
    // Move it, and keep the move only when every rule still holds.
    auto put = [&](Vec2 x) {
      p->relay_points[i] = x;
      for (pdp::Request& q : p->requests) {
        if (q.from_relay == i) q.pickup = x;
        if (q.to_relay == i) q.delivery = x;
      }
      for (int m : robots) pdp::refresh(*p, &sol->routes[m]);
      pdp::update_distance(sol);
    };
    put(best);
    const bool ok = std::all_of(robots.begin(), robots.end(), [&](int m) {
      return pdp::within_limits(*p, sol->routes[m]);
    });
    if (ok && timed_ok(*p, *sol)) {
      ++moved;
    } else {
      put(here);
    }
  }
  return moved;
}

}  // namespace relayfleet::relay
