#include "planner/pdp/search.hpp"

#include <algorithm>
#include <numeric>

#include "planner/pdp/adaptive.hpp"
#include "planner/pdp/ruin.hpp"

namespace relayfleet::pdp {
namespace {

// The chance that recreate skips a candidate route for a request (Christiaens & Vanden Berghe's
// blinks), for diversity.
constexpr double kBlink = 0.02;
// Local search runs on a recreated solution within this fraction above the current one.
constexpr double kPolishWithin = 0.01;
// A search whose best has not improved for this many iterations starts again from a fresh
// construction (keeping its best): on small instances a deep local optimum otherwise holds it
// for the rest of the budget.
constexpr long long kStagnation = 5000;
// Progress reports: at most one per this many iterations.
constexpr int kReportEvery = 200;

// Inserts every left-out request, in an order drawn from: random, the longest direct haul
// first, or the fewest servable robots first.
void recreate(const Problem& p, Rng& rng, Solution* s, double blink) {
  std::vector<int> order;
  order.swap(s->unassigned);
  rng.shuffle(order);
  const int how = rng.below(3);
  if (how == 1) {
    std::stable_sort(order.begin(), order.end(), [&p](int a, int b) {
      return p.dist(p.requests[a].pickup, p.requests[a].delivery) >
             p.dist(p.requests[b].pickup, p.requests[b].delivery);
    });
  } else if (how == 2) {
    std::stable_sort(order.begin(), order.end(), [&p](int a, int b) {
      return p.requests[a].robots.size() < p.requests[b].robots.size();
    });
  }
  for (int r : order) insert_best(p, r, blink, rng, s);
}

Solution construct(const Problem& p, Rng& rng) {
  Solution s = empty_solution(p);
  recreate(p, rng, &s, 0.0);
  return s;
}

}  // namespace

Solution search(const Problem& p, const SearchParams& params, SearchClock& clock) {
  Rng rng(params.seed);
  Solution current = construct(p, rng);
  std::vector<int> all(p.requests.size());
  std::iota(all.begin(), all.end(), 0);
  local_search(p, all, rng, &current);
  Solution best = current;
  clock.report("pdp search", best.distance);
  const int n = static_cast<int>(p.requests.size());
  if (n == 0 || (params.iterations <= 0 && !clock.limited())) return best;
  // Requests taken out per iteration: uniform in [1, max_ruin(n)].
  const int ruin_max = max_ruin(n);
  const double scale = std::max(current.distance / n, 1e-9);
  OperatorWeights<kRuins> w;
  long long last_best = 0;
  for (long long it = 0; params.iterations <= 0 || it < params.iterations; ++it) {
    if (clock.expired()) {
      clock.note_stopped_by_time();
      break;
    }
    if (it - last_best >= kStagnation) {
      current = construct(p, rng);
      local_search(p, all, rng, &current);
      last_best = it;
    }
    const double t = temperature(scale, spent(it, params.iterations, clock));
    const Ruin ruin = static_cast<Ruin>(w.draw(rng));
    Solution next = current;
    const int count = 1 + rng.below(ruin_max);
    std::vector<int> touched = apply_ruin(ruin, p, count, rng, &next);
    recreate(p, rng, &next, kBlink);
    // Local search only where it may lead somewhere: a recreated solution far above the current
    // one is rejected anyway.
    if (next.unassigned.size() <= current.unassigned.size() &&
        next.distance < current.distance * (1.0 + kPolishWithin)) {
      local_search(p, touched, rng, &next);
    }
    const double score = accept(std::move(next), t, rng, &current, &best);
    if (score == kScoreBest) last_best = it;
    w.credit(static_cast<int>(ruin), score);
    if ((it + 1) % kReportEvery == 0) clock.report("pdp search", best.distance);
  }
  update_distance(&best);
  return best;
}

}  // namespace relayfleet::pdp
