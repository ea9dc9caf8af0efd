#include "planner/cvrp/route_set.hpp"

#include <utility>

namespace relayfleet::cvrp {

RouteSet::RouteSet(const CvrpProblem& problem, const std::vector<std::vector<int>>& routes)
    : problem_(&problem),
      routes_(routes),
      route_cost_(routes.size(), 0.0),
      load_(routes.size(), 0),
      route_of_(problem.num_customers + 1, -1),
      pos_of_(problem.num_customers + 1, -1),
      cum_(problem.num_customers + 1, 0),
      depot_d_(problem.num_customers + 1, 0.0),
      in_d_(problem.num_customers + 1, 0.0),
      journal_mark_(routes.size(), 0),
      best_(routes),
      is_dirty_(routes.size(), 0) {
  for (int c = 1; c <= problem.num_customers; ++c) depot_d_[c] = problem.distance(0, c);
  nodes_ = problem.num_customers + 1;
  if (problem.num_customers <= kMatrixCustomers) {
    matrix_.resize(static_cast<std::size_t>(nodes_) * nodes_);
    for (int i = 0; i < nodes_; ++i) {
      for (int j = 0; j < nodes_; ++j) {
        matrix_[static_cast<std::size_t>(i) * nodes_ + j] = i == j ? 0.0 : problem.distance(i, j);
      }
    }
  }
  for (int r = 0; r < route_count(); ++r) {
    route_cost_[r] = index_route(r);
    cost_ += route_cost_[r];
    if (routes_[r].empty()) free_.push_back(r);
  }
  iteration_cost_ = cost_;
  best_cost_ = cost_;
}

double RouteSet::index_route(int r) {
  long long load = 0;
  double length = 0.0;
  int prev = 0;
  const std::vector<int>& route = routes_[r];
  for (std::size_t k = 0; k < route.size(); ++k) {
    const int c = route[k];
    load += problem_->demand[c];
    route_of_[c] = r;
    pos_of_[c] = static_cast<int>(k);
    cum_[c] = load;
    in_d_[c] = d(prev, c);
    length += in_d_[c];
    prev = c;
  }
  load_[r] = load;
  return route.empty() ? 0.0 : length + depot_d_[prev];
}

void RouteSet::set_route(int r, std::vector<int> customers) {
  if (journal_mark_[r] != stamp_) {
    journal_mark_[r] = stamp_;
    journal_.push_back({r, routes_[r], route_cost_[r]});
  }
  // Customers leaving r become unrouted unless another route already holds them.
  for (int c : routes_[r]) {
    if (route_of_[c] == r) route_of_[c] = -1;
  }
  routes_[r] = std::move(customers);
  const double length = index_route(r);
  cost_ += length - route_cost_[r];
  route_cost_[r] = length;
  if (routes_[r].empty()) free_.push_back(r);
}

int RouteSet::empty_route() {
  while (!free_.empty()) {
    const int r = free_.back();
    free_.pop_back();
    if (routes_[r].empty()) return r;
  }
  routes_.emplace_back();
  route_cost_.push_back(0.0);
  load_.push_back(0);
  journal_mark_.push_back(0);
  best_.emplace_back();
  is_dirty_.push_back(0);
  return route_count() - 1;
}

void RouteSet::commit() {
  for (const Saved& saved : journal_) {
    if (!is_dirty_[saved.route]) {
      is_dirty_[saved.route] = 1;
      dirty_.push_back(saved.route);
    }
  }
  journal_.clear();
  ++stamp_;
  iteration_cost_ = cost_;
}

void RouteSet::revert() {
  // Unroute every customer of the edited routes first, then restore: a customer moved between
  // two edited routes ends in its old one whatever the order.
  for (const Saved& saved : journal_) {
    for (int c : routes_[saved.route]) route_of_[c] = -1;
  }
  for (Saved& saved : journal_) {
    routes_[saved.route] = std::move(saved.customers);
    route_cost_[saved.route] = saved.cost;
    index_route(saved.route);
    if (routes_[saved.route].empty()) free_.push_back(saved.route);
  }
  journal_.clear();
  ++stamp_;
  cost_ = iteration_cost_;
}

void RouteSet::save_best() {
  for (int r : dirty_) {
    best_[r] = routes_[r];
    is_dirty_[r] = 0;
  }
  dirty_.clear();
  best_cost_ = cost_;
}

std::vector<std::vector<int>> RouteSet::best_routes() const {
  std::vector<std::vector<int>> routes;
  for (const std::vector<int>& route : best_) {
    if (!route.empty()) routes.push_back(route);
  }
  return routes;
}

}  // namespace relayfleet::cvrp
