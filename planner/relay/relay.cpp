#include "planner/relay/relay.hpp"

#include <algorithm>
#include <functional>
#include <iterator>
#include <tuple>
#include <utility>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/baselines/hungarian.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/pdp/pdp.hpp"
#include "planner/pdp/problem.hpp"
#include "planner/pdp/search.hpp"
#include "planner/relay/handoff_span.hpp"
#include "planner/relay/leg_search.hpp"
#include "planner/relay/legs.hpp"
#include "planner/relay/repack.hpp"
#include "planner/relay/rescue.hpp"
#include "planner/relay/virtual_zones.hpp"
#include "planner/relay/zone_tree.hpp"
#include "planner/vcst/vcst.hpp"

namespace relayfleet::relay {
namespace {

// At the defaults the pdp candidate is pdp's plan at its own default.
static_assert(kPdpIterationsPer * baselines::kDefaultCvrpIterations == pdp::kDefaultIterations);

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

// The zone-tree plans tried under zones: handoff weight and side entries (docs/relay.md).
constexpr std::pair<double, bool> kZoneTreeVariants[] = {{1.5, false}, {2.5, false}, {1.5, true}};
constexpr double kBalanceHandoffWeight = 1.5;

class Search {
 public:
  Search(const Scenario& s, const RelayParams& p, SearchClock& clock)
      : s_(s),
        p_(p),
        clock_(clock),
        // Around obstacles only the searches over requests and legs run: the zone trees,
        // virtual zones and vcst-rcp place handoffs in the open plane (docs/relay.md).
        special_(!baselines::uses_general_form(s) && !paths::has_obstacles(s)),
        problem_(pdp::make_problem(s, pdp::PdpParams{}.neighbours, s.transfer_points)) {}

  Plan run() {
    // The candidates (docs/relay.md, "What it does"): cvrp's plan where cvrp plans the scenario,
    // pdp's and hungarian-batched's, and vcst-rcp's in the special case, each as that method
    // makes it at its defaults; the leg search then starts from the best of those it can read.
    // The method's `auto` limit is three of the others' (docs/budgets.md): a third for cvrp, half
    // of what is left for pdp, the rest for the leg search and, under operating limits in the
    // special case, the zone-tree and virtual-zone plans.
    std::vector<pdp::Solution> seeds;
    if (baselines::cvrp_refusal(s_).empty()) {
      baselines::CvrpMethodParams cp;
      cp.seed = p_.seed;
      cp.iterations = p_.iterations;
      cp.clock = &clock_;
      if (clock_.limited()) cp.time_limit = clock_.remaining() / 3.0;
      Plan plan = baselines::plan_cvrp(s_, cp);
      if (auto seed = solution_of(problem_, plan)) seeds.push_back(std::move(*seed));
      offer(std::move(plan));
    }
    {
      pdp::SearchParams pp;
      pp.seed = p_.seed;
      pp.iterations = p_.pdp_iterations;
      pdp::Solution pdp_best = within(clock_.remaining() / 2.0, [&](SearchClock& sub) {
        return pdp::search(problem_, pp, sub);
      });
      offer(pdp::plan_of(s_, problem_, pdp_best));
      seeds.push_back(std::move(pdp_best));
      Plan batched = baselines::plan_hungarian_batched(s_, {});
      if (auto seed = solution_of(problem_, batched)) seeds.push_back(std::move(*seed));
      offer(std::move(batched));
    }
    if (special_) {
      vcst::VcstParams vp;
      vp.seed = p_.seed;
      offer(vcst::plan_vcst(s_, vcst::Variant::kRcp, vp));
    }
    search_legs(std::move(seeds));
    if (!special_) return std::move(best_);
    if (s_.has_zones()) {
      int left = static_cast<int>(std::size(kZoneTreeVariants));
      for (const auto& [weight, side] : kZoneTreeVariants) {
        if (out_of_time()) break;
        TreeOptions o = options(weight);
        o.side_entries = side;
        o.handoff_clearance = kHandoffClearance;
        o.time_limit = clock_.share(left--);
        offer(plan_zone_tree(s_, s_.zones, o));
      }
    } else if (!s_.range.empty() || s_.deadline < kUnlimited) {
      plan_virtual_zones();
      // Not under zones: the plans it makes there hand packages over with too little slack for
      // solid robots, whose detours at a shared edge then come late to a handoff or push a robot
      // over its zone's edge (docs/relay.md, "Chains").
      search_chains();
    }
    return std::move(best_);
  }

 private:
  // Runs f on a clock of its own with `seconds` of the method's time (none without a limit), its
  // progress passed on and a stop by time noted on the method's clock.
  pdp::Solution within(double seconds, const std::function<pdp::Solution(SearchClock&)>& f) {
    SearchClock sub(clock_.limited() ? std::max(seconds, 1e-3) : 0.0,
                    [this](const SearchProgress& p) { clock_.report(p.stage, p.best_cost); });
    pdp::Solution out = f(sub);
    if (sub.stopped_by_time()) clock_.note_stopped_by_time();
    return out;
  }

  // The leg search from the best seed, with what the time leaves (40 % of it when zone-tree or
  // virtual-zone plans follow).
  void search_legs(std::vector<pdp::Solution> seeds) {
    if (seeds.empty() || p_.leg_iterations <= 0 || out_of_time()) return;
    std::size_t best = 0;
    for (std::size_t i = 1; i < seeds.size(); ++i) {
      if (pdp::better(seeds[i], seeds[best])) best = i;
    }
    LegSearchParams lp;
    lp.seed = p_.seed;
    lp.iterations = p_.leg_iterations;
    lp.patience = p_.leg_patience;
    const double share = special_ && s_.has_limits() ? 0.4 : 1.0;
    pdp::Solution found = within(clock_.remaining() * share, [&](SearchClock& sub) {
      return leg_search(problem_, std::move(seeds[best]), lp, sub);
    });
    offer(pdp::plan_of(s_, problem_, found));
  }

  // The leg search over the best plan's chains (docs/relay.md, "Chains"): its relays kept where
  // they are, every leg free to move to any robot that may carry it, and each relay point also a
  // hub where a leg, or a package the plan leaves out, may be split; with what the time leaves.
  void search_chains() {
    if ((best_.relays.empty() && best_.unserved.empty()) || p_.leg_iterations <= 0 ||
        out_of_time()) {
      return;
    }
    std::vector<Vec2> hubs = s_.transfer_points;
    auto add = [&](Vec2 h) {
      if (std::find(hubs.begin(), hubs.end(), h) == hubs.end()) hubs.push_back(h);
    };
    for (const Vec2& r : best_.relays) add(r);
    // A package left out may also be split along its way, at a quarter, half or three quarters,
    // or where a robot meets the depot's robots half way.
    for (int k : best_.unserved) {
      const Vec2 a = s_.origin_of(k), b = s_.goals[k];
      for (double f : {0.25, 0.5, 0.75}) add(a + (b - a) * f);
    }
    if (!best_.unserved.empty()) {
      for (const Vec2& r : s_.robots) add((s_.depot + r) * 0.5);
    }
    auto chains = chains_of(s_, best_, pdp::PdpParams{}.neighbours, hubs);
    if (!chains || !timed_ok(chains->problem, chains->solution)) return;
    LegSearchParams lp;
    lp.seed = p_.seed;
    lp.iterations = p_.leg_iterations;
    lp.patience = p_.leg_patience;
    const pdp::Problem& problem = chains->problem;
    pdp::Solution found = within(clock_.remaining(), [&](SearchClock& sub) {
      return leg_search(problem, std::move(chains->solution), lp, sub);
    });
    offer(pdp::plan_of(s_, problem, found));
  }

  TreeOptions options(double handoff_weight) const {
    TreeOptions o;
    o.seed = p_.seed;
    o.iterations = p_.iterations;
    o.clock = &clock_;
    o.fleet_all = s_.deadline < kUnlimited;
    o.handoff_weight = handoff_weight;
    return o;
  }

  // Virtual zones (docs/relay.md, "Virtual zones"): robots grouped around sites, 1 to 4 robots
  // a group, each group working the power cell of its site.
  void plan_virtual_zones() {
    const int m = s_.fleet_size();
    std::vector<int> sizes;
    for (int per : {1, 2, 3, 4}) {
      const int k = (m + per - 1) / per;
      if (k >= 2 && std::find(sizes.begin(), sizes.end(), k) == sizes.end()) sizes.push_back(k);
    }
    for (int k : sizes) {
      if (out_of_time()) return;
      balance(k == m ? each_robot(s_) : group_robots(s_, k));
    }
  }

  // Weights of the groups' power cells such that groups that would need more than their robots'
  // ranges get smaller cells and groups with range to spare larger ones. Weights are searched
  // with a cheaper routing budget; the best are then planned at the full budget, trips no robot
  // can take within its range left out.
  void balance(const RobotGroups& groups) {
    const int n = static_cast<int>(groups.sites.size());
    std::vector<double> spacing(n, 0.0), radius(n, 0.0), range(n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double d = distance(groups.sites[i], groups.sites[j]);
        if (j != i && d > 0.0 && (spacing[i] == 0.0 || d < spacing[i])) spacing[i] = d;
      }
      radius[i] = distance(groups.sites[i], s_.depot);
      for (int r : groups.robots[i]) range[i] += s_.range_of(r);
    }
    struct Trial {
      std::vector<double> w;
      std::vector<double> shift;  // m, how far each cell's edges should move (+ = grow)
      double excess = kUnlimited; // m beyond the ranges, summed over the groups
      std::size_t unserved = 0;   // packages left out when ranges are respected
      bool better_than(const Trial& o) const { return std::tie(unserved, excess) < std::tie(o.unserved, o.excess); }
      bool done() const { return unserved == 0 && excess == 0.0; }
    };
    TreeOptions cheap = options(kBalanceHandoffWeight);
    cheap.respect_range = false;
    cheap.iterations = std::max<long long>(10, p_.iterations / 5);
    TreeOptions within = cheap;
    within.respect_range = true;
    auto evaluate = [&](std::vector<double> w) {
      Trial t{std::move(w), std::vector<double>(n, 0.0), 0.0, 0};
      const auto zones = power_zones(s_, groups, t.w);
      Plan plan = plan_zone_tree(s_, zones, cheap);
      for (int i = 0; i < n; ++i) {
        if (range[i] >= kUnlimited) continue;  // no range to balance against (a deadline only)
        double used = 0.0;
        int trips = 0;
        for (int r : groups.robots[i]) {
          used += plan.predicted.robot_distance[r];
          for (const Action& a : plan.timelines[r].actions) trips += a.kind == ActionKind::kPickup;
        }
        // Moving a cell edge by d metres changes each of the group's round trips by about 2 d.
        const double d = (range[i] - used) / (2.0 * std::max(1, trips));
        t.excess += std::max(0.0, used - range[i]);
        t.shift[i] = used > range[i] ? d : 0.5 * d;
      }
      offer(std::move(plan));
      // What the weights give when no robot may pass its range: the packages left out.
      Plan kept = plan_zone_tree(s_, zones, within);
      t.unserved = kept.unserved.size();
      offer(std::move(kept));
      return t;
    };
    // First a one-parameter family: w_i = alpha |s_i - S| spacing_i moves every edge about
    // alpha spacing / 2 towards the depot, where the flow and so the work per metre is largest.
    Trial best;
    for (double alpha : {0.0, 0.25, 0.5, 1.0}) {
      if (out_of_time()) return;
      std::vector<double> w(n);
      for (int i = 0; i < n; ++i) w[i] = alpha * radius[i] * spacing[i];
      Trial t = evaluate(std::move(w));
      if (best.w.empty() || t.better_than(best)) best = std::move(t);
      if (best.unserved == 0) break;
    }
    // Then each cell on its own: moving the i-j edge by d towards j takes a weight difference
    // of 2 d |s_i - s_j|; cells move together, so each moves a share `step` of its own need.
    double step = 0.5;
    for (int round = 0; round < p_.balance_rounds && best.unserved > 0 && !out_of_time(); ++round) {
      std::vector<double> w = best.w;
      for (int i = 0; i < n; ++i) w[i] += step * 2.0 * best.shift[i] * spacing[i];
      Trial t = evaluate(std::move(w));
      if (t.better_than(best)) {
        best = std::move(t);
      } else {
        step *= 0.5;
      }
    }
    if (!out_of_time()) offer(plan_zone_tree(s_, power_zones(s_, groups, best.w), options(kBalanceHandoffWeight)));
  }

  // True when the time is up; what is skipped then makes the plan one stopped by time.
  bool out_of_time() {
    if (!clock_.expired()) return false;
    clock_.note_stopped_by_time();
    return true;
  }

  // Keeps the best of the plan, the plan with rescue chains when it leaves packages out, and
  // its trips repacked onto fewer robots when it is a direct plan under a deadline or ranges.
  void offer(Plan plan) {
    if (special_ && !s_.has_zones()) {
      if (!plan.unserved.empty()) {
        keep(rescue_unserved(s_, plan));
      } else if (s_.has_limits()) {
        keep(repack_trips(s_, plan));
      }
    }
    keep(std::move(plan));
  }

  void keep(Plan plan) {
    const Rank r = rank_of(s_, plan);
    if (!have_ || r.key() < best_rank_.key()) {
      best_ = std::move(plan);
      best_rank_ = r;
      have_ = true;
    }
  }

  const Scenario& s_;
  RelayParams p_;
  SearchClock& clock_;
  bool special_;  // the special case: one depot, unit packages, one kind of robot, no ends
  pdp::Problem problem_;  // the scenario as requests, the transfer points its hubs
  Plan best_;
  Rank best_rank_;
  bool have_ = false;
};

}  // namespace

Plan plan_relay(const Scenario& s, const RelayParams& p, SearchClock& clock) {
  Plan plan = Search(s, p, clock).run();
  plan.method.clear();
  plan.params.clear();
  return plan;
}

}  // namespace relayfleet::relay
