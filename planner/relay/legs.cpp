#include "planner/relay/legs.hpp"

#include <algorithm>
#include <tuple>
#include <utility>

#include "planner/limits/reach.hpp"

namespace relayfleet::relay {
namespace {

using pdp::Insertion;
using pdp::Problem;
using pdp::Route;
using pdp::Solution;
using pdp::Stop;

// The routes whose robots are tried for request r's legs: every robot in a small fleet, else
// those starting nearest to its pickup and those serving its nearest requests.
void route_candidates(const Problem& p, const Solution& s, int r, std::vector<int>* out) {
  out->clear();
  const int fleet = static_cast<int>(p.vehicles.size());
  if (p.all_routes) {
    for (int m = 0; m < fleet; ++m) out->push_back(m);
    return;
  }
  for (int m : p.near_robots[r]) out->push_back(m);
  for (int n : p.neighbours[r]) {
    if (s.route_of[n] >= 0) out->push_back(s.route_of[n]);
    if (pdp::is_split(s, n)) out->push_back(s.second_of[n]);
  }
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

struct LegAt {
  double delta = kUnlimited;
  int robot = -1;
  Insertion at;
};

}  // namespace

bool timed_ok(const Problem& p, const Solution& s) {
  bool split = false;
  for (int r = 0; r < static_cast<int>(s.second_of.size()); ++r) {
    if (s.second_of[r] < 0) continue;
    if (s.second_of[r] == s.route_of[r]) return false;
    split = true;
  }
  if (split) {
    // One visit per robot and hub: its stops there are consecutive.
    thread_local std::vector<int> seen;
    for (std::size_t m = 0; m < s.routes.size(); ++m) {
      seen.assign(p.hubs.size(), 0);
      int last = -1;
      for (const Stop& stop : s.routes[m].stops) {
        const int h = pdp::at_hub(stop) ? stop.hub : -1;
        if (h >= 0 && h != last && seen[h]++ > 0) return false;
        last = h;
      }
    }
  }
  if (!split && p.deadline >= kUnlimited) return true;
  const int fleet = static_cast<int>(s.routes.size());
  std::vector<std::size_t> next(fleet, 0);
  std::vector<double> time(fleet, 0.0);
  std::vector<double> dropped(p.requests.size(), -1.0);  // s, end of a first leg's drop
  // Advance every robot while its next stop can start; a pass without progress is a cycle of
  // robots waiting on each other (or a second leg whose first is on no route).
  for (bool progress = true; progress;) {
    progress = false;
    for (int m = 0; m < fleet; ++m) {
      const Route& route = s.routes[m];
      const double speed = p.vehicles[m].speed;
      while (next[m] < route.stops.size()) {
        const std::size_t i = next[m];
        const Stop& stop = route.stops[i];
        double t = time[m] + route.leg[i] / speed;
        if (stop.leg == 2 && stop.pickup) {
          if (dropped[stop.request] < 0.0) break;
          t = std::max(t, dropped[stop.request]);
        }
        time[m] = t + p.service_time;
        if (stop.leg == 1 && !stop.pickup) dropped[stop.request] = time[m];
        ++next[m];
        progress = true;
      }
    }
  }
  for (int m = 0; m < fleet; ++m) {
    if (next[m] != s.routes[m].stops.size()) return false;
    if (!s.routes[m].stops.empty() && !limits::within_limit(time[m], p.deadline)) return false;
  }
  return true;
}

std::vector<std::vector<int>> near_hubs(const Problem& p, int count) {
  std::vector<std::vector<int>> out(p.requests.size());
  if (p.hubs.empty()) return out;
  std::vector<std::pair<double, int>> row;
  for (std::size_t r = 0; r < p.requests.size(); ++r) {
    row.clear();
    for (int h = 0; h < static_cast<int>(p.hubs.size()); ++h) {
      row.emplace_back(pdp::hub_detour(p, static_cast<int>(r), h), h);
    }
    const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(count, row.size()));
    std::partial_sort(row.begin(), row.begin() + n, row.end());
    for (std::ptrdiff_t i = 0; i < n; ++i) out[r].push_back(row[i].second);
  }
  return out;
}

std::vector<Placement> placements(const Problem& p, const Solution& s, int r,
                                  const std::vector<int>& hubs, int keep, bool split_only) {
  thread_local std::vector<int> routes;
  route_candidates(p, s, r, &routes);
  std::vector<Placement> out;
  const auto& servable = p.requests[r].robots;
  for (int m : routes) {
    if (split_only) break;
    if (!std::binary_search(servable.begin(), servable.end(), m)) continue;
    const Insertion at = pdp::best_insertion(p, s.routes[m], r);
    if (at.delta < kUnlimited) out.push_back({at.delta, m, at, -1, {}, -1});
  }
  if (!s.second_of.empty()) {
    std::vector<LegAt> firsts, seconds;
    for (int h : hubs) {
      firsts.clear();
      seconds.clear();
      const pdp::Carry one = pdp::leg_of(p, r, 1, h), two = pdp::leg_of(p, r, 2, h);
      for (int m : routes) {
        if (pdp::may_carry_leg(p, r, 1, h, m)) {
          const Insertion at = pdp::best_insertion(p, s.routes[m], one);
          if (at.delta < kUnlimited) firsts.push_back({at.delta, m, at});
        }
        if (pdp::may_carry_leg(p, r, 2, h, m)) {
          const Insertion at = pdp::best_insertion(p, s.routes[m], two);
          if (at.delta < kUnlimited) seconds.push_back({at.delta, m, at});
        }
      }
      for (const LegAt& a : firsts) {
        for (const LegAt& b : seconds) {
          if (a.robot != b.robot) out.push_back({a.delta + b.delta, a.robot, a.at, b.robot, b.at, h});
        }
      }
    }
  }
  const auto key = [](const Placement& x) {
    return std::make_tuple(x.delta, x.second >= 0, x.first, x.second, x.hub);
  };
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(keep, out.size()));
  std::partial_sort(out.begin(), out.begin() + n, out.end(),
                    [&](const Placement& a, const Placement& b) { return key(a) < key(b); });
  out.resize(n);
  return out;
}

void apply(const Problem& p, int r, const Placement& at, Solution* s) {
  auto put = [&](int m, const pdp::Carry& carry, const Insertion& where) {
    Route& route = s->routes[m];
    const double before = route.distance;
    pdp::insert_carry(p, carry, where, &route);
    s->distance += route.distance - before;
  };
  if (at.second < 0) {
    put(at.first, pdp::whole(p, r), at.first_at);
  } else {
    put(at.first, pdp::leg_of(p, r, 1, at.hub), at.first_at);
    put(at.second, pdp::leg_of(p, r, 2, at.hub), at.second_at);
    s->second_of[r] = at.second;
  }
  s->route_of[r] = at.first;
  std::erase(s->unassigned, r);
}

bool insert_timed(const Problem& p, int r, const std::vector<int>& hubs, int tries, Solution* s,
                  cvrp::Rng* rng, double blink, bool split_only) {
  const std::vector<Placement> options = placements(p, *s, r, hubs, tries, split_only);
  for (std::size_t i = 0; i < options.size(); ++i) {
    const Placement& at = options[i];
    if (rng != nullptr && i + 1 < options.size() && rng->unit() < blink) continue;
    const Route first = s->routes[at.first];
    const Route second = at.second >= 0 ? s->routes[at.second] : Route{};
    const double distance = s->distance;
    apply(p, r, at, s);
    if (timed_ok(p, *s)) return true;
    s->routes[at.first] = first;
    if (at.second >= 0) {
      s->routes[at.second] = second;
      s->second_of[r] = -1;
    }
    s->route_of[r] = -1;
    s->distance = distance;
    s->unassigned.push_back(r);
  }
  return false;
}

std::optional<Solution> solution_of(const Problem& p, const Plan& plan) {
  Solution s = pdp::empty_solution(p);
  const int n = static_cast<int>(p.requests.size());
  // The hub of each relay id, -1 when the relay is not one of the problem's hubs.
  std::vector<int> hub_of(plan.relays.size(), -1);
  for (std::size_t i = 0; i < plan.relays.size(); ++i) {
    for (int h = 0; h < static_cast<int>(p.hubs.size()); ++h) {
      if (p.hubs[h] == plan.relays[i]) hub_of[i] = h;
    }
  }
  std::vector<int> whole(n, 0), first(n, 0), second(n, 0);
  for (const Timeline& t : plan.timelines) {
    if (t.robot < 0 || t.robot >= static_cast<int>(s.routes.size())) return std::nullopt;
    Route& route = s.routes[t.robot];
    std::vector<int> picked_at(n, -1);  // stop index of each package's pickup on this route
    for (const Action& a : t.actions) {
      const int hub = a.relay >= 0 && a.relay < static_cast<int>(hub_of.size()) ? hub_of[a.relay] : -1;
      if (a.relay >= 0 && hub < 0 && a.kind != ActionKind::kTravel && a.kind != ActionKind::kWait) {
        return std::nullopt;
      }
      for (int k : a.packages) {
        if (k < 0 || k >= n) return std::nullopt;
        switch (a.kind) {
          case ActionKind::kPickup:
            if (picked_at[k] >= 0) return std::nullopt;
            picked_at[k] = static_cast<int>(route.stops.size());
            route.stops.push_back(hub < 0 ? Stop{k, true} : Stop{k, true, 2, hub});
            break;
          case ActionKind::kDeposit: {
            // Only a package picked up at its origin on this route may be deposited: its pickup
            // becomes the first leg's.
            if (picked_at[k] < 0 || route.stops[picked_at[k]].leg != 0) return std::nullopt;
            route.stops[picked_at[k]].leg = 1;
            route.stops[picked_at[k]].hub = hub;
            route.stops.push_back(Stop{k, false, 1, hub});
            picked_at[k] = -1;
            ++first[k];
            s.route_of[k] = t.robot;
            break;
          }
          case ActionKind::kDeliver: {
            if (picked_at[k] < 0) return std::nullopt;
            const Stop pick = route.stops[picked_at[k]];
            route.stops.push_back(Stop{k, false, pick.leg, pick.hub});
            picked_at[k] = -1;
            if (pick.leg == 0) {
              ++whole[k];
              s.route_of[k] = t.robot;
            } else {
              ++second[k];
              s.second_of[k] = t.robot;
            }
            break;
          }
          case ActionKind::kTravel:
          case ActionKind::kWait:
            break;
        }
      }
    }
    for (int k = 0; k < n; ++k) {
      if (picked_at[k] >= 0) return std::nullopt;  // picked up and never put down
    }
    pdp::refresh(p, &route);
  }
  s.unassigned.clear();
  for (int k = 0; k < n; ++k) {
    const bool carried_whole = whole[k] == 1 && first[k] == 0 && second[k] == 0;
    const bool in_two = whole[k] == 0 && first[k] == 1 && second[k] == 1;
    if (whole[k] + first[k] + second[k] == 0) {
      s.route_of[k] = -1;
      s.unassigned.push_back(k);
    } else if (!carried_whole && !in_two) {
      return std::nullopt;
    }
  }
  // The two legs of a package through one hub.
  for (int k = 0; k < n; ++k) {
    if (!pdp::is_split(s, k)) continue;
    int hubs[2] = {-1, -1};
    for (int m : {s.route_of[k], s.second_of[k]}) {
      for (const Stop& stop : s.routes[m].stops) {
        if (stop.request == k) hubs[stop.leg - 1] = stop.hub;
      }
    }
    if (hubs[0] != hubs[1]) return std::nullopt;
  }
  pdp::update_distance(&s);
  return s;
}

}  // namespace relayfleet::relay
