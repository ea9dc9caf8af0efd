// Blocked grid cells as rectangles (planner/geometry/grid_rectangles.hpp).

#include "planner/geometry/grid_rectangles.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <tuple>
#include <utility>

namespace relayfleet::geometry {
namespace {

// A rectangle still growing downwards: its columns and first row.
struct Open {
  int column = 0;
  int column_end = 0;
  int row = 0;
};

// The maximal runs of blocked cells of one row, left to right, as [begin, end) columns.
std::vector<std::pair<int, int>> row_runs(const std::vector<std::uint8_t>& blocked, int width,
                                          int row) {
  std::vector<std::pair<int, int>> runs;
  const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
  int c = 0;
  while (c < width) {
    if (blocked[base + c] == 0) {
      ++c;
      continue;
    }
    const int begin = c;
    while (c < width && blocked[base + c] != 0) ++c;
    runs.emplace_back(begin, c);
  }
  return runs;
}

}  // namespace

std::vector<CellRectangle> merge_blocked_cells(const std::vector<std::uint8_t>& blocked, int width,
                                               int height) {
  assert(width >= 0 && height >= 0);
  assert(blocked.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  std::vector<CellRectangle> done;
  std::vector<Open> open;  // sorted by column: runs of one row never overlap
  for (int r = 0; r <= height; ++r) {
    const std::vector<std::pair<int, int>> runs =
        r < height ? row_runs(blocked, width, r) : std::vector<std::pair<int, int>>{};
    std::vector<Open> next;
    next.reserve(runs.size());
    std::size_t i = 0;  // walks `open` alongside the runs, both sorted by column
    for (const auto& [begin, end] : runs) {
      while (i < open.size() && open[i].column < begin) {
        done.push_back({open[i].row, r, open[i].column, open[i].column_end});
        ++i;
      }
      if (i < open.size() && open[i].column == begin && open[i].column_end == end) {
        next.push_back(open[i]);  // the same columns as the row above: grow it
        ++i;
      } else {
        next.push_back({begin, end, r});
      }
    }
    for (; i < open.size(); ++i)
      done.push_back({open[i].row, r, open[i].column, open[i].column_end});
    open = std::move(next);
  }
  std::sort(done.begin(), done.end(), [](const CellRectangle& a, const CellRectangle& b) {
    return std::tie(a.row, a.column) < std::tie(b.row, b.column);
  });
  return done;
}

std::vector<Vec2> cell_rectangle_polygon(const CellRectangle& rect, int height, double cell) {
  const double x0 = rect.column * cell;
  const double x1 = rect.column_end * cell;
  const double y0 = (height - rect.row_end) * cell;  // the bottom edge of the last row
  const double y1 = (height - rect.row) * cell;      // the top edge of the first row
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<std::vector<Vec2>> blocked_rectangles(const std::vector<std::uint8_t>& blocked,
                                                  int width, int height, double cell) {
  std::vector<std::vector<Vec2>> polygons;
  for (const CellRectangle& rect : merge_blocked_cells(blocked, width, height)) {
    polygons.push_back(cell_rectangle_polygon(rect, height, cell));
  }
  return polygons;
}

}  // namespace relayfleet::geometry
