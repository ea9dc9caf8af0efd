#include "planner/pdp/problem.hpp"

#include <algorithm>
#include <utility>

#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::pdp {
namespace {

// Fleets up to this size try every servable robot for every insertion; larger ones only the
// routes of nearby requests and the robots starting nearest (docs/pdp.md, "Candidates").
constexpr int kAllRoutesFleet = 24;
// Robots per request kept as start candidates in a large fleet.
constexpr int kNearRobots = 4;

std::vector<int> nearest(const std::vector<std::pair<double, int>>& all, int count) {
  std::vector<std::pair<double, int>> keep = all;
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(count, keep.size()));
  std::partial_sort(keep.begin(), keep.begin() + n, keep.end());
  std::vector<int> out;
  for (std::ptrdiff_t i = 0; i < n; ++i) out.push_back(keep[i].second);
  return out;
}

}  // namespace

double relatedness(const Problem& p, int a, int b) {
  const Request& x = p.requests[a];
  const Request& y = p.requests[b];
  return p.dist(x.pickup, y.pickup) + p.dist(x.delivery, y.delivery);
}

DirectTrip direct_trip(const Problem& p, int robot, int request) {
  const Vehicle& v = p.vehicles[robot];
  const Request& r = p.requests[request];
  DirectTrip t;
  const double loaded = p.dist(v.start, r.pickup) + p.dist(r.pickup, r.delivery);
  t.delivered = loaded / v.speed + 2.0 * p.service_time;
  t.distance = loaded + (v.has_end ? p.dist(r.delivery, v.end) : 0.0);
  return t;
}

double hub_detour(const Problem& p, int request, int hub) {
  const Request& q = p.requests[request];
  return p.dist(q.pickup, p.hubs[hub]) + p.dist(p.hubs[hub], q.delivery) -
         p.dist(q.pickup, q.delivery);
}

bool may_carry_leg(const Problem& p, int request, int leg, int hub, int robot) {
  const std::size_t m = p.vehicles.size();
  const auto& end = leg == 1 ? p.may_pickup : p.may_deliver;
  return end[request * m + robot] && p.may_hub[hub * m + robot];
}

Problem make_problem(const Scenario& s, int neighbour_count, const std::vector<Vec2>& hubs) {
  std::vector<Request> requests(s.packages());
  for (int k = 0; k < s.packages(); ++k) {
    requests[k].pickup = s.origin_of(k);
    requests[k].delivery = s.goals[k];
    requests[k].size = s.size_of(k);
    requests[k].package = k;
  }
  return problem_of(s, std::move(requests), {}, neighbour_count, hubs);
}

Problem problem_of(const Scenario& s, std::vector<Request> requests,
                   std::vector<Vec2> relay_points, int neighbour_count,
                   const std::vector<Vec2>& hubs) {
  Problem p;
  p.metric = paths::metric_of(s);
  p.hubs = hubs;
  p.relay_points = std::move(relay_points);
  p.packages = s.packages();
  p.service_time = s.service_time;
  p.deadline = s.deadline;
  for (int m = 0; m < s.fleet_size(); ++m) {
    Vehicle v;
    v.start = s.robots[m];
    if (const auto end = s.end_of(m)) {
      v.has_end = true;
      v.end = *end;
    }
    v.capacity = s.capacity_of(m);
    v.speed = s.speed_of(m);
    v.range = s.range_of(m);
    p.vehicles.push_back(v);
  }
  const int n = static_cast<int>(requests.size());
  const auto robots = static_cast<std::size_t>(s.fleet_size());
  p.requests = std::move(requests);
  if (!hubs.empty()) {
    p.may_pickup.assign(n * robots, 0);
    p.may_deliver.assign(n * robots, 0);
    p.may_hub.assign(hubs.size() * robots, 0);
    for (std::size_t h = 0; h < hubs.size(); ++h) {
      for (std::size_t m = 0; m < robots; ++m) {
        p.may_hub[h * robots + m] = limits::robot_may_be_at(s, static_cast<int>(m), hubs[h]);
      }
    }
  }
  for (int k = 0; k < n; ++k) {
    Request& r = p.requests[k];
    r.robots.clear();
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (r.size > p.vehicles[m].capacity) continue;
      const bool at_pickup = limits::robot_may_be_at(s, m, r.pickup);
      const bool at_delivery = limits::robot_may_be_at(s, m, r.delivery);
      if (!hubs.empty()) {
        p.may_pickup[k * robots + m] = at_pickup;
        p.may_deliver[k * robots + m] = at_delivery;
      }
      if (!at_pickup || !at_delivery) continue;
      const DirectTrip t = direct_trip(p, m, k);
      if (!limits::within_limit(t.distance, p.vehicles[m].range) ||
          !limits::within_limit(t.delivered, p.deadline)) {
        continue;
      }
      r.robots.push_back(m);
    }
  }
  p.zoned = s.has_zones();
  p.all_routes = s.fleet_size() <= kAllRoutesFleet;
  p.neighbours.resize(n);
  p.near_robots.resize(n);
  std::vector<std::pair<double, int>> row;
  for (int a = 0; a < n; ++a) {
    row.clear();
    for (int b = 0; b < n; ++b) {
      if (b != a) row.emplace_back(relatedness(p, a, b), b);
    }
    p.neighbours[a] = nearest(row, neighbour_count);
    row.clear();
    for (int m : p.requests[a].robots) {
      row.emplace_back(p.dist(p.vehicles[m].start, p.requests[a].pickup), m);
    }
    p.near_robots[a] = nearest(row, kNearRobots);
  }
  return p;
}

}  // namespace relayfleet::pdp
