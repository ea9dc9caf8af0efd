#include "planner/relay/leg_search.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "planner/pdp/adaptive.hpp"
#include "planner/pdp/ruin.hpp"
#include "planner/relay/legs.hpp"

namespace relayfleet::relay {
namespace {

using pdp::Problem;
using pdp::Solution;
using Rng = cvrp::Rng;

// Requests taken out per iteration: uniform in [1, max], max = pdp::max_ruin(n), and up to half
// of them for up to kSmall requests.
constexpr int kSmall = 40;
// Hubs tried per request: those of the smallest detour.
constexpr int kNearHubs = 4;
// Placements tried, cheapest first, until one keeps the timing across robots; in recreate each
// but the last is skipped with chance kBlink, for diversity.
constexpr int kTries = 4;
constexpr double kBlink = 0.1;
// Regret insertion is used up to this many requests; above, greedy insertion only (regret costs
// a pass over every pending request per insertion).
constexpr int kRegretRequests = 300;
// Local search runs on a recreated solution within this fraction above the current one.
constexpr double kPolishWithin = 0.01;
// After this many iterations without a new best the search goes back to its best solution.
constexpr long long kStagnation = 2000;
// The annealing temperature is kHotter times pdp's (from 80 % to 4 % of the mean distance per
// request): on the PDPT instances, where sizes up to 99 fill a capacity of 100, pdp's schedule
// holds the search in its first local optimum (docs/relay.md, "Acceptance").
constexpr double kHotter = 40.0;
// Chance that a recreate puts requests back whole only (no split tried).
constexpr double kWholeOnly = 0.5;
constexpr int kReportEvery = 200;
constexpr double kImprovement = 1e-9;  // m

// The operators: pdp's four removals, everything through one hub, and the requests nearest one
// hub put back through it (each split there where it can be): a group of transfers whose
// shared detour to the hub no single one of them pays for.
constexpr int kHubRuin = pdp::kRuins;
constexpr int kHubGroup = pdp::kRuins + 1;
constexpr int kOperators = pdp::kRuins + 2;

bool has_split(const Solution& s) {
  return std::any_of(s.second_of.begin(), s.second_of.end(), [](int m) { return m >= 0; });
}

class LegSearch {
 public:
  LegSearch(const Problem& p, const LegSearchParams& params, SearchClock& clock)
      : p_(p), params_(params), clock_(clock), rng_(params.seed), hubs_(near_hubs(p, kNearHubs)) {
    if (p.relay_points.empty()) return;
    legs_of_.resize(p.packages);
    for (int r = 0; r < static_cast<int>(p.requests.size()); ++r) {
      legs_of_[p.requests[r].package].push_back(r);
    }
  }

  Solution run(Solution start) {
    const int n = static_cast<int>(p_.requests.size());
    Solution current = std::move(start);
    // Requests the start left out get a try first (each insertion keeps every rule).
    recreate(&current, false);
    Solution best = current;
    clock_.report("relay leg search", best.distance);
    if (n == 0 || (params_.iterations <= 0 && !clock_.limited())) return best;
    const int ruin_max = n <= kSmall ? std::max(pdp::max_ruin(n), n / 2) : pdp::max_ruin(n);
    const double scale = kHotter * std::max(current.distance / n, 1e-9);
    pdp::OperatorWeights<kOperators> weights;
    long long last_best = 0;
    for (long long it = 0; params_.iterations <= 0 || it < params_.iterations; ++it) {
      if (clock_.expired()) {
        clock_.note_stopped_by_time();
        break;
      }
      if (params_.patience > 0 && it - last_best >= params_.patience) break;
      if ((it - last_best) > 0 && (it - last_best) % kStagnation == 0) current = best;
      const double t = pdp::temperature(scale, pdp::spent(it, params_.iterations, clock_));
      const int op = weights.draw(rng_);
      Solution next = current;
      const int count = 1 + rng_.below(ruin_max);
      // The hub of the two hub operators (-1 without hubs: a random removal instead).
      const int h = op >= kHubRuin && !p_.hubs.empty() ? rng_.below(static_cast<int>(p_.hubs.size()))
                                                       : -1;
      std::vector<int> touched;
      if (op == kHubGroup && h >= 0) {
        touched = ruin_hub(count, h, &next);
        // Through hub h first, whole where no split fits.
        const std::vector<int> only = {h};
        for (int r : touched) insert_timed(p_, r, only, kTries, &next, &rng_, 0.0, true);
        recreate(&next, true);
        // The other routes have not yet made room for the hub: polish them all before judging
        // (small instances; larger ones the requests touched).
        if (n <= kSmall) {
          touched.resize(n);
          std::iota(touched.begin(), touched.end(), 0);
        }
        polish(touched, &next);
      } else {
        touched = op >= kHubRuin ? ruin_hub(count, h, &next)
                                 : pdp::apply_ruin(static_cast<pdp::Ruin>(op), p_, count, rng_, &next);
        recreate(&next, true);
        if (next.unassigned.size() <= current.unassigned.size() &&
            next.distance < current.distance * (1.0 + kPolishWithin)) {
          polish(touched, &next);
        }
      }
      const double score = pdp::accept(std::move(next), t, rng_, &current, &best);
      if (score == pdp::kScoreBest) last_best = it;
      weights.credit(op, score);
      if ((it + 1) % kReportEvery == 0) clock_.report("relay leg search", best.distance);
    }
    pdp::update_distance(&best);
    return best;
  }

 private:
  // Everything through hub h: the requests split there, then those whose detour through it is
  // smallest, up to `count`. Without hubs (h = -1), a random removal.
  std::vector<int> ruin_hub(int count, int h, Solution* s) {
    if (h < 0) return pdp::apply_ruin(pdp::Ruin::kRandom, p_, count, rng_, s);
    std::vector<std::pair<double, int>> ranked;
    for (int r = 0; r < static_cast<int>(p_.requests.size()); ++r) {
      if (s->route_of[r] < 0) continue;
      const bool through = pdp::is_split(*s, r) && hub_of(*s, r) == h;
      ranked.emplace_back(through ? -1.0 : pdp::hub_detour(p_, r, h), r);
    }
    const auto k = static_cast<std::ptrdiff_t>(std::min<std::size_t>(count, ranked.size()));
    std::partial_sort(ranked.begin(), ranked.begin() + k, ranked.end());
    std::vector<int> out;
    for (std::ptrdiff_t i = 0; i < k; ++i) out.push_back(ranked[i].second);
    for (int r : out) pdp::remove(p_, r, s);
    return out;
  }

  int hub_of(const Solution& s, int r) const {
    for (const pdp::Stop& stop : s.routes[s.route_of[r]].stops) {
      if (stop.request == r && stop.leg != 0) return stop.hub;
    }
    return -1;
  }

  // Puts every left-out request back: by regret (the request whose best placement is most
  // ahead of its second best first) or greedily in a random order.
  void recreate(Solution* s, bool vary) {
    insert_pending(s, vary);
    whole_chains(s);
  }

  // In a chain, a package some of whose legs are left out is left out whole: its other legs are
  // taken out too, so that fewer requests left out means fewer packages left out.
  void whole_chains(Solution* s) {
    if (legs_of_.empty() || s->unassigned.empty()) return;
    thread_local std::vector<char> out;
    out.assign(legs_of_.size(), 0);
    for (int r : s->unassigned) out[p_.requests[r].package] = 1;
    for (std::size_t k = 0; k < legs_of_.size(); ++k) {
      if (!out[k]) continue;
      for (int r : legs_of_[k]) {
        if (s->route_of[r] >= 0) pdp::remove(p_, r, s);
      }
    }
  }

  void insert_pending(Solution* s, bool vary) {
    std::vector<int> pending = s->unassigned;
    const bool regret = static_cast<int>(p_.requests.size()) <= kRegretRequests &&
                        (!vary || rng_.below(2) == 0);
    // A varied recreate puts requests back whole only with chance kWholeOnly: pdp's moves at
    // pdp's cost, so that the routing between transfers advances as fast as pdp's does.
    const bool whole_only = vary && !p_.hubs.empty() && rng_.unit() < kWholeOnly;
    static const std::vector<int> kNoHubs;
    auto hubs = [&](int r) -> const std::vector<int>& { return whole_only ? kNoHubs : hubs_[r]; };
    if (!regret) {
      rng_.shuffle(pending);
      for (int r : pending) insert_timed(p_, r, hubs(r), kTries, s, &rng_, vary ? kBlink : 0.0);
      return;
    }
    while (!pending.empty()) {
      std::size_t pick = 0;
      double most = -1.0;
      for (std::size_t i = 0; i < pending.size(); ++i) {
        const std::vector<Placement> at = placements(p_, *s, pending[i], hubs(pending[i]), 2);
        const double r = at.empty() ? kUnlimited * 2.0
                         : at.size() == 1 ? kUnlimited
                                          : at[1].delta - at[0].delta;
        if (r > most) {
          most = r;
          pick = i;
        }
      }
      insert_timed(p_, pending[pick], hubs(pending[pick]), kTries, s, &rng_, vary ? kBlink : 0.0);
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  }

  // pdp's local search on the touched requests carried whole, undone when it breaks the timing
  // across robots; then each touched request is taken out and put back at its best placement,
  // whole or split, when that is shorter.
  void polish(const std::vector<int>& touched, Solution* s) {
    std::vector<int> whole;
    for (int r : touched) {
      if (s->route_of[r] >= 0 && !pdp::is_split(*s, r)) whole.push_back(r);
    }
    const bool timing = has_split(*s) || !p_.relay_points.empty() || p_.deadline < kUnlimited;
    if (timing) {
      Solution kept = *s;
      pdp::local_search(p_, whole, rng_, s);
      if (!timed_ok(p_, *s)) *s = std::move(kept);
    } else {
      pdp::local_search(p_, whole, rng_, s);
    }
    if (p_.hubs.empty()) return;
    for (int r : touched) {
      if (s->route_of[r] < 0) continue;
      Solution kept = *s;
      pdp::remove(p_, r, s);
      if (!insert_timed(p_, r, hubs_[r], kTries, s) || s->distance >= kept.distance - kImprovement) {
        *s = std::move(kept);
      }
    }
  }

  const Problem& p_;
  LegSearchParams params_;
  SearchClock& clock_;
  Rng rng_;
  std::vector<std::vector<int>> hubs_;
  std::vector<std::vector<int>> legs_of_;  // in a chain, each package's requests
};

}  // namespace

Solution leg_search(const Problem& p, Solution start, const LegSearchParams& params,
                    SearchClock& clock) {
  return LegSearch(p, params, clock).run(std::move(start));
}

}  // namespace relayfleet::relay
