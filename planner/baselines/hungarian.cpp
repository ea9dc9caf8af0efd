#include "planner/baselines/hungarian.hpp"

#include <algorithm>
#include <cassert>

#include "planner/assign/lap.hpp"
#include "planner/baselines/unserved.hpp"
#include "planner/limits/reach.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::baselines {
namespace {

using schedule::TimelineBuilder;

std::vector<TimelineBuilder> start_builders(const Scenario& s) {
  std::vector<TimelineBuilder> b;
  b.reserve(s.robots.size());
  for (int m = 0; m < s.fleet_size(); ++m) b.emplace_back(m, s.robots[m], s.speed, s.service_time);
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

Plan finish(const Scenario& s, std::vector<TimelineBuilder>& builders, const HungarianParams& p) {
  Plan plan;
  for (auto& b : builders) {
    if (p.return_to_depot && !b.timeline().actions.empty()) b.travel(s.depot);
    plan.timelines.push_back(b.take());
  }
  plan.predicted = schedule::predict(s, plan.timelines);
  plan.status = PlanStatus::kOk;
  return plan;
}

// Robots carry batches[r] (package ids in delivery order) out of the depot this round.
void execute_round(const Scenario& s, const std::vector<std::vector<int>>& batches,
                   std::vector<TimelineBuilder>& builders) {
  for (std::size_t r = 0; r < batches.size(); ++r) {
    if (batches[r].empty()) continue;
    auto& b = builders[r];
    b.travel(s.depot);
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
};

// The limits a round is built under: the zones as robot x package permissions, and whether each
// robot must keep the range to drive back to the depot. Without limits every robot may serve
// every package with infinite range and time: one zone holding every robot.
struct RoundLimits {
  const Scenario& s;
  bool ret = false;
  std::vector<char> allowed;  // allowed[m * N + k]: limits::may_serve(s, m, k)
  bool bars_nothing = true;   // every pair fits in every round: all allowed, no range, no deadline

  RoundLimits(const Scenario& scenario, bool return_to_depot) : s(scenario), ret(return_to_depot) {
    for (int m = 0; m < s.fleet_size(); ++m) {
      for (int k = 0; k < s.packages(); ++k) {
        allowed.push_back(limits::may_serve(s, m, k) ? 1 : 0);
        if (!allowed.back()) bars_nothing = false;
      }
      if (s.range_of(m) < kUnlimited) bars_nothing = false;
    }
    if (s.deadline < kUnlimited) bars_nothing = false;
  }

  // The leg (m) robot m, at `b`, drives to deliver package k next: through the depot when
  // `via_depot`, else straight on.
  double leg(const Budget& b, int k, bool via_depot) const {
    const Vec2 g = s.goals[k];
    return via_depot ? distance(b.at, s.depot) + distance(s.depot, g) : distance(b.at, g);
  }

  // The budget after that delivery (a pickup first when `via_depot`).
  Budget after(const Budget& b, int k, bool via_depot) const {
    const double d = leg(b, k, via_depot);
    const int services = via_depot ? 2 : 1;
    return {s.goals[k], b.distance + d, b.time + d / s.speed + services * s.service_time};
  }

  // True when robot m may deliver k next and stay within its zone, its range (keeping the drive
  // back when `ret`) and the deadline.
  bool fits(int m, const Budget& b, int k, bool via_depot) const {
    if (!allowed[static_cast<std::size_t>(m) * s.packages() + k]) return false;
    const Budget next = after(b, k, via_depot);
    const double back = ret ? distance(next.at, s.depot) : 0.0;
    return limits::within_limit(next.distance + back, s.range_of(m)) &&
           limits::within_limit(next.time, s.deadline);
  }
};

// One assignment step: rows are the `robots` at `budgets`, columns the remaining packages, the
// cost RoundLimits::leg. A pair the robot cannot take (RoundLimits::fits) costs more than any
// whole matching and is dropped afterwards, so the assignment serves as many robots as it can
// and, among those matchings, the cheapest. Returns row -> package id (-1: none).
std::vector<int> assign_step(const RoundLimits& lim, const std::vector<int>& robots,
                             const std::vector<Budget>& budgets, bool via_depot,
                             const std::vector<int>& remaining) {
  const Scenario& s = lim.s;
  std::vector<int> rows(robots.size()), cols(remaining.size());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<int>(r);
  for (std::size_t c = 0; c < cols.size(); ++c) cols[c] = static_cast<int>(c);
  std::vector<char> barred;  // per matrix entry; empty when every pair fits
  if (!lim.bars_nothing) {
    for (int r : rows) {
      for (int c : cols)
        barred.push_back(lim.fits(robots[r], budgets[r], remaining[c], via_depot) ? 0 : 1);
    }
    if (std::find(barred.begin(), barred.end(), 1) == barred.end()) barred.clear();
  }
  if (via_depot && barred.empty()) {
    // The cost is separable (a robot term plus a package term): an optimal assignment of
    // min(rows, cols) pairs uses the cheapest packages (or robots) on their own term and any
    // matching among them, so the matrix shrinks to that square without changing the optimum.
    std::vector<double> a(rows.size()), b(cols.size());
    for (std::size_t r = 0; r < a.size(); ++r) a[r] = distance(budgets[r].at, s.depot);
    for (std::size_t c = 0; c < b.size(); ++c) b[c] = distance(s.depot, s.goals[remaining[c]]);
    if (rows.size() <= cols.size())
      cols = cheapest(b, rows.size());
    else
      rows = cheapest(a, cols.size());
  }
  assign::CostMatrix cm{static_cast<int>(rows.size()), static_cast<int>(cols.size()), {}};
  cm.cost.reserve(static_cast<std::size_t>(cm.rows) * cm.cols);
  double worst = 0.0;
  for (int r : rows) {
    for (int c : cols) {
      cm.cost.push_back(lim.leg(budgets[r], remaining[c], via_depot));
      worst = std::max(worst, cm.cost.back());
    }
  }
  const double bar = (worst + 1.0) * (std::min(cm.rows, cm.cols) + 1.0);
  for (std::size_t i = 0; i < barred.size(); ++i) {
    if (barred[i]) cm.cost[i] = bar;
  }
  const auto row_to_col = assign::solve_assignment(cm);
  std::vector<int> pick(robots.size(), -1);
  for (std::size_t i = 0; i < row_to_col.size(); ++i) {
    const int c = row_to_col[i];
    if (c >= 0 && (barred.empty() || !barred[i * cols.size() + c])) {
      pick[rows[i]] = remaining[cols[c]];
    }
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
      budgets[r] = {builders[r].position(), builders[r].distance(), builders[r].time()};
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
        next_budgets.push_back(lim.after(budgets[i], pick[i], step == 0));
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
  return plan_rounds(scenario, params, scenario.capacity);
}

}  // namespace relayfleet::baselines
