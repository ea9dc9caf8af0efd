#pragma once
// Internal to the pdp method (docs/pdp.md, "Search"): construction by cheapest insertion, then
// adaptive ruin and recreate with local search under simulated annealing.

#include <cstdint>

#include "planner/core/search_clock.hpp"
#include "planner/pdp/solution.hpp"

namespace relayfleet::pdp {

struct SearchParams {
  std::uint64_t seed = 1;    // of the one random source of the search
  long long iterations = 0;  // ruin and recreate iterations; 0 = until the clock stops it
};

/// The best solution found: every request served that the search could place, within every
/// limit. Stops after `iterations` or when the clock expires (then noted on the clock), and
/// reports the best distance on the clock as it goes. Deterministic for a seed when the clock
/// has no limit.
Solution search(const Problem& problem, const SearchParams& params, SearchClock& clock);

}  // namespace relayfleet::pdp
