#include "planner/relay/relay.hpp"

#include <algorithm>
#include <chrono>
#include <tuple>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/limits/zones.hpp"
#include "planner/relay/zone_tree.hpp"
#include "planner/vcst/vcst.hpp"

namespace relayfleet::relay {
namespace {

// How good a plan is: feasible (ok, serving everything, breaking no limit) before infeasible;
// among infeasible ones those that break no limit, then the fewest unserved; then the fleet
// distance, then the makespan.
struct Rank {
  int infeasible = 0;
  int breaks = 0;
  std::size_t unserved = 0;
  double distance = 0.0;
  double makespan = 0.0;
  auto key() const { return std::tie(infeasible, breaks, unserved, distance, makespan); }
};

Rank rank_of(const Scenario& s, const Plan& p) {
  Rank r;
  r.breaks = limits::find_limit_breaches(s, p).empty() ? 0 : 1;
  r.unserved = p.unserved.size();
  r.infeasible = (p.status != PlanStatus::kOk || r.breaks || r.unserved) ? 1 : 0;
  r.distance = p.predicted.fleet_distance;
  r.makespan = p.predicted.makespan;
  return r;
}

class Search {
 public:
  Search(const Scenario& s, const RelayParams& p) : s_(s), p_(p), t0_(std::chrono::steady_clock::now()) {}

  Plan run() {
    baselines::CvrpMethodParams cp;
    cp.seed = p_.seed;
    cp.iterations = p_.iterations;
    cp.time_limit = p_.time_limit;
    offer(baselines::plan_cvrp(s_, cp));
    vcst::VcstParams vp;
    vp.seed = p_.seed;
    offer(vcst::plan_vcst(s_, vcst::Variant::kRcp, vp));
    if (s_.has_zones()) {
      for (double w : {1.5, 2.5}) {
        if (out_of_time()) break;
        offer(plan_zone_tree(s_, s_.zones, options(w)));
      }
    } else if (!s_.range.empty()) {
      balance_virtual_zones();
    }
    return std::move(best_);
  }

 private:
  TreeOptions options(double handoff_weight) const {
    TreeOptions o;
    o.seed = p_.seed;
    o.iterations = p_.iterations;
    o.time_limit = p_.time_limit;
    o.fleet_all = s_.deadline < kUnlimited;
    o.handoff_weight = handoff_weight;
    return o;
  }

  // Virtual zones: the robots' power cells, reweighted so that robots that would need more than
  // their range get smaller cells and robots with range to spare larger ones (docs/relay.md).
  void balance_virtual_zones() {
    const int m = s_.fleet_size();
    std::vector<double> w(m, 0.0), spacing(m, 0.0), best_w = w;
    for (int i = 0; i < m; ++i) {
      double near = 0.0;
      for (int j = 0; j < m; ++j) {
        const double d = distance(s_.robots[i], s_.robots[j]);
        if (j != i && d > 0.0 && (near == 0.0 || d < near)) near = d;
      }
      spacing[i] = near;
    }
    const int rounds = std::max(1, p_.balance_rounds);
    double best_excess = kUnlimited, step = 0.5;
    for (int round = 0; round < rounds && !out_of_time(); ++round) {
      TreeOptions o = options(0.5);
      o.respect_range = false;
      Plan plan = plan_zone_tree(s_, power_zones(s_, w), o);
      double excess = 0.0;
      std::vector<double> shift(m, 0.0);
      for (int i = 0; i < m; ++i) {
        const double used = plan.predicted.robot_distance[i], b = s_.range_of(i);
        int trips = 0;
        for (const Action& a : plan.timelines[i].actions) trips += a.kind == ActionKind::kPickup;
        // Moving a cell edge by d metres changes the robot's round trips by about 2 d each.
        const double d = (b - used) / (2.0 * std::max(1, trips));
        excess += std::max(0.0, used - b);
        shift[i] = used > b ? d : 0.5 * d;
      }
      if (excess < best_excess) {
        best_excess = excess, best_w = w;
      } else {
        step *= 0.5;  // the last step overshot: go back to the best weights, half as far
        w = best_w;
      }
      offer(std::move(plan));
      if (excess == 0.0) return;
      // Moving the i-j edge by d towards j takes a weight difference of 2 d |p_i - p_j|; the
      // cells move together, so each moves a share `step` of what it alone would need.
      for (int i = 0; i < m; ++i) w[i] += step * 2.0 * shift[i] * spacing[i];
    }
    // No weights put every robot within its range: the best ones, trips that do not fit left out.
    if (!out_of_time()) offer(plan_zone_tree(s_, power_zones(s_, best_w), options(0.5)));
  }

  bool out_of_time() const {
    if (p_.time_limit <= 0.0) return false;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    return elapsed >= p_.time_limit;
  }

  void offer(Plan plan) {
    const Rank r = rank_of(s_, plan);
    if (!have_ || r.key() < best_rank_.key()) {
      best_ = std::move(plan);
      best_rank_ = r;
      have_ = true;
    }
  }

  const Scenario& s_;
  RelayParams p_;
  std::chrono::steady_clock::time_point t0_;
  Plan best_;
  Rank best_rank_;
  bool have_ = false;
};

}  // namespace

Plan plan_relay(const Scenario& s, const RelayParams& p) {
  Plan plan = Search(s, p).run();
  plan.method.clear();
  plan.params.clear();
  return plan;
}

}  // namespace relayfleet::relay
