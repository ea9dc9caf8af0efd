#pragma once
// Linear assignment problem: the Hungarian baselines and the CVRP method's last trips
// (docs/design.md §4), the GMM-Lloyd robot matching (§3.3).

#include <vector>

namespace relayfleet::assign {

/// A dense cost matrix, row-major: cost[r * cols + c].
struct CostMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> cost;
  double at(int r, int c) const { return cost[static_cast<std::size_t>(r) * cols + c]; }
};

/// Minimum-cost assignment of min(rows, cols) pairs, each row and column used at most once.
/// Returns row_to_col (size rows, -1 for an unassigned row). Exact, O(n^2 m) with
/// n = min(rows, cols), m = max(rows, cols) (shortest augmenting paths with potentials).
/// Ties are broken deterministically: the same matrix gives the same assignment.
/// Precondition: every cost is finite.
std::vector<int> solve_assignment(const CostMatrix& matrix);

/// Total cost of an assignment returned by solve_assignment.
double assignment_cost(const CostMatrix& matrix, const std::vector<int>& row_to_col);

}  // namespace relayfleet::assign
