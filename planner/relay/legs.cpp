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
    // In a chain, a package passes each hub at most once: a robot waiting there for it could
    // not tell its first pass from its second (the zone trees keep such passes on distinct
    // relays for the same reason).
    if (!p.relay_points.empty()) {
      thread_local std::vector<std::pair<int, int>> passes;  // (package, hub)
      passes.clear();
      for (const Route& route : s.routes) {
        for (const Stop& stop : route.stops) {
          if (stop.leg == 1 && !stop.pickup) passes.emplace_back(p.requests[stop.request].package, stop.hub);
        }
      }
      std::sort(passes.begin(), passes.end());
      if (std::adjacent_find(passes.begin(), passes.end()) != passes.end()) return false;
    }
  }
  const bool chained = !p.relay_points.empty();
  if (!split && !chained && p.deadline >= kUnlimited) return true;
  const int fleet = static_cast<int>(s.routes.size());
  std::vector<std::size_t> next(fleet, 0);
  std::vector<double> time(fleet, 0.0);
  std::vector<double> dropped(p.requests.size(), -1.0);  // s, end of a first leg's drop
  std::vector<double> done(p.requests.size(), -1.0);     // s, end of a request's last drop
  // Advance every robot while its next stop can start; a pass without progress is a cycle of
  // robots waiting on each other (or a leg waiting for one that is on no route).
  for (bool progress = true; progress;) {
    progress = false;
    for (int m = 0; m < fleet; ++m) {
      const Route& route = s.routes[m];
      const double speed = p.vehicles[m].speed;
      while (next[m] < route.stops.size()) {
        const std::size_t i = next[m];
        const Stop& stop = route.stops[i];
        double t = time[m] + route.leg[i] / speed;
        if (stop.pickup) {
          const int after = p.requests[stop.request].after;
          const double ready = stop.leg == 2 ? dropped[stop.request] : after >= 0 ? done[after] : 0.0;
          if (ready < 0.0) break;
          t = std::max(t, ready);
        }
        time[m] = t + p.service_time;
        if (!stop.pickup) (stop.leg == 1 ? dropped : done)[stop.request] = time[m];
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

std::optional<Chains> chains_of(const Scenario& sc, const Plan& plan, int neighbour_count,
                                const std::vector<Vec2>& hubs) {
  const int n = sc.packages();
  const int relays = static_cast<int>(plan.relays.size());
  // Every leg as the plan drives it, and each route's stops as (leg, pickup).
  struct Leg {
    int package = -1;
    int from = -1;  // relay id it starts at, -1: the origin
    int to = -1;    // relay id it ends at, -1: the goal
    int request = -1;
  };
  std::vector<Leg> legs;
  std::vector<std::vector<std::pair<int, bool>>> stops(sc.fleet_size());
  for (const Timeline& t : plan.timelines) {
    if (t.robot < 0 || t.robot >= sc.fleet_size()) return std::nullopt;
    std::vector<int> on_board(n, -1);  // the leg each package is carried in on this route
    for (const Action& a : t.actions) {
      if (a.kind == ActionKind::kTravel || a.kind == ActionKind::kWait) continue;
      if (a.relay >= relays || (a.kind == ActionKind::kDeposit && a.relay < 0)) return std::nullopt;
      for (int k : a.packages) {
        if (k < 0 || k >= n) return std::nullopt;
        if (a.kind == ActionKind::kPickup) {
          if (on_board[k] >= 0) return std::nullopt;
          on_board[k] = static_cast<int>(legs.size());
          legs.push_back({k, a.relay, -1, -1});
          stops[t.robot].emplace_back(on_board[k], true);
        } else {
          if (on_board[k] < 0) return std::nullopt;
          legs[on_board[k]].to = a.kind == ActionKind::kDeposit ? a.relay : -1;
          stops[t.robot].emplace_back(on_board[k], false);
          on_board[k] = -1;
        }
      }
    }
    if (std::any_of(on_board.begin(), on_board.end(), [](int l) { return l >= 0; })) {
      return std::nullopt;
    }
  }
  // Each package's legs in order: from its origin, each starting where the one before ended, to
  // its goal; or none at all.
  std::vector<std::vector<int>> of(n);
  for (int l = 0; l < static_cast<int>(legs.size()); ++l) of[legs[l].package].push_back(l);
  std::vector<pdp::Request> requests;
  std::vector<int> left_out;
  // The relays of each package's chain, in order (filled as the chains are read).
  std::vector<std::vector<int>> through(n);
  std::vector<int> missing;
  for (int k = 0; k < n; ++k) {
    pdp::Request base;
    base.size = sc.size_of(k);
    base.package = k;
    if (of[k].empty()) {
      missing.push_back(k);
      continue;
    }
    int at = -1;
    for (std::size_t i = 0; i < of[k].size(); ++i) {
      auto next = std::find_if(of[k].begin(), of[k].end(), [&](int l) {
        return legs[l].from == at && legs[l].request < 0;
      });
      if (next == of[k].end()) return std::nullopt;
      Leg& leg = legs[*next];
      pdp::Request q = base;
      q.pickup = leg.from < 0 ? sc.origin_of(k) : plan.relays[leg.from];
      q.delivery = leg.to < 0 ? sc.goals[k] : plan.relays[leg.to];
      q.from_relay = leg.from;
      q.to_relay = leg.to;
      q.after = i == 0 ? -1 : static_cast<int>(requests.size()) - 1;
      leg.request = static_cast<int>(requests.size());
      requests.push_back(q);
      at = leg.to;
      if (at >= 0) through[k].push_back(at);
      if ((at < 0) != (i + 1 == of[k].size())) return std::nullopt;
    }
  }
  // A package the plan leaves out, left out in legs along the relays of the chain whose goal is
  // nearest its own (whole without a chain of the same origin): put in, it rides with that
  // chain's packages as far as they go together.
  for (int k : missing) {
    int like = -1;
    for (int j = 0; j < n; ++j) {
      if (through[j].empty() || sc.origin_of(j) != sc.origin_of(k)) continue;
      if (like < 0 || distance(sc.goals[j], sc.goals[k]) < distance(sc.goals[like], sc.goals[k])) {
        like = j;
      }
    }
    pdp::Request q;
    q.size = sc.size_of(k);
    q.package = k;
    q.pickup = sc.origin_of(k);
    const std::vector<int> relays_on = like < 0 ? std::vector<int>{} : through[like];
    for (std::size_t i = 0; i <= relays_on.size(); ++i) {
      q.to_relay = i < relays_on.size() ? relays_on[i] : -1;
      q.delivery = q.to_relay < 0 ? sc.goals[k] : plan.relays[q.to_relay];
      q.after = i == 0 ? -1 : static_cast<int>(requests.size()) - 1;
      left_out.push_back(static_cast<int>(requests.size()));
      requests.push_back(q);
      q.from_relay = q.to_relay;
      q.pickup = q.delivery;
    }
  }
  Chains c;
  c.problem = pdp::problem_of(sc, std::move(requests), plan.relays, neighbour_count, hubs);
  c.solution = pdp::empty_solution(c.problem);
  c.solution.unassigned = left_out;
  for (int m = 0; m < sc.fleet_size(); ++m) {
    Route& route = c.solution.routes[m];
    for (const auto& [leg, pickup] : stops[m]) {
      route.stops.push_back(Stop{legs[leg].request, pickup});
      c.solution.route_of[legs[leg].request] = m;
    }
    pdp::refresh(c.problem, &route);
  }
  pdp::update_distance(&c.solution);
  return c;
}

}  // namespace relayfleet::relay
