#include "planner/relay/zone_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/geometry/segment_search.hpp"
#include "planner/limits/zones.hpp"
#include "planner/relay/handoff_span.hpp"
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
  std::vector<int> depth;                // tree edges from a zone holding the depot
  std::vector<limits::SharedEdge> edges; // every shared edge between zones with robots
};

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
    t.edges.push_back(e);
  }
  t.depth.assign(n, 0);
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
    if (t.parent[z] != kNone) t.depth[z] = t.depth[t.parent[z]] + 1;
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
  std::vector<int> packages;  // one for a goal; a child trip's packages for a handoff
  int relay = kNone;          // kNone: deliver at the goal
};

// A zone's trips as the routing gave them: where each begins and the stops in visiting order.
struct ZoneTrip {
  Vec2 start;
  int relay = kNone;          // handoff point the trip's packages are picked up at; kNone: depot
  std::vector<int> packages;  // what the trip picks up
  std::vector<Stop> stops;
};

// Where one zone's robots pick packages up: the depot, or the edge shared with a feeder zone
// whose robots deposit them there. Each reached zone has its primary component, entered from
// its parent in the tree; a secondary component enters a zone from another neighbour and only
// brings goals of that zone which are nearer the depot that way (docs/relay.md).
struct Component {
  int zone = kNone;
  int feeder = kNone;       // kNone: the depot
  Vec2 anchor;              // m, where packages enter
  limits::SharedEdge edge;  // shared with the feeder (unused at the depot)
  double dist = 0.0;        // m, along the anchors from the depot
  int depth = 0;            // components between it and the depot
};

class ZoneTreePlanner {
 public:
  ZoneTreePlanner(const Scenario& s, const std::vector<Zone>& zones, const TreeOptions& o)
      : s_(s), zones_(zones), o_(o), tree_(build_tree(s, zones)) {}

  Plan run() {
    build_components();
    own_.assign(comps_.size(), {});
    trips_.assign(comps_.size(), {});
    assign_goals();
    skeleton_.assign(s_.fleet_size(), {});
    pending_.assign(s_.fleet_size(), {});
    for (int r = 0; r < s_.fleet_size(); ++r) skeleton_[r].robot = r;
    // Deeper components first: a primary component's stops include the handoff points of the
    // components its zone feeds.
    std::vector<int> order(comps_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return comps_[a].depth > comps_[b].depth; });
    // The components share the tree's time: each gets an even share of what is left.
    const SearchClock tree_clock(o_.time_limit);
    int left = static_cast<int>(order.size());
    for (int c : order) route_component(c, tree_clock, left--);
    for (int r = 0; r < s_.fleet_size(); ++r) emit_robot(r);
    return finish();
  }

 private:
  void build_components() {
    primary_.assign(zones_.size(), kNone);
    for (int z : tree_.order) {
      const int p = tree_.parent[z];
      primary_[z] = static_cast<int>(comps_.size());
      comps_.push_back({z, p, tree_.anchor[z], tree_.edge[z], tree_.dist[z], tree_.depth[z]});
    }
    if (!o_.side_entries) return;
    for (const auto& e : tree_.edges) {
      for (const auto& [z, y] : {std::pair(e.a, e.b), std::pair(e.b, e.a)}) {
        if (primary_[z] == kNone || primary_[y] == kNone) continue;
        if (tree_.parent[z] == y || tree_.parent[y] == z) continue;  // the tree's own edge
        const Vec2 at = closest_on_segment(tree_.anchor[y], e.p, e.q);
        comps_.push_back({z, y, at, e, tree_.dist[y] + distance(tree_.anchor[y], at),
                          tree_.depth[y] + 1});
      }
    }
  }

  // Each goal to the component that brings it nearest the depot along the anchors.
  void assign_goals() {
    const double tol = limits::zone_tolerance(s_);
    for (int k = 0; k < s_.packages(); ++k) {
      int best = kNone;
      double best_d = 0.0;
      for (int c = 0; c < static_cast<int>(comps_.size()); ++c) {
        if (!limits::zone_contains(zones_[comps_[c].zone], s_.goals[k], tol)) continue;
        const double d = comps_[c].dist + distance(comps_[c].anchor, s_.goals[k]);
        if (best == kNone || d < best_d) best = c, best_d = d;
      }
      if (best == kNone) {
        unserved_.insert(k);
      } else {
        own_[best].push_back(k);
      }
    }
  }

  void route_component(int c, const SearchClock& tree_clock, int components_left) {
    const Component& comp = comps_[c];
    const int z = comp.zone;
    std::vector<Stop> stops;
    for (int k : own_[c]) stops.push_back({s_.goals[k], {k}, kNone});
    if (primary_[z] == c) {
      for (int d = 0; d < static_cast<int>(comps_.size()); ++d) {
        if (comps_[d].feeder != z) continue;
        for (const ZoneTrip& t : trips_[d]) stops.push_back({t.start, t.packages, t.relay});
      }
    }
    if (stops.empty()) return;
    // The component's own problem: its zone's robots, its entry as the depot, one goal a stop;
    // the zones holding the depot get the deadline as their makespan target.
    const bool root = comp.feeder == kNone;
    std::vector<Vec2> points;
    std::vector<int> demand;
    for (const Stop& st : stops) {
      points.push_back(st.at);
      demand.push_back(static_cast<int>(st.packages.size()));
    }
    const Scenario sub = baselines::part_scenario(s_, comp.anchor, zones_[z].robots, points,
                                                  o_.respect_range, root ? s_.deadline : kUnlimited);
    baselines::CvrpMethodParams cp;
    cp.seed = o_.seed;
    cp.iterations = o_.iterations;
    cp.clock = o_.clock;
    cp.time_limit = baselines::shared_solve_time_limit(tree_clock, cp, components_left);
    cp.fleet = o_.fleet_all ? baselines::CvrpFleet::kAll : baselines::CvrpFleet::kMinDistance;
    auto routes =
        baselines::solve_routes(comp.anchor, points, demand, s_.capacity, cp, paths::metric_of(s_));
    if (routes.empty()) routes = sweep_routes(comp.anchor, stops);
    std::vector<baselines::Trip> trips;
    for (auto& route : routes) trips.push_back(baselines::make_trip(sub, std::move(route)));
    bool met = true;
    const double target = sub.deadline < kUnlimited ? sub.deadline : 0.0;
    baselines::Schedule sch = baselines::assign_trips(sub, trips, cp, target, &met);
    const auto lost = baselines::repair_schedule(sub, false, &trips, &sch);
    for (int i : lost) unserved_.insert(stops[i].packages.begin(), stops[i].packages.end());

    // The component's trips, each with its own start (its handoff point) when so configured.
    const Vec2 feeder_anchor = root ? s_.depot : tree_.anchor[comp.feeder];
    const Span span = root ? Span{} : handoff_span(comp.edge, zones_, o_.handoff_clearance);
    std::vector<int> trip_index(trips.size(), kNone);
    for (std::size_t r = 0; r < zones_[z].robots.size(); ++r) {
      for (int t : sch.trips_of[r]) {
        ZoneTrip zt;
        for (int i : trips[t].packages) {
          zt.stops.push_back(stops[i]);
          zt.packages.insert(zt.packages.end(), stops[i].packages.begin(), stops[i].packages.end());
        }
        std::sort(zt.packages.begin(), zt.packages.end());
        zt.start = comp.anchor;
        if (!root && o_.handoff_weight >= 0.0) {
          const Vec2 first = zt.stops.front().at, last = zt.stops.back().at;
          const double share = o_.handoff_weight * 2.0 * static_cast<double>(zt.packages.size()) /
                               static_cast<double>(s_.capacity);
          zt.start = geometry::minimise_on_segment(span.p, span.q, [&](Vec2 h) {
            return distance(h, first) + distance(h, last) + share * distance(h, feeder_anchor);
          });
        }
        if (!root) zt.relay = relay_at(c, zt.start);
        trip_index[t] = static_cast<int>(trips_[c].size());
        trips_[c].push_back(std::move(zt));
      }
    }
    for (std::size_t r = 0; r < zones_[z].robots.size(); ++r) {
      std::vector<int> list;
      for (int t : sch.trips_of[r]) list.push_back(trip_index[t]);
      if (!list.empty()) pending_[zones_[z].robots[r]].push_back({c, std::move(list)});
    }
  }

  // Routes of up to C packages by sweeping the stops by angle around the entry: the fallback
  // for a route solver that ended without a feasible solution.
  std::vector<std::vector<int>> sweep_routes(Vec2 entry, const std::vector<Stop>& stops) const {
    std::vector<int> order(stops.size());
    std::iota(order.begin(), order.end(), 0);
    auto angle = [&](int i) { return std::atan2(stops[i].at.y - entry.y, stops[i].at.x - entry.x); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle(a) < angle(b); });
    std::vector<std::vector<int>> routes;
    int load = s_.capacity;
    for (int i : order) {
      const int d = static_cast<int>(stops[i].packages.size());
      if (load + d > s_.capacity) routes.emplace_back(), load = 0;
      routes.back().push_back(i);
      load += d;
    }
    return routes;
  }

  // The relay id of component c's handoff point p, made on first use. Trips of one component
  // at one point share it; another component's point stays a relay of its own even where the
  // two coincide (a corner shared by three zones): a package passing such a point twice, in and
  // out of a zone, must not look available to the next zone's robot before it is out.
  int relay_at(int c, Vec2 p) {
    for (std::size_t i = 0; i < relays_.size(); ++i) {
      if (relays_[i] == p && relay_component_[i] == c) return static_cast<int>(i);
    }
    relays_.push_back(p);
    relay_component_.push_back(c);
    return static_cast<int>(relays_.size()) - 1;
  }

  // Robot m's actions: its components in order of their distance from the depot (so that every
  // wait is for a component earlier in every robot's order, which rules out deadlock), within
  // each the trips that feed other zones first (their robots can start sooner) and the one
  // chosen for the open end last, each trip oriented to shorten the drive to the next start.
  void emit_robot(int m) {
    auto& work = pending_[m];
    std::stable_sort(work.begin(), work.end(), [&](const auto& a, const auto& b) {
      return std::tie(comps_[a.first].dist, comps_[a.first].depth) <
             std::tie(comps_[b.first].dist, comps_[b.first].depth);
    });
    std::vector<ZoneTrip*> seq;
    for (auto& entry : work) {
      // Named copies: clang 14 (the sanitizer build) cannot capture structured bindings.
      const auto c = entry.first;
      auto& list = entry.second;
      auto feeds = [&](int t) {
        const auto& st = trips_[c][t].stops;
        return std::any_of(st.begin(), st.end(), [](const Stop& x) { return x.relay != kNone; });
      };
      std::stable_partition(list.begin(), list.end() - 1, feeds);
      for (int t : list) seq.push_back(&trips_[c][t]);
    }
    auto& acts = skeleton_[m].actions;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      ZoneTrip& t = *seq[i];
      const bool last = i + 1 == seq.size();
      const Vec2 next_start = last ? t.start : seq[i + 1]->start;
      // Forward costs start->first + last->next; reversed start->last + first->next. The last
      // trip is open: it ends at whichever end is farther from its start.
      const Vec2 a = t.stops.front().at, b = t.stops.back().at;
      const double fwd = distance(t.start, a) + (last ? 0.0 : distance(b, next_start));
      const double rev = distance(t.start, b) + (last ? 0.0 : distance(a, next_start));
      if (rev < fwd) std::reverse(t.stops.begin(), t.stops.end());
      acts.push_back(make_action(ActionKind::kTravel, t.start, {}, kNone));
      acts.push_back(make_action(ActionKind::kPickup, t.start, t.packages, t.relay));
      for (const Stop& st : t.stops) {
        acts.push_back(make_action(ActionKind::kTravel, st.at, {}, kNone));
        const ActionKind kind = st.relay == kNone ? ActionKind::kDeliver : ActionKind::kDeposit;
        acts.push_back(make_action(kind, st.at, st.packages, st.relay));
      }
    }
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
      plan.reason_kind = ReasonKind::kZone;
      plan.reason = "the zone tree leaves " + std::to_string(plan.unserved.size()) +
                    " packages unserved, the first package " + std::to_string(plan.unserved.front());
    }
    return plan;
  }

  const Scenario& s_;
  const std::vector<Zone>& zones_;
  TreeOptions o_;
  Tree tree_;
  std::vector<Component> comps_;
  std::vector<int> primary_;                  // per zone, its primary component (kNone: unreached)
  std::vector<std::vector<int>> own_;         // per component, its goals
  std::vector<std::vector<ZoneTrip>> trips_;  // per component, its trips
  std::vector<std::vector<std::pair<int, std::vector<int>>>> pending_;  // per robot: (component, trips)
  std::vector<Vec2> relays_;
  std::vector<int> relay_component_;  // per relay, the component whose trips pick up there
  std::vector<Timeline> skeleton_;
  std::set<int> unserved_;
};

}  // namespace

Plan plan_zone_tree(const Scenario& s, const std::vector<Zone>& zones, const TreeOptions& o) {
  return ZoneTreePlanner(s, zones, o).run();
}

}  // namespace relayfleet::relay
