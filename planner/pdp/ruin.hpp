#pragma once
// Internal to the pdp method (docs/pdp.md, "Ruin"): the removal operators of the ruin and
// recreate search (Ropke & Pisinger 2006): random, related (Shaw), worst and route removal. Each
// takes up to `count` served requests out of the solution and returns them; they are then listed
// as left out, for the recreate step to insert again.

#include <vector>

#include "planner/pdp/solution.hpp"

namespace relayfleet::pdp {

enum class Ruin { kRandom, kRelated, kWorst, kRoute };
inline constexpr int kRuins = 4;

/// Applies one removal operator; returns the requests it took out.
std::vector<int> apply_ruin(Ruin ruin, const Problem& problem, int count, Rng& rng,
                            Solution* solution);

}  // namespace relayfleet::pdp
