#include "planner/pdp/solution.hpp"

#include <algorithm>

#include "planner/pdp/tail_swap.hpp"
#include "planner/pdp/two_opt.hpp"

namespace relayfleet::pdp {
namespace {

constexpr double kImprovement = 1e-9;  // m, the least a move must save to be taken

// Neighbours tried for an exchange.
constexpr int kExchangeNeighbours = 8;
// Longest stretch of stops 2-opt reverses.
constexpr int kTwoOptLength = 24;
// Fleets up to this size try a tail swap of a touched route with every other route (idle robots
// included, which a one-depot scenario needs to spread its trips); larger ones
// with the routes of its requests' candidates.
constexpr int kAllPartnersFleet = 50;

bool servable_by(const Problem& p, int request, int robot) {
  const auto& robots = p.requests[request].robots;
  return std::binary_search(robots.begin(), robots.end(), robot);
}

// Inserts r into route m at its best place; false (nothing changes) when it has no room.
bool insert_into(const Problem& p, int r, int m, Solution* s) {
  const Insertion at = best_insertion(p, s->routes[m], r);
  if (at.delta == kUnlimited) return false;
  s->distance += at.delta;
  insert_request(p, r, at, &s->routes[m]);
  s->route_of[r] = m;
  return true;
}

// Takes r out of its route (or both of its legs' routes) without listing it as left out.
void take_out(const Problem& p, int r, Solution* s) {
  for (int m : {s->route_of[r], is_split(*s, r) ? s->second_of[r] : -1}) {
    if (m < 0) continue;
    Route& route = s->routes[m];
    const double before = route.distance;
    remove_request(p, r, &route);
    s->distance += route.distance - before;
  }
  s->route_of[r] = -1;
  if (!s->second_of.empty()) s->second_of[r] = -1;
}

// The cheapest insertion of r among its candidates: robot and place; robot -1 when none.
int cheapest_robot(const Problem& p, const Solution& s, int r, const std::vector<int>& robots,
                   double blink, Rng& rng, Insertion* best) {
  int robot = -1;
  *best = {};
  for (int m : robots) {
    if (blink > 0.0 && rng.unit() < blink) continue;
    const Insertion at = best_insertion(p, s.routes[m], r);
    if (at.delta < best->delta) {
      *best = at;
      robot = m;
    }
  }
  return robot;
}

void relocate(const Problem& p, int r, Rng& rng, Solution* s) {
  const int from = s->route_of[r];
  if (from < 0 || is_split(*s, r)) return;
  const Route kept = s->routes[from];
  const double before = s->distance;
  take_out(p, r, s);
  std::vector<int> robots;
  candidate_robots(p, *s, r, &robots);
  if (std::find(robots.begin(), robots.end(), from) == robots.end()) robots.push_back(from);
  Insertion at;
  const int m = cheapest_robot(p, *s, r, robots, 0.0, rng, &at);
  if (m >= 0 && s->distance + at.delta < before - kImprovement) {
    s->distance += at.delta;
    insert_request(p, r, at, &s->routes[m]);
    s->route_of[r] = m;
    return;
  }
  s->routes[from] = kept;
  s->route_of[r] = from;
  s->distance = before;
}

void exchange(const Problem& p, int a, Solution* s) {
  for (int i = 0; i < kExchangeNeighbours && i < static_cast<int>(p.neighbours[a].size()); ++i) {
    const int b = p.neighbours[a][i];
    const int ra = s->route_of[a], rb = s->route_of[b];
    // The same route too: between two of its trips when both are full.
    if (ra < 0 || rb < 0 || is_split(*s, a) || is_split(*s, b)) continue;
    if (!servable_by(p, a, rb) || !servable_by(p, b, ra)) continue;
    const Route keep_a = s->routes[ra], keep_b = s->routes[rb];
    const double before = s->distance;
    take_out(p, a, s);
    take_out(p, b, s);
    const bool ok = insert_into(p, a, rb, s) && insert_into(p, b, ra, s);
    if (ok && s->distance < before - kImprovement) return;
    s->routes[ra] = keep_a;
    s->routes[rb] = keep_b;
    s->route_of[a] = ra;
    s->route_of[b] = rb;
    s->distance = before;
  }
}

}  // namespace

Solution empty_solution(const Problem& p) {
  Solution s;
  for (int m = 0; m < static_cast<int>(p.vehicles.size()); ++m) {
    s.routes.push_back(empty_route(p, m));
  }
  s.route_of.assign(p.requests.size(), -1);
  if (!p.hubs.empty()) s.second_of.assign(p.requests.size(), -1);
  for (int r = 0; r < static_cast<int>(p.requests.size()); ++r) s.unassigned.push_back(r);
  update_distance(&s);
  return s;
}

bool better(const Solution& a, const Solution& b) {
  if (a.unassigned.size() != b.unassigned.size()) return a.unassigned.size() < b.unassigned.size();
  return a.distance < b.distance - kImprovement;
}

void candidate_robots(const Problem& p, const Solution& s, int r, std::vector<int>* robots) {
  robots->clear();
  if (p.all_routes) {
    *robots = p.requests[r].robots;
    return;
  }
  // A stamp per robot marks those already listed, without clearing between calls.
  thread_local std::vector<unsigned> seen;
  thread_local unsigned stamp = 0;
  if (seen.size() != p.vehicles.size()) seen.assign(p.vehicles.size(), 0);
  if (++stamp == 0) {
    std::fill(seen.begin(), seen.end(), 0);
    stamp = 1;
  }
  const auto add = [&](int m) {
    if (m < 0 || seen[m] == stamp || !servable_by(p, r, m)) return;
    seen[m] = stamp;
    robots->push_back(m);
  };
  for (int m : p.near_robots[r]) add(m);
  for (int n : p.neighbours[r]) add(s.route_of[n]);
}

bool insert_best(const Problem& p, int r, double blink, Rng& rng, Solution* s) {
  std::vector<int> robots;
  candidate_robots(p, *s, r, &robots);
  Insertion at;
  int m = cheapest_robot(p, *s, r, robots, blink, rng, &at);
  if (m < 0 && (blink > 0.0 || !p.all_routes)) {
    m = cheapest_robot(p, *s, r, p.requests[r].robots, 0.0, rng, &at);
  }
  if (m < 0) {
    s->unassigned.push_back(r);
    return false;
  }
  s->distance += at.delta;
  insert_request(p, r, at, &s->routes[m]);
  s->route_of[r] = m;
  return true;
}

void remove(const Problem& p, int r, Solution* s) {
  if (s->route_of[r] < 0) return;
  take_out(p, r, s);
  s->unassigned.push_back(r);
}

bool is_split(const Solution& s, int r) { return !s.second_of.empty() && s.second_of[r] >= 0; }

void assign_stop(const Stop& stop, int m, Solution* s) {
  (stop.leg == 2 ? s->second_of : s->route_of)[stop.request] = m;
}

void update_distance(Solution* s) {
  s->distance = 0.0;
  for (const Route& r : s->routes) s->distance += r.distance;
}

void local_search(const Problem& p, const std::vector<int>& requests, Rng& rng, Solution* s) {
  for (int r : requests) relocate(p, r, rng, s);
  for (int r : requests) exchange(p, r, s);
  // 2-opt on every route the moves touched, each once.
  std::vector<int> routes;
  for (int r : requests) {
    if (s->route_of[r] >= 0) routes.push_back(s->route_of[r]);
  }
  std::sort(routes.begin(), routes.end());
  routes.erase(std::unique(routes.begin(), routes.end()), routes.end());
  for (int m : routes) s->distance -= two_opt(p, kTwoOptLength, &s->routes[m]);
  std::vector<int> partners, near;
  for (int m : routes) {
    partners.clear();
    if (static_cast<int>(p.vehicles.size()) <= kAllPartnersFleet) {
      for (int o = 0; o < static_cast<int>(p.vehicles.size()); ++o) partners.push_back(o);
    } else {
      for (const Stop& stop : s->routes[m].stops) {
        if (!stop.pickup) continue;
        candidate_robots(p, *s, stop.request, &near);
        partners.insert(partners.end(), near.begin(), near.end());
      }
      std::sort(partners.begin(), partners.end());
      partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    }
    for (int o : partners) {
      if (o != m) tail_swap(p, m, o, s);  // updates the distance itself
    }
  }
}

}  // namespace relayfleet::pdp
