#include "planner/pdp/ruin.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace relayfleet::pdp {
namespace {

// Randomness of the related and worst removals: the i-th ranked candidate is drawn as
// floor(u^p * size) (Ropke & Pisinger 2006, "determinism parameter" p).
constexpr double kRelatedPower = 6.0;
constexpr double kWorstPower = 3.0;

int ranked_draw(int size, double power, Rng& rng) {
  const int i = static_cast<int>(std::pow(rng.unit(), power) * size);
  return std::min(i, size - 1);
}

std::vector<int> served(const Solution& s) {
  std::vector<int> out;
  for (int r = 0; r < static_cast<int>(s.route_of.size()); ++r) {
    if (s.route_of[r] >= 0) out.push_back(r);
  }
  return out;
}

std::vector<int> ruin_random(const Problem& p, int count, Rng& rng, Solution* s) {
  std::vector<int> pool = served(*s);
  std::vector<int> out;
  while (static_cast<int>(out.size()) < count && !pool.empty()) {
    const int i = rng.below(static_cast<int>(pool.size()));
    out.push_back(pool[i]);
    pool[i] = pool.back();
    pool.pop_back();
  }
  for (int r : out) remove(p, r, s);
  return out;
}

// Shaw removal over the neighbour lists: starting from a random served request, each step takes
// a request near one already taken, nearer ones more likely.
std::vector<int> ruin_related(const Problem& p, int count, Rng& rng, Solution* s) {
  const std::vector<int> pool = served(*s);
  if (pool.empty()) return {};
  std::vector<int> out = {pool[rng.below(static_cast<int>(pool.size()))]};
  std::vector<char> taken(p.requests.size(), 0);
  taken[out[0]] = 1;
  std::vector<int> near;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 4 * count; ++tries) {
    const int from = out[rng.below(static_cast<int>(out.size()))];
    near.clear();
    for (int n : p.neighbours[from]) {
      if (!taken[n] && s->route_of[n] >= 0) near.push_back(n);
    }
    if (near.empty()) continue;
    const int pick = near[ranked_draw(static_cast<int>(near.size()), kRelatedPower, rng)];
    taken[pick] = 1;
    out.push_back(pick);
  }
  for (int r : out) remove(p, r, s);
  return out;
}

// Worst removal: the requests whose removal saves most, drawn with a bias to the top.
std::vector<int> ruin_worst(const Problem& p, int count, Rng& rng, Solution* s) {
  std::vector<std::pair<double, int>> ranked;
  for (const Route& route : s->routes) {
    for (const auto& [r, saving] : removal_savings(p, route)) ranked.emplace_back(-saving, r);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<int> out;
  while (static_cast<int>(out.size()) < count && !ranked.empty()) {
    const int i = ranked_draw(static_cast<int>(ranked.size()), kWorstPower, rng);
    out.push_back(ranked[i].second);
    ranked.erase(ranked.begin() + i);
  }
  for (int r : out) remove(p, r, s);
  return out;
}

// Route removal: every request of a random non-empty route (at most `count` of them beyond the
// first when the route is long, taken in route order).
std::vector<int> ruin_route(const Problem& p, int count, Rng& rng, Solution* s) {
  std::vector<int> used;
  for (const Route& route : s->routes) {
    if (!route.stops.empty()) used.push_back(route.robot);
  }
  if (used.empty()) return {};
  const Route& route = s->routes[used[rng.below(static_cast<int>(used.size()))]];
  std::vector<int> out;
  for (const Stop& stop : route.stops) {
    if (stop.pickup && static_cast<int>(out.size()) < std::max(count, 1))
      out.push_back(stop.request);
  }
  for (int r : out) remove(p, r, s);
  return out;
}

}  // namespace

std::vector<int> apply_ruin(Ruin ruin, const Problem& p, int count, Rng& rng, Solution* s) {
  switch (ruin) {
    case Ruin::kRandom:
      return ruin_random(p, count, rng, s);
    case Ruin::kRelated:
      return ruin_related(p, count, rng, s);
    case Ruin::kWorst:
      return ruin_worst(p, count, rng, s);
    case Ruin::kRoute:
      return ruin_route(p, count, rng, s);
  }
  return {};
}

}  // namespace relayfleet::pdp
