#pragma once
// The adaptive operator choice, the annealing schedule and the acceptance of a ruin and recreate
// search (Ropke & Pisinger 2006), shared by the pdp method's search and the relay method's leg search
// (docs/pdp.md, "Search"; docs/relay.md, "The leg search").

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "planner/core/search_clock.hpp"
#include "planner/cvrp/random.hpp"
#include "planner/pdp/solution.hpp"

namespace relayfleet::pdp {

// Scores for a new best, an accepted better and an accepted worse solution; weights move by
// kReaction every kSegment iterations.
inline constexpr double kScoreBest = 33.0, kScoreBetter = 9.0, kScoreAccepted = 13.0;
inline constexpr double kReaction = 0.2;
inline constexpr int kSegment = 100;

/// N operators, each drawn in proportion to its weight; a weight follows the mean score its
/// operator earned over the last segment.
template <int N>
class OperatorWeights {
 public:
  OperatorWeights() { weight_.fill(1.0); }

  int draw(cvrp::Rng& rng) const {
    const double total = std::accumulate(weight_.begin(), weight_.end(), 0.0);
    double u = rng.unit() * total;
    for (int i = 0; i < N; ++i) {
      u -= weight_[i];
      if (u < 0.0) return i;
    }
    return N - 1;
  }

  /// Credits operator `op` with a score; every kSegment credits the weights move.
  void credit(int op, double score) {
    score_[op] += score;
    ++uses_[op];
    if (++credits_ % kSegment != 0) return;
    for (int i = 0; i < N; ++i) {
      if (uses_[i] > 0) {
        weight_[i] = (1.0 - kReaction) * weight_[i] + kReaction * score_[i] / uses_[i];
        weight_[i] = std::max(weight_[i], 0.05);
      }
      score_[i] = 0.0;
      uses_[i] = 0;
    }
  }

 private:
  std::array<double, N> weight_{};
  std::array<double, N> score_{};
  std::array<int, N> uses_{};
  long long credits_ = 0;
};

/// The most requests one ruin takes out of n: a share of 0.3 between 4 and 15, and all of them
/// for n <= 8 (a small instance may be ruined whole, which gets a search out of a local optimum
/// that no partial ruin leaves).
inline int max_ruin(int n) {
  constexpr double kShare = 0.3;
  constexpr int kMin = 4;
  constexpr int kMax = 15;
  return n <= 2 * kMin ? n : std::min(n, std::clamp(static_cast<int>(kShare * n), kMin, kMax));
}

/// Simulated annealing: the temperature (m) falls geometrically from kHot to kCold times `scale`
/// (the mean distance per request of the first solution) as the spent fraction f of the budget
/// goes from 0 to 1.
inline double temperature(double scale, double f) {
  constexpr double kHot = 0.02;
  constexpr double kCold = 0.001;
  return scale * kHot * std::pow(kCold / kHot, f);
}

/// The fraction of the budget spent after `it` iterations, in [0, 1]: of `iterations` (0 =
/// none), or of the clock's time limit, whichever is further.
inline double spent(long long it, long long iterations, const SearchClock& clock) {
  double f = iterations > 0 ? static_cast<double>(it) / static_cast<double>(iterations) : 0.0;
  if (clock.limited()) f = std::max(f, clock.elapsed() / clock.time_limit());
  return std::min(f, 1.0);
}

/// The acceptance of one iteration: `next` becomes the best (and the current) solution when it
/// is better than the best, the current one when better than that, or when it leaves as many
/// requests out and passes the annealing test at temperature `t` (m). Returns the operator's
/// score: kScoreBest, kScoreBetter, kScoreAccepted or 0.
inline double accept(Solution&& next, double t, cvrp::Rng& rng, Solution* current,
                     Solution* best) {
  if (better(next, *best)) {
    *best = next;
    *current = std::move(next);
    return kScoreBest;
  }
  if (better(next, *current)) {
    *current = std::move(next);
    return kScoreBetter;
  }
  if (next.unassigned.size() == current->unassigned.size() &&
      next.distance < current->distance - t * std::log(1.0 - rng.unit())) {
    *current = std::move(next);
    return kScoreAccepted;
  }
  return 0.0;
}

}  // namespace relayfleet::pdp
