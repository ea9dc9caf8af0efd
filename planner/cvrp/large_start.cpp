#include "planner/cvrp/large_start.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::cvrp {
namespace {

// Customers bucketed into square cells of a grid over their bounding box, about two a cell.
struct Grid {
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  int cols = 1, rows = 1;
  std::vector<int> start;    // per cell, offset into `members` (size cols * rows + 1)
  std::vector<int> members;  // customer ids, by cell

  int col_of(double x) const { return std::clamp(static_cast<int>((x - x0) / cell), 0, cols - 1); }
  int row_of(double y) const { return std::clamp(static_cast<int>((y - y0) / cell), 0, rows - 1); }
};

Grid build_grid(const CvrpProblem& problem) {
  const int n = problem.num_customers;
  Grid grid;
  double x1 = problem.coordinates[1].x, y1 = problem.coordinates[1].y;
  grid.x0 = x1;
  grid.y0 = y1;
  for (int c = 1; c <= n; ++c) {
    const Vec2 p = problem.coordinates[c];
    grid.x0 = std::min(grid.x0, p.x);
    grid.y0 = std::min(grid.y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double width = std::max(x1 - grid.x0, 1e-9), height = std::max(y1 - grid.y0, 1e-9);
  grid.cell = std::max(std::sqrt(width * height * 2.0 / n), 1e-9);
  grid.cols = std::clamp(static_cast<int>(width / grid.cell) + 1, 1, 4096);
  grid.rows = std::clamp(static_cast<int>(height / grid.cell) + 1, 1, 4096);
  grid.cell = std::max(width / grid.cols, height / grid.rows) * (1.0 + 1e-9);
  const int cells = grid.cols * grid.rows;
  std::vector<int> cell_of(n + 1);
  grid.start.assign(cells + 1, 0);
  for (int c = 1; c <= n; ++c) {
    const Vec2 p = problem.coordinates[c];
    cell_of[c] = grid.row_of(p.y) * grid.cols + grid.col_of(p.x);
    ++grid.start[cell_of[c] + 1];
  }
  for (int k = 0; k < cells; ++k) grid.start[k + 1] += grid.start[k];
  grid.members.resize(n);
  std::vector<int> fill(grid.start.begin(), grid.start.end() - 1);
  for (int c = 1; c <= n; ++c) grid.members[fill[cell_of[c]]++] = c;
  return grid;
}

}  // namespace

std::vector<std::vector<int>> nearest_customers(const CvrpProblem& problem, int k) {
  const int n = problem.num_customers;
  std::vector<std::vector<int>> neighbours(n + 1);
  k = std::min(k, n - 1);
  if (k <= 0) return neighbours;
  const Grid grid = build_grid(problem);
  // Rings of cells around c's cell until k candidates are found and no cell further out can
  // hold a nearer one; then a few more by the problem's own distance, which may differ.
  std::vector<std::pair<double, int>> found;
  for (int c = 1; c <= n; ++c) {
    const Vec2 p = problem.coordinates[c];
    const int cc = grid.col_of(p.x), cr = grid.row_of(p.y);
    found.clear();
    for (int ring = 0;; ++ring) {
      for (int row = cr - ring; row <= cr + ring; ++row) {
        if (row < 0 || row >= grid.rows) continue;
        const bool edge_row = row == cr - ring || row == cr + ring;
        for (int col = cc - ring; col <= cc + ring; col += edge_row ? 1 : 2 * ring) {
          if (col >= 0 && col < grid.cols) {
            const int cell = row * grid.cols + col;
            for (int m = grid.start[cell]; m < grid.start[cell + 1]; ++m) {
              const int o = grid.members[m];
              if (o != c) found.emplace_back(distance(p, problem.coordinates[o]), o);
            }
          }
          if (ring == 0) break;
        }
      }
      const bool whole_grid = ring >= std::max(grid.cols, grid.rows);
      if (static_cast<int>(found.size()) >= k || whole_grid) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        if (whole_grid || found[k - 1].first <= ring * grid.cell) break;
      }
    }
    for (auto& [distance, o] : found) distance = problem.distance(c, o);
    const int keep = std::min<int>(k, static_cast<int>(found.size()));
    std::partial_sort(found.begin(), found.begin() + keep, found.end());
    for (int i = 0; i < keep; ++i) neighbours[c].push_back(found[i].second);
  }
  return neighbours;
}

std::vector<std::vector<int>> savings_routes(const CvrpProblem& problem,
                                             const std::vector<std::vector<int>>& neighbours) {
  const int n = problem.num_customers;
  std::vector<std::tuple<double, int, int>> savings;
  for (int i = 1; i <= n; ++i) {
    for (int j : neighbours[i]) {
      if (i < j) {
        savings.emplace_back(
            problem.distance(0, i) + problem.distance(0, j) - problem.distance(i, j), i, j);
      }
    }
  }
  std::sort(savings.begin(), savings.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::make_pair(std::get<1>(a), std::get<2>(a)) <
           std::make_pair(std::get<1>(b), std::get<2>(b));
  });
  std::vector<std::vector<int>> routes(n + 1);
  std::vector<long long> load(n + 1, 0);
  std::vector<int> route_of(n + 1);
  for (int c = 1; c <= n; ++c) {
    routes[c] = {c};
    load[c] = problem.demand[c];
    route_of[c] = c;
  }
  for (const auto& [saving, i, j] : savings) {
    if (saving <= 0.0) break;
    int a = route_of[i], b = route_of[j];
    if (a == b || load[a] + load[b] > problem.capacity) continue;
    const bool i_end = routes[a].front() == i || routes[a].back() == i;
    const bool j_end = routes[b].front() == j || routes[b].back() == j;
    if (!i_end || !j_end) continue;
    // Append the smaller route to the larger, with i and j meeting.
    int x = i, y = j;
    if (routes[a].size() < routes[b].size()) {
      std::swap(a, b);
      std::swap(x, y);
    }
    if (routes[a].back() != x) std::reverse(routes[a].begin(), routes[a].end());
    if (routes[b].front() != y) std::reverse(routes[b].begin(), routes[b].end());
    for (int c : routes[b]) route_of[c] = a;
    routes[a].insert(routes[a].end(), routes[b].begin(), routes[b].end());
    load[a] += load[b];
    routes[b].clear();
  }
  std::vector<std::vector<int>> result;
  for (std::vector<int>& route : routes) {
    if (!route.empty()) result.push_back(std::move(route));
  }
  return result;
}

}  // namespace relayfleet::cvrp
