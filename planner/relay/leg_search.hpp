#pragma once
// Internal to the relay method (docs/relay.md, "The leg search"): adaptive large neighbourhood
// search over requests carried whole or in two legs through a hub. Each iteration takes some
// requests out (random, related, worst, a whole route, or those through one hub), puts them back
// whole or split by regret or greedy insertion, polishes the routes it touched and accepts by
// simulated annealing; every accepted solution keeps capacity by size, ranges, zones, ends, the
// deadline and the timing across robots (relay::timed_ok).

#include <cstdint>

#include "planner/core/search_clock.hpp"
#include "planner/pdp/solution.hpp"

namespace relayfleet::relay {

/// Default leg search iterations (docs/relay.md).
inline constexpr long long kDefaultLegIterations = 40000;

struct LegSearchParams {
  std::uint64_t seed = 1;
  long long iterations = kDefaultLegIterations;  // in all; 0 = until the clock stops it
  // Stops early after this many iterations without a new best (0 = never): the search has
  // then settled, and more of the budget rarely pays.
  long long patience = 0;
};

/// The best solution found from `start` (which must keep every rule): never worse than it, by
/// pdp::better. Reports the best distance on the clock as it goes; stops after the iterations,
/// the patience or when the clock expires (then noted on it). Deterministic for a seed when the
/// clock has no limit.
pdp::Solution leg_search(const pdp::Problem& problem, pdp::Solution start,
                         const LegSearchParams& params, SearchClock& clock);

}  // namespace relayfleet::relay
