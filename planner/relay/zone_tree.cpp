#include "planner/relay/zone_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <tuple>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::relay {
namespace {

constexpr int kNone = -1;

// The tree of zones: each reached zone's parent (kNone for a zone holding the depot), the edge
// it shares with it, and its anchor, the point where packages enter it.
struct Tree {
  std::vector<int> parent;
  std::vector<limits::SharedEdge> edge;  // with the parent
  std::vector<Vec2> anchor;
  std::vector<double> dist;              // m, along the anchors from the depot
  std::vector<int> order;                // reached zones, parents before children
};

Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Dijkstra over zones with robots from the zones holding the depot; a zone is entered where the
// shared edge is nearest its parent's anchor.
Tree build_tree(const Scenario& s, const std::vector<Zone>& zones) {
  const int n = static_cast<int>(zones.size());
  Tree t;
  t.parent.assign(n, kNone);
  t.edge.assign(n, {});
  t.anchor.assign(n, s.depot);
  t.dist.assign(n, std::numeric_limits<double>::infinity());
  std::vector<std::vector<limits::SharedEdge>> next(n);
  for (const auto& e : limits::shared_edges(zones, 1e3 * limits::zone_tolerance(s))) {
    if (zones[e.a].robots.empty() || zones[e.b].robots.empty()) continue;
    next[e.a].push_back(e);
    next[e.b].push_back(e);
  }
  using Item = std::tuple<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> todo;
  const double tol = limits::zone_tolerance(s);
  for (int z = 0; z < n; ++z) {
    if (!zones[z].robots.empty() && limits::zone_contains(zones[z], s.depot, tol)) {
      t.dist[z] = 0.0;
      todo.emplace(0.0, z);
    }
  }
  std::vector<bool> done(n, false);
  while (!todo.empty()) {
    const auto [d, z] = todo.top();
    todo.pop();
    if (done[z]) continue;
    done[z] = true;
    t.order.push_back(z);
    for (const auto& e : next[z]) {
      const int w = e.a == z ? e.b : e.a;
      if (done[w]) continue;
      const Vec2 at = closest_on_segment(t.anchor[z], e.p, e.q);
      const double dw = d + distance(t.anchor[z], at);
      if (dw < t.dist[w]) {
        t.dist[w] = dw;
        t.parent[w] = z;
        t.edge[w] = e;
        t.anchor[w] = at;
        todo.emplace(dw, w);
      }
    }
  }
  return t;
}

// One stop of a zone's routing problem: a goal of the zone, or a package to deposit at a
// handoff point of a child zone's trip.
struct Stop {
  Vec2 at;
  int package = kNone;
  int relay = kNone;  // kNone: deliver at the goal
};

// A zone's trips as the routing gave them: where each begins and the stops in visiting order.
struct ZoneTrip {
  Vec2 start;
  int relay = kNone;          // handoff point the trip's packages are picked up at; kNone: depot
  std::vector<int> packages;  // what the trip picks up
  std::vector<Stop> stops;
};

// argmin over the segment [a, b] of a convex function, by golden-section search.
template <class F>
Vec2 minimise_on_segment(Vec2 a, Vec2 b, F f) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(a + x1 * (b - a)), f2 = f(a + x2 * (b - a));
  for (int i = 0; i < 60; ++i) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(a + x1 * (b - a));
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(a + x2 * (b - a));
    }
  }
  return a + (0.5 * (lo + hi)) * (b - a);
}

class ZoneTreePlanner {
 public:
  ZoneTreePlanner(const Scenario& s, const std::vector<Zone>& zones, const TreeOptions& o)
      : s_(s), zones_(zones), o_(o), tree_(build_tree(s, zones)) {}

  Plan run() {
    const int n = static_cast<int>(zones_.size());
    own_.assign(n, {});
    trips_.assign(n, {});
    assign_goals();
    skeleton_.assign(s_.fleet_size(), {});
    for (int r = 0; r < s_.fleet_size(); ++r) skeleton_[r].robot = r;
    // Children before parents: a zone's stops include its children's handoff points.
    for (auto it = tree_.order.rbegin(); it != tree_.order.rend(); ++it) route_zone(*it);
    return finish();
  }

 private:
  // Each goal to the reached zone holding it that is nearest the depot along the tree.
  void assign_goals() {
    const double tol = limits::zone_tolerance(s_);
    for (int k = 0; k < s_.packages(); ++k) {
      int best = kNone;
      double best_d = 0.0;
      for (int z : tree_.order) {
        if (!limits::zone_contains(zones_[z], s_.goals[k], tol)) continue;
        const double d = tree_.dist[z] + distance(tree_.anchor[z], s_.goals[k]);
        if (best == kNone || d < best_d) best = z, best_d = d;
      }
      if (best == kNone) {
        unserved_.insert(k);
      } else {
        own_[best].push_back(k);
      }
    }
  }

  std::vector<int> children(int z) const {
    std::vector<int> c;
    for (int w : tree_.order) {
      if (tree_.parent[w] == z) c.push_back(w);
    }
    return c;
  }

  void route_zone(int z) {
    std::vector<Stop> stops;
    for (int k : own_[z]) stops.push_back({s_.goals[k], k, kNone});
    for (int c : children(z)) {
      for (const ZoneTrip& t : trips_[c]) {
        for (int k : t.packages) stops.push_back({t.start, k, t.relay});
      }
    }
    if (stops.empty()) return;
    // The zone's own problem: its robots, its entry as the depot, one goal per stop.
    Scenario sub;
    sub.workspace = s_.workspace;
    sub.depot = tree_.anchor[z];
    sub.capacity = s_.capacity;
    sub.speed = s_.speed;
    sub.service_time = s_.service_time;
    sub.seed = s_.seed;
    const bool root = tree_.parent[z] == kNone;
    if (root) sub.deadline = s_.deadline;
    for (int m : zones_[z].robots) {
      sub.robots.push_back(s_.robots[m]);
      if (!s_.range.empty() && o_.respect_range) sub.range.push_back(s_.range[m]);
    }
    for (const Stop& st : stops) sub.goals.push_back(st.at);
    baselines::CvrpMethodParams cp;
    cp.seed = o_.seed;
    cp.iterations = o_.iterations;
    cp.time_limit = o_.time_limit;
    cp.fleet = o_.fleet_all ? baselines::CvrpFleet::kAll : baselines::CvrpFleet::kMinDistance;
    std::vector<baselines::Trip> trips = baselines::solve_trips(sub, cp);
    bool met = true;
    const double target = sub.deadline < kUnlimited ? sub.deadline : 0.0;
    baselines::Schedule sch = baselines::assign_trips(sub, trips, cp, target, &met);
    for (int i : baselines::repair_schedule(sub, false, &trips, &sch)) unserved_.insert(stops[i].package);

    // Trips of this zone, each with its own start (its handoff point) when so configured.
    const Vec2 parent_anchor = root ? s_.depot : tree_.anchor[tree_.parent[z]];
    std::vector<int> trip_index(trips.size(), kNone);
    for (std::size_t r = 0; r < zones_[z].robots.size(); ++r) {
      for (int t : sch.trips_of[r]) {
        ZoneTrip zt;
        for (int i : trips[t].packages) {
          zt.stops.push_back(stops[i]);
          zt.packages.push_back(stops[i].package);
        }
        std::sort(zt.packages.begin(), zt.packages.end());
        zt.start = tree_.anchor[z];
        if (!root && o_.handoff_weight >= 0.0) {
          const Vec2 first = zt.stops.front().at, last = zt.stops.back().at;
          const double share = o_.handoff_weight * 2.0 * static_cast<double>(zt.packages.size()) /
                               static_cast<double>(s_.capacity);
          zt.start = minimise_on_segment(tree_.edge[z].p, tree_.edge[z].q, [&](Vec2 h) {
            return distance(h, first) + distance(h, last) + share * distance(h, parent_anchor);
          });
        }
        if (!root) zt.relay = relay_at(zt.start);
        trip_index[t] = static_cast<int>(trips_[z].size());
        trips_[z].push_back(std::move(zt));
      }
    }
    for (std::size_t r = 0; r < zones_[z].robots.size(); ++r) {
      std::vector<int> list;
      for (int t : sch.trips_of[r]) list.push_back(trip_index[t]);
      emit_robot(zones_[z].robots[r], z, list);
    }
  }

  // The relay id of a handoff point, made on first use.
  int relay_at(Vec2 p) {
    for (std::size_t i = 0; i < relays_.size(); ++i) {
      if (relays_[i] == p) return static_cast<int>(i);
    }
    relays_.push_back(p);
    return static_cast<int>(relays_.size()) - 1;
  }

  // Robot m's actions for its trips in zone z: trips that feed other zones first (their robots
  // can start sooner), each oriented to shorten the drive to the next trip's start.
  void emit_robot(int m, int z, std::vector<int> list) {
    if (list.empty()) return;
    auto feeds = [&](int t) {
      const auto& st = trips_[z][t].stops;
      return std::any_of(st.begin(), st.end(), [](const Stop& x) { return x.relay != kNone; });
    };
    // The open last trip stays last: it was chosen for the return leg it saves.
    std::stable_partition(list.begin(), list.end() - 1, feeds);
    auto& acts = skeleton_[m].actions;
    for (std::size_t i = 0; i < list.size(); ++i) {
      ZoneTrip& t = trips_[z][list[i]];
      const bool last = i + 1 == list.size();
      const Vec2 next_start = last ? t.start : trips_[z][list[i + 1]].start;
      // Forward costs start->first + last->next; reversed start->last + first->next. The last
      // trip is open: it ends at whichever end is farther from its start.
      const Vec2 a = t.stops.front().at, b = t.stops.back().at;
      const double fwd = distance(t.start, a) + (last ? 0.0 : distance(b, next_start));
      const double rev = distance(t.start, b) + (last ? 0.0 : distance(a, next_start));
      if (rev < fwd) std::reverse(t.stops.begin(), t.stops.end());
      acts.push_back(make(ActionKind::kTravel, t.start, {}, kNone));
      acts.push_back(make(ActionKind::kPickup, t.start, t.packages, t.relay));
      for (const Stop& st : t.stops) {
        acts.push_back(make(ActionKind::kTravel, st.at, {}, kNone));
        const ActionKind kind = st.relay == kNone ? ActionKind::kDeliver : ActionKind::kDeposit;
        // Consecutive deposits at one point are one service.
        if (kind == ActionKind::kDeposit && acts.size() >= 2) {
          Action& before = acts[acts.size() - 2];
          if (before.kind == ActionKind::kDeposit && before.relay == st.relay) {
            acts.pop_back();
            acts.back().packages.push_back(st.package);
            continue;
          }
        }
        acts.push_back(make(kind, st.at, {st.package}, st.relay));
      }
    }
  }

  static Action make(ActionKind kind, Vec2 to, std::vector<int> packages, int relay) {
    Action a;
    a.kind = kind;
    a.to = to;
    a.packages = std::move(packages);
    a.relay = relay;
    return a;
  }

  // Drops the unserved packages from every action (a package left out of one leg is left out
  // of all), drops services left empty, and times the rest.
  Plan finish() {
    for (auto& tl : skeleton_) {
      std::vector<Action> kept;
      for (Action& a : tl.actions) {
        if (a.kind == ActionKind::kTravel) {
          kept.push_back(std::move(a));
          continue;
        }
        std::erase_if(a.packages, [&](int k) { return unserved_.count(k) > 0; });
        if (!a.packages.empty()) kept.push_back(std::move(a));
      }
      tl.actions = std::move(kept);
    }
    Plan plan;
    plan.timelines = schedule::retime(s_, skeleton_);
    plan.relays = relays_;
    plan.predicted = schedule::predict(s_, plan.timelines);
    plan.unserved.assign(unserved_.begin(), unserved_.end());
    if (!plan.unserved.empty()) {
      plan.status = PlanStatus::kInfeasible;
      plan.reason = "the zone tree leaves " + std::to_string(plan.unserved.size()) +
                    " packages unserved, the first package " + std::to_string(plan.unserved.front());
    }
    return plan;
  }

  const Scenario& s_;
  const std::vector<Zone>& zones_;
  TreeOptions o_;
  Tree tree_;
  std::vector<std::vector<int>> own_;         // per zone, its goals
  std::vector<std::vector<ZoneTrip>> trips_;  // per zone, its trips
  std::vector<Vec2> relays_;
  std::vector<Timeline> skeleton_;
  std::set<int> unserved_;
};

}  // namespace

Plan plan_zone_tree(const Scenario& s, const std::vector<Zone>& zones, const TreeOptions& o) {
  return ZoneTreePlanner(s, zones, o).run();
}

std::vector<Zone> power_zones(const Scenario& s, const std::vector<double>& w) {
  const auto ws = geometry::counter_clockwise(s.workspace);
  std::vector<Zone> zones;
  std::vector<int> zone_of(s.robots.size(), kNone);
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const Vec2 pi = s.robots[i];
    bool shared = false;
    for (std::size_t o = 0; o < i; ++o) {
      if (s.robots[o] == pi) {
        if (zone_of[o] != kNone) {
          zones[zone_of[o]].robots.push_back(static_cast<int>(i));
          zone_of[i] = zone_of[o];
        }
        shared = true;
        break;
      }
    }
    if (shared) continue;
    std::vector<Vec2> cell = ws;
    for (std::size_t j = 0; j < s.robots.size() && !cell.empty(); ++j) {
      const Vec2 pj = s.robots[j];
      if (pj == pi) continue;
      // Keep x with 2 (pj - pi) . x <= |pj|^2 - |pi|^2 - wj + wi.
      const Vec2 nrm = 2.0 * (pj - pi);
      const double c = dot(pj, pj) - dot(pi, pi) - w[j] + w[i];
      std::vector<Vec2> out;
      for (std::size_t k = 0; k < cell.size(); ++k) {
        const Vec2 a = cell[k], b = cell[(k + 1) % cell.size()];
        const double fa = dot(nrm, a) - c, fb = dot(nrm, b) - c;
        if (fa <= 0.0) out.push_back(a);
        if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
      }
      cell = std::move(out);
    }
    if (cell.size() < 3 || std::abs(geometry::signed_area2(cell)) <= 1e-12) continue;
    zone_of[i] = static_cast<int>(zones.size());
    zones.push_back({cell, {static_cast<int>(i)}});
  }
  return zones;
}

}  // namespace relayfleet::relay
