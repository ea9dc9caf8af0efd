#pragma once
// Internal to the CVRP solver: the local search of the large-instance search, restricted to a set
// of active customers (those an iteration touched). For an active customer u and each of its
// first granular neighbours v, the first improving move of: relocating the chain of 1-3
// customers starting at u next to v (either side, either orientation), swapping u and v, 2-opt
// within a route and both kinds of 2-opt* between routes, each creating the edge (u, v). Moves
// keep every route within capacity. A move's end points become active again.

#include <chrono>
#include <vector>

#include "planner/cvrp/route_set.hpp"

namespace relayfleet::cvrp {

class LocalMoves {
 public:
  /// `neighbours[c]`: c's candidates, nearest first, and `distances[c]` the distances to them;
  /// the first `granular` are tried.
  LocalMoves(const std::vector<std::vector<int>>& neighbours,
             const std::vector<std::vector<double>>& distances, int granular);

  /// Marks c for the next run (routed customers only are searched).
  void activate(int c);
  /// Applies improving moves to `routes` until no active customer has one, or (checked every
  /// few hundred customers) `deadline` passes when `timed`. Returns the moves applied.
  long long run(RouteSet& routes, bool timed, std::chrono::steady_clock::time_point deadline);

 private:
  bool improve(RouteSet& s, int u);
  bool try_chain(RouteSet& s, int u, int v, double uv);
  bool try_swap(RouteSet& s, int u, int v);
  bool try_two_opt(RouteSet& s, int u, int v, double uv);
  bool try_two_opt_star(RouteSet& s, int u, int v, double uv);
  void touch(RouteSet& s, int c);

  const std::vector<std::vector<int>>* neighbours_;
  const std::vector<std::vector<double>>* distances_;
  int granular_;
  // The chains starting at the customer being improved: per length - 1, the last customer, the
  // one after it, the cost saved by taking the chain out and its load; `chains_` of them.
  int chains_ = 0;
  int chain_end_[3] = {}, chain_next_[3] = {};
  double chain_removal_[3] = {};
  long long chain_load_[3] = {};
  std::vector<int> queue_;
  std::size_t head_ = 0;
  std::vector<char> queued_;
};

}  // namespace relayfleet::cvrp
