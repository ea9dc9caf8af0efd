#include "planner/baselines/hungarian.hpp"

#include <algorithm>
#include <cassert>

#include "planner/assign/lap.hpp"
#include "planner/baselines/unserved.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/limits/reach.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::baselines {
namespace {

using schedule::TimelineBuilder;

std::vector<TimelineBuilder> start_builders(const Scenario& s) {
  std::vector<TimelineBuilder> b;
  b.reserve(s.robots.size());
  for (int m = 0; m < s.fleet_size(); ++m) {
    b.emplace_back(m, s.robots[m], s.speed_of(m), s.service_time, paths::metric_of(s));
  }
  return b;
}

// The `keep` indices of `cost` with the smallest values, ties by index, in index order.
std::vector<int> cheapest(const std::vector<double>& cost, std::size_t keep) {
  std::vector<int> idx(cost.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  if (keep < idx.size()) {
    std::nth_element(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(keep), idx.end(),
                     [&](int a, int b) { return cost[a] != cost[b] ? cost[a] < cost[b] : a < b; });
    idx.resize(keep);
    std::sort(idx.begin(), idx.end());
  }
  return idx;
}

// Removes the taken package ids from `remaining`, keeping its order.
void remove_taken(std::vector<int>* remaining, const std::vector<char>& taken) {
  std::erase_if(*remaining, [&](int k) { return taken[k] != 0; });
}

// Every robot with an end drives there, served or not; the others return to the depot after
// their last delivery when asked (and there is one).
Plan finish(const Scenario& s, std::vector<TimelineBuilder>& builders, const HungarianParams& p) {
  Plan plan;
  for (int m = 0; m < s.fleet_size(); ++m) {
    auto& b = builders[m];
    if (const auto end = s.end_of(m)) {
      b.travel(*end);
    } else if (p.return_to_depot && s.has_depot && !b.timeline().actions.empty()) {
      b.travel(s.depot);
    }
    plan.timelines.push_back(b.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  plan.status = PlanStatus::kOk;
  return plan;
}

// Robots carry batches[r] (package ids in delivery order, all waiting at one origin) from that
// origin this round.
void execute_round(const Scenario& s, const std::vector<std::vector<int>>& batches,
                   std::vector<TimelineBuilder>& builders) {
  for (std::size_t r = 0; r < batches.size(); ++r) {
    if (batches[r].empty()) continue;
    auto& b = builders[r];
    b.travel(s.origin_of(batches[r].front()));
    b.service(ActionKind::kPickup, batches[r]);
    for (int k : batches[r]) {
      b.travel(s.goals[k]);
      b.service(ActionKind::kDeliver, {k});
    }
  }
}

// Where a robot is and what it has used of its range (m) and the deadline (s) while a round is
// built: after its last delivery so far.
struct Budget {
  Vec2 at;
  double distance = 0.0;  // m
  double time = 0.0;      // s
  int room = 0;           // capacity units still free this round
  Vec2 origin;            // where this round's batch was picked up (after the first step)
};

// The limits a round is built under: the zones and capacities as robot x package permissions,
// and the drive each robot must keep the range for after a delivery (to its end, or back to the
// depot when `ret`). Without limits every robot may serve every package with infinite range and
// time: one zone holding every robot.
struct RoundLimits {
  const Scenario& s;
  bool ret = false;
  std::vector<char> allowed;  // allowed[m * N + k]: limits::may_serve(s, m, k)
  bool bars_nothing = true;   // every pair fits in every round: all allowed, no range, no
                              // deadline, one origin, every size 1
  bool one_origin = true;     // every package waits at one point (the depot in the special case)
  const paths::Metric* metric = nullptr;  // the scenario's paths around obstacles, or none

  RoundLimits(const Scenario& scenario, bool return_to_depot)
      : s(scenario), ret(return_to_depot), metric(paths::metric_of(scenario)) {
    for (int m = 0; m < s.fleet_size(); ++m) {
      for (int k = 0; k < s.packages(); ++k) {
        allowed.push_back(limits::may_serve(s, m, k) ? 1 : 0);
        if (!allowed.back()) bars_nothing = false;
      }
      if (s.range_of(m) < kUnlimited || s.capacity_of(m) != s.capacity) bars_nothing = false;
    }
    for (int k = 0; k < s.packages(); ++k) {
      if (!(s.origin_of(k) == s.origin_of(0))) one_origin = false;
      if (s.size_of(k) != 1) bars_nothing = false;
    }
    if (s.deadline < kUnlimited || !one_origin) bars_nothing = false;
  }

  // The leg (m) robot m, at `b`, drives to deliver package k next: through k's origin when
  // `via_origin` (the round's first step), else straight on from the previous goal.
  double leg(const Budget& b, int k, bool via_origin) const {
    const Vec2 g = s.goals[k];
    const Vec2 o = s.origin_of(k);
    return via_origin
               ? paths::travel_distance(metric, b.at, o) + paths::travel_distance(metric, o, g)
               : paths::travel_distance(metric, b.at, g);
  }

  // The budget after that delivery (a pickup first when `via_origin`), at robot m's speed.
  Budget after(int m, const Budget& b, int k, bool via_origin) const {
    const double d = leg(b, k, via_origin);
    const int services = via_origin ? 2 : 1;
    return {s.goals[k], b.distance + d, b.time + d / s.speed_of(m) + services * s.service_time,
            b.room - s.size_of(k), via_origin ? s.origin_of(k) : b.origin};
  }

  // True when robot m may deliver k next: it may serve k, k fits in what is free on board and,
  // after the first step, waits where the batch was picked up; and the robot stays within its
  // range (keeping its final drive) and the deadline.
  bool fits(int m, const Budget& b, int k, bool via_origin) const {
    if (!allowed[static_cast<std::size_t>(m) * s.packages() + k]) return false;
    if (s.size_of(k) > b.room) return false;
    if (!via_origin && !(s.origin_of(k) == b.origin)) return false;
    const Budget next = after(m, b, k, via_origin);
    const double back = limits::final_drive(s, m, next.at, ret);
    return limits::within_limit(next.distance + back, s.range_of(m)) &&
           limits::within_limit(next.time, s.deadline);
  }
};

// The `keep` columns of row r with the smallest cost, ties by column, in column order.
std::vector<int> cheapest_of_row(const std::vector<double>& cost, std::size_t cols, std::size_t r,
                                 std::size_t keep) {
  const std::vector<double> row(cost.begin() + static_cast<std::ptrdiff_t>(r * cols),
                                cost.begin() + static_cast<std::ptrdiff_t>((r + 1) * cols));
  return cheapest(row, keep);
}

// One assignment step: rows are the `robots` at `budgets`, columns the remaining packages, the
// cost RoundLimits::leg. A pair the robot cannot take (RoundLimits::fits) costs more than any
// whole matching and is dropped afterwards, so the assignment serves as many robots as it can
// and, among those matchings, the cheapest. Returns row -> package id (-1: none).
std::vector<int> assign_step(const RoundLimits& lim, const std::vector<int>& robots,
                             const std::vector<Budget>& budgets, bool via_origin,
                             const std::vector<int>& remaining) {
  const Scenario& s = lim.s;
  std::vector<int> rows(robots.size()), cols(remaining.size());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<int>(r);
  for (std::size_t c = 0; c < cols.size(); ++c) cols[c] = static_cast<int>(c);
  std::vector<char> barred;  // per matrix entry; empty when every pair fits
  if (!lim.bars_nothing) {
    for (int r : rows) {
      for (int c : cols)
        barred.push_back(lim.fits(robots[r], budgets[r], remaining[c], via_origin) ? 0 : 1);
    }
    if (std::find(barred.begin(), barred.end(), 1) == barred.end()) barred.clear();
  }
  if (via_origin && barred.empty() && lim.one_origin) {
    // The cost is separable (a robot term plus a package term): an optimal assignment of
    // min(rows, cols) pairs uses the cheapest packages (or robots) on their own term and any
    // matching among them, so the matrix shrinks to that square without changing the optimum.
    const Vec2 o = s.origin_of(remaining.front());
    std::vector<double> a(rows.size()), b(cols.size());
    for (std::size_t r = 0; r < a.size(); ++r)
      a[r] = paths::travel_distance(lim.metric, budgets[r].at, o);
    for (std::size_t c = 0; c < b.size(); ++c) {
      b[c] = paths::travel_distance(lim.metric, o, s.goals[remaining[c]]);
    }
    if (rows.size() <= cols.size())
      cols = cheapest(b, rows.size());
    else
      rows = cheapest(a, cols.size());
  }
  const auto matrix = [&](const std::vector<int>& rs, const std::vector<int>& cs, double* worst) {
    std::vector<double> cost;
    cost.reserve(rs.size() * cs.size());
    for (int r : rs) {
      for (int c : cs) {
        cost.push_back(lim.leg(budgets[r], remaining[c], via_origin));
        *worst = std::max(*worst, cost.back());
      }
    }
    return cost;
  };
  double worst = 0.0;
  std::vector<double> cost = matrix(rows, cols, &worst);
  const double bar =
      (worst + 1.0) * (static_cast<double>(std::min(rows.size(), cols.size())) + 1.0);
  const auto is_barred = [&](int r, int c) {
    return !barred.empty() && barred[static_cast<std::size_t>(r) * remaining.size() + c] != 0;
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (is_barred(rows[r], cols[c])) cost[r * cols.size() + c] = bar;
    }
  }
  if (!lim.one_origin && rows.size() < cols.size()) {
    // Some optimal assignment gives every row one of its `rows` cheapest columns (were a row's
    // column outside them, one of them is free and no dearer): keep only their union.
    std::vector<char> keep(cols.size(), 0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (int c : cheapest_of_row(cost, cols.size(), r, rows.size())) keep[c] = 1;
    }
    std::vector<int> kept;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (keep[c]) kept.push_back(cols[c]);
    }
    if (kept.size() < cols.size()) {
      std::vector<double> pruned;
      pruned.reserve(rows.size() * kept.size());
      for (std::size_t r = 0; r < rows.size(); ++r) {
        for (std::size_t c = 0; c < cols.size(); ++c) {
          if (keep[c]) pruned.push_back(cost[r * cols.size() + c]);
        }
      }
      cols = std::move(kept);
      cost = std::move(pruned);
    }
  }
  assign::CostMatrix cm{static_cast<int>(rows.size()), static_cast<int>(cols.size()),
                        std::move(cost)};
  const auto row_to_col = assign::solve_assignment(cm);
  std::vector<int> pick(robots.size(), -1);
  for (std::size_t i = 0; i < row_to_col.size(); ++i) {
    const int c = row_to_col[i];
    if (c >= 0 && !is_barred(rows[i], cols[c])) pick[rows[i]] = remaining[cols[c]];
  }
  return pick;
}

// Rounds until every package is delivered or no robot can take another within its zone, range
// and the deadline; `per_robot` assignment steps per round. The packages left over are unserved
// (docs/baselines.md, "Operating limits").
Plan plan_rounds(const Scenario& s, const HungarianParams& p, int per_robot) {
  assert(find_scenario_problems(s).empty());
  const RoundLimits lim(s, p.return_to_depot);
  auto builders = start_builders(s);
  std::vector<int> remaining(s.goals.size());
  for (std::size_t k = 0; k < remaining.size(); ++k) remaining[k] = static_cast<int>(k);
  std::vector<char> taken(s.goals.size(), 0);
  while (!remaining.empty()) {
    std::vector<std::vector<int>> batches(builders.size());
    std::vector<int> active(builders.size());  // robots still loading this round
    std::vector<Budget> budgets(builders.size());
    for (std::size_t r = 0; r < builders.size(); ++r) {
      active[r] = static_cast<int>(r);
      budgets[r] = {builders[r].position(), builders[r].distance(), builders[r].time(),
                    s.capacity_of(static_cast<int>(r)), builders[r].position()};
    }
    bool any = false;
    for (int step = 0; step < per_robot && !remaining.empty() && !active.empty(); ++step) {
      const auto pick = assign_step(lim, active, budgets, step == 0, remaining);
      std::vector<int> next_active;
      std::vector<Budget> next_budgets;
      for (std::size_t i = 0; i < active.size(); ++i) {
        if (pick[i] < 0) continue;
        batches[active[i]].push_back(pick[i]);
        taken[pick[i]] = 1;
        next_active.push_back(active[i]);
        next_budgets.push_back(lim.after(active[i], budgets[i], pick[i], step == 0));
        any = true;
      }
      remove_taken(&remaining, taken);
      active = std::move(next_active);
      budgets = std::move(next_budgets);
    }
    if (!any) break;  // no robot can take another package
    execute_round(s, batches, builders);
  }
  Plan plan = finish(s, builders, p);
  if (!remaining.empty()) {
    const bool ret = p.return_to_depot;
    report_unserved(s, remaining, limits::direct_reach(s, ret), ret, &plan);
  }
  return plan;
}

}  // namespace

Plan plan_hungarian(const Scenario& scenario, const HungarianParams& params) {
  return plan_rounds(scenario, params, 1);
}

Plan plan_hungarian_batched(const Scenario& scenario, const HungarianParams& params) {
  int most = scenario.capacity;  // steps per round: the largest capacity (sizes stop it sooner)
  for (int m = 0; m < scenario.fleet_size(); ++m) most = std::max(most, scenario.capacity_of(m));
  return plan_rounds(scenario, params, most);
}

}  // namespace relayfleet::baselines
