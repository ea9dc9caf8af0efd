#pragma once
// Grid maps as obstacles (docs/worlds.md, "Grid maps"): the blocked cells of a map merged into
// axis-aligned rectangles, so that a warehouse of shelves becomes a few hundred polygons
// instead of tens of thousands of cells.

#include <cstdint>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::geometry {

/// A rectangle of whole cells: rows [row, row_end), columns [column, column_end).
struct CellRectangle {
  int row = 0;         // first row; row 0 is the map's top
  int row_end = 0;     // one past the last row
  int column = 0;      // first column
  int column_end = 0;  // one past the last column
};

/// The blocked cells of a width x height grid (`blocked[row * width + column]` non-zero, row 0 at
/// the top) as disjoint rectangles whose union is exactly the blocked cells: each row's maximal
/// runs, a run merged with the rectangle above it when their columns match. Ordered by first
/// row, then first column. Precondition: blocked.size() == width * height.
std::vector<CellRectangle> merge_blocked_cells(const std::vector<std::uint8_t>& blocked, int width,
                                               int height);

/// `rect` as a counter-clockwise polygon in metres: cells of side `cell` (m), the map's
/// lower-left corner at the origin, row r spanning y in [(height - r - 1) * cell,
/// (height - r) * cell].
std::vector<Vec2> cell_rectangle_polygon(const CellRectangle& rect, int height, double cell);

/// merge_blocked_cells as polygons (cell_rectangle_polygon), in the same order.
std::vector<std::vector<Vec2>> blocked_rectangles(const std::vector<std::uint8_t>& blocked,
                                                  int width, int height, double cell);

}  // namespace relayfleet::geometry
