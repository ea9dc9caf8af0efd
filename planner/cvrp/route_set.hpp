#pragma once
// Internal to the CVRP solver: the solution the large-instance search (ruin_recreate.hpp) edits in
// place. Routes are vectors of customer ids with, per customer, its route, position and the load
// of its route up to and including it, so a move is evaluated in O(1) and applied in O(route
// length). Every edit is journaled (the first edit of a route in an iteration saves its old
// contents), so an iteration is either committed or reverted; the best solution is kept as a copy
// of the routes changed since it was last brought up to date, so saving a new best costs only
// what changed.

#include <vector>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::cvrp {

class RouteSet {
 public:
  /// `routes` must cover customers of `problem` at most once each (a customer in no route is
  /// unrouted); empty routes are allowed. The best solution starts as these routes.
  RouteSet(const CvrpProblem& problem, const std::vector<std::vector<int>>& routes);

  /// Distance (m); the depot's are cached, and all of them up to kMatrixCustomers customers.
  double d(int i, int j) const {
    if (i == j) return 0.0;
    if (i == 0) return depot_d_[j];
    if (j == 0) return depot_d_[i];
    if (!matrix_.empty()) return matrix_[static_cast<std::size_t>(i) * nodes_ + j];
    return problem_->distance(i, j);
  }
  /// Up to this many customers the distances are copied into a matrix ((n + 1)^2 doubles, 32 MB
  /// at the limit), which only makes them faster to read: the values are the problem's.
  static constexpr int kMatrixCustomers = 2000;
  /// Cached lengths of the edges into and out of routed customer c.
  double d_prev(int c) const { return in_d_[c]; }
  double d_next(int c) const {
    const int n = next(c);
    return n == 0 ? depot_d_[c] : in_d_[n];
  }
  int demand(int c) const { return problem_->demand[c]; }
  int capacity() const { return problem_->capacity; }

  int route_of(int c) const { return route_of_[c]; }  // -1 when unrouted
  int pos_of(int c) const { return pos_of_[c]; }
  const std::vector<int>& route(int r) const { return routes_[r]; }
  int route_count() const { return static_cast<int>(routes_.size()); }
  long long load(int r) const { return load_[r]; }
  /// Load of c's route from its start up to and including c.
  long long load_through(int c) const { return cum_[c]; }
  /// Neighbours in c's route, 0 (the depot) at either end.
  int prev(int c) const {
    const int p = pos_of_[c];
    return p == 0 ? 0 : routes_[route_of_[c]][p - 1];
  }
  int next(int c) const {
    const std::vector<int>& r = routes_[route_of_[c]];
    const int p = pos_of_[c];
    return p + 1 == static_cast<int>(r.size()) ? 0 : r[p + 1];
  }
  double cost() const { return cost_; }  // total length of the current routes (m)

  /// Replaces the contents of route r (journaled). Customers that left it and are in no other
  /// route become unrouted.
  void set_route(int r, std::vector<int> customers);
  /// An empty route's id (a new one if none is free).
  int empty_route();

  /// Ends an iteration keeping its edits / undoing them.
  void commit();
  void revert();

  /// Copies the current routes into the best solution (only those changed since the last call).
  void save_best();
  double best_cost() const { return best_cost_; }
  /// The best solution's non-empty routes.
  std::vector<std::vector<int>> best_routes() const;

 private:
  struct Saved {
    int route;
    std::vector<int> customers;
    double cost;
  };
  // Indexes route r's customers (route, position, loads, edge lengths); returns its length.
  double index_route(int r);

  const CvrpProblem* problem_;
  std::vector<std::vector<int>> routes_;
  std::vector<double> route_cost_;
  std::vector<long long> load_;
  std::vector<int> route_of_, pos_of_;
  std::vector<long long> cum_;
  std::vector<double> depot_d_;  // per node: distance to the depot
  std::vector<double> matrix_;   // (n + 1)^2 row-major distances, or empty
  int nodes_ = 0;                // n + 1
  std::vector<double> in_d_;     // per customer: length of the edge into it
  std::vector<int> free_;        // candidates for empty_route (checked when taken)
  double cost_ = 0.0;
  double iteration_cost_ = 0.0;  // cost_ when the current iteration began
  // The journal of the current iteration.
  std::vector<Saved> journal_;
  std::vector<int> journal_mark_;  // per route: iteration stamp of its journal entry
  int stamp_ = 1;
  // The best solution and the routes changed since it was saved.
  std::vector<std::vector<int>> best_;
  std::vector<int> dirty_;
  std::vector<char> is_dirty_;
  double best_cost_ = 0.0;
};

}  // namespace relayfleet::cvrp
