#include "planner/vcst/stage2.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <tuple>

#include "planner/schedule/retime.hpp"
#include "planner/vcst/tour.hpp"

namespace relayfleet::vcst {
namespace {

// The trunk as child lists, each ordered counter-clockwise from the incoming direction.
std::vector<std::vector<int>> ordered_children(const RelayGraph& g, const Trunk& t) {
  std::vector<std::vector<int>> children(g.size());
  for (const TrunkEdge& e : t.edges) children[e.from].push_back(e.to);
  for (int u = 0; u < g.size(); ++u) {
    auto& c = children[u];
    const Vec2 here = g.position[u];
    const int p = t.parent[u];
    const Vec2 in = p >= 0 ? here - g.position[p] : Vec2{1.0, 0.0};
    const double base = std::atan2(in.y, in.x);
    auto angle = [&](int v) {
      const Vec2 out = g.position[v] - here;
      double a = std::atan2(out.y, out.x) - base;
      while (a < 0.0) a += 2.0 * M_PI;
      while (a >= 2.0 * M_PI) a -= 2.0 * M_PI;
      return a;
    };
    std::sort(c.begin(), c.end(), [&](int a, int b) {
      const double x = angle(a), y = angle(b);
      return x != y ? x < y : a < b;
    });
  }
  return children;
}

std::vector<int> preorder(const std::vector<std::vector<int>>& children) {
  std::vector<int> order, stack = {0};
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    order.push_back(u);
    for (auto it = children[u].rbegin(); it != children[u].rend(); ++it) stack.push_back(*it);
  }
  return order;
}

// One robot's share of a package's journey: from `entry` to `exit` inside one cell.
struct Batch {
  int entry = 0;                  // node where the packages are picked up
  std::vector<int> packages;      // in DFS order
  std::vector<int> stop_nodes;    // distinct exits, first-appearance order
  std::vector<std::vector<int>> stop_packages;
  std::vector<int> order;         // visiting order over stop_nodes
};

struct RobotWork {
  std::vector<Batch> batches;
};

// Legs of every package, grouped per robot and entry; entries ordered nearest the depot first.
std::vector<RobotWork> assign_batches(const Scenario& s, const RelayGraph& g, const Trunk& t,
                                      const std::vector<int>& cell_robot) {
  const auto children = ordered_children(g, t);
  const auto order = preorder(children);
  const int n = g.size();
  std::vector<int> edge_cell(n, -1), leg_entry(n, -1), hops(n, 0);
  std::vector<double> depth(n, 0.0);
  for (int v : order) {
    const int p = t.parent[v];
    if (p < 0) continue;
    edge_cell[v] = common_cell(g, p, v);
    assert(edge_cell[v] >= 0);
    hops[v] = hops[p] + 1;
    depth[v] = depth[p] + edge_cost(g, p, v);
    leg_entry[v] = (t.parent[p] >= 0 && edge_cell[p] == edge_cell[v]) ? leg_entry[p] : p;
  }
  // (robot, entry) -> list of (package, exit), appended in DFS order of the goals.
  std::vector<std::vector<std::pair<int, std::vector<std::pair<int, int>>>>> per_robot(
      s.robots.size());
  auto queue_for = [&](int robot, int entry) -> std::vector<std::pair<int, int>>& {
    for (auto& [e, list] : per_robot[robot]) {
      if (e == entry) return list;
    }
    per_robot[robot].push_back({entry, {}});
    return per_robot[robot].back().second;
  };
  for (int v : order) {
    if (v < 1 || v >= g.terminals) continue;  // goals only
    const int k = v - 1;
    // Legs from the goal upwards, then reversed so the first leg leaves the depot.
    std::vector<std::pair<int, int>> legs;  // (entry, exit)
    for (int x = v; t.parent[x] >= 0; x = leg_entry[x]) legs.emplace_back(leg_entry[x], x);
    for (auto it = legs.rbegin(); it != legs.rend(); ++it) {
      const int robot = cell_robot[edge_cell[it->second]];
      assert(robot >= 0);
      queue_for(robot, it->first).emplace_back(k, it->second);
    }
  }
  std::vector<RobotWork> work(s.robots.size());
  for (std::size_t r = 0; r < per_robot.size(); ++r) {
    auto& entries = per_robot[r];
    std::sort(entries.begin(), entries.end(), [&](const auto& a, const auto& b) {
      return std::tuple(depth[a.first], hops[a.first], a.first) <
             std::tuple(depth[b.first], hops[b.first], b.first);
    });
    for (const auto& [entry, list] : entries) {
      for (std::size_t i = 0; i < list.size(); i += s.capacity) {
        Batch b;
        b.entry = entry;
        const std::size_t end = std::min(list.size(), i + static_cast<std::size_t>(s.capacity));
        for (std::size_t j = i; j < end; ++j) {
          const auto [k, exit] = list[j];
          b.packages.push_back(k);
          auto at = std::find(b.stop_nodes.begin(), b.stop_nodes.end(), exit);
          if (at == b.stop_nodes.end()) {
            b.stop_nodes.push_back(exit);
            b.stop_packages.push_back({k});
          } else {
            b.stop_packages[at - b.stop_nodes.begin()].push_back(k);
          }
        }
        work[r].batches.push_back(std::move(b));
      }
    }
  }
  return work;
}

// Visiting order of each batch: from its entry to the next batch's entry (or open at the end).
void order_stops(const RelayGraph& g, const Stage2Params& p, RobotWork* w) {
  for (std::size_t i = 0; i < w->batches.size(); ++i) {
    Batch& b = w->batches[i];
    std::vector<Vec2> stops;
    for (int v : b.stop_nodes) stops.push_back(g.position[v]);
    const Vec2 start = g.position[b.entry];
    std::optional<Vec2> end;
    if (i + 1 < w->batches.size()) end = g.position[w->batches[i + 1].entry];
    b.order = mst_preorder(start, stops);
    if (p.improve_tours) improve_path(start, stops, end, &b.order);
    // A round trip costs the same either way round: deposit first when that is the case.
    if (end && w->batches[i + 1].entry == b.entry) {
      auto deposit_rank = [&](const std::vector<int>& ord) {
        long long score = 0;
        for (std::size_t q = 0; q < ord.size(); ++q) {
          if (g.is_relay(b.stop_nodes[ord[q]])) score += static_cast<long long>(q);
        }
        return score;
      };
      std::vector<int> rev(b.order.rbegin(), b.order.rend());
      if (deposit_rank(rev) < deposit_rank(b.order)) b.order = std::move(rev);
    }
  }
}

// The batch's actions, untimed: to the entry, the pickup (at the depot or the entry's relay), then
// every stop in order, a deposit at a relay or a delivery at a goal.
void append_batch(const RelayGraph& g, const Batch& b, std::vector<Action>* acts) {
  const int entry_relay = g.is_relay(b.entry) ? b.entry - g.terminals : -1;
  acts->push_back(make_action(ActionKind::kTravel, g.position[b.entry]));
  acts->push_back(make_action(ActionKind::kPickup, g.position[b.entry], b.packages, entry_relay));
  for (int q : b.order) {
    const int v = b.stop_nodes[q];
    acts->push_back(make_action(ActionKind::kTravel, g.position[v]));
    if (g.is_relay(v)) {
      acts->push_back(make_action(ActionKind::kDeposit, g.position[v], b.stop_packages[q], v - g.terminals));
    } else {
      acts->push_back(make_action(ActionKind::kDeliver, g.position[v], b.stop_packages[q]));
    }
  }
}

}  // namespace

std::vector<Timeline> build_timelines(const Scenario& s, const RelayGraph& g, const Trunk& t,
                                      const std::vector<int>& cell_robot, const Stage2Params& p) {
  auto work = assign_batches(s, g, t, cell_robot);
  for (auto& w : work) order_stops(g, p, &w);
  std::vector<Timeline> skeleton(s.robots.size());
  for (std::size_t r = 0; r < work.size(); ++r) {
    skeleton[r].robot = static_cast<int>(r);
    for (const Batch& b : work[r].batches) append_batch(g, b, &skeleton[r].actions);
  }
  // List scheduling: a relay pickup waits until every package of its batch has been deposited.
  // Entries are served nearest the depot first, so some robot can always advance
  // (docs/design.md §3.7).
  return schedule::retime(s, skeleton);
}

}  // namespace relayfleet::vcst
