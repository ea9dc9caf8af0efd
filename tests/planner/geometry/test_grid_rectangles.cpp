// Blocked grid cells merged into rectangles (planner/geometry/grid_rectangles.cpp): the union of
// the rectangles is exactly the blocked cells, on random grids and on the shipped maps.

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/grid_rectangles.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/grid_map.hpp"

#ifndef RELAYFLEET_SOURCE_DIR
#error "RELAYFLEET_SOURCE_DIR must name the source tree (the test reads worlds/maps/)"
#endif

namespace relayfleet::geometry {
namespace {

// Every cell centre: blocked ones inside exactly one rectangle, free ones inside none; each
// polygon an axis-aligned counter-clockwise rectangle of whole cells.
void require_exact_union(const std::vector<std::uint8_t>& blocked, int width, int height,
                         double cell) {
  const std::vector<std::vector<Vec2>> rects = blocked_rectangles(blocked, width, height, cell);
  // Per cell, how many rectangles hold its centre (rectangles cover whole cells, so the cells a
  // rectangle holds follow from its corners).
  std::vector<int> cover(blocked.size(), 0);
  for (const std::vector<Vec2>& r : rects) {
    REQUIRE(r.size() == 4);
    REQUIRE(signed_area2(r) > 0.0);
    REQUIRE(r[0].y == r[1].y);
    REQUIRE(r[1].x == r[2].x);
    REQUIRE(r[2].y == r[3].y);
    REQUIRE(r[3].x == r[0].x);
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        const Vec2 centre{(col + 0.5) * cell, (height - row - 0.5) * cell};
        if (centre.x > r[0].x && centre.x < r[2].x && centre.y > r[0].y && centre.y < r[2].y) {
          ++cover[static_cast<std::size_t>(row) * width + col];
        }
      }
    }
  }
  for (std::size_t i = 0; i < blocked.size(); ++i) {
    INFO("cell " << i / width << ", " << i % width);
    REQUIRE(cover[i] == (blocked[i] != 0 ? 1 : 0));
  }
}

// The same check for a large map, from the rectangles' cell ranges (linear in the cells).
void require_exact_cover(const io::GridMap& map) {
  std::vector<int> cover(map.blocked.size(), 0);
  for (const CellRectangle& r : merge_blocked_cells(map.blocked, map.width, map.height)) {
    REQUIRE(r.row < r.row_end);
    REQUIRE(r.column < r.column_end);
    for (int row = r.row; row < r.row_end; ++row) {
      for (int col = r.column; col < r.column_end; ++col) {
        ++cover[static_cast<std::size_t>(row) * map.width + col];
      }
    }
  }
  for (std::size_t i = 0; i < map.blocked.size(); ++i) {
    if (cover[i] != (map.blocked[i] != 0 ? 1 : 0)) {
      FAIL("cell " << i / map.width << ", " << i % map.width << " covered " << cover[i]);
    }
  }
}

}  // namespace

TEST_CASE("grid rectangles: runs merge downwards only when their columns match",
          "[geometry][map]") {
  // Rows from the top:  ##.#
  //                     ##.#
  //                     ###.
  const std::vector<std::uint8_t> blocked = {1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1, 0};
  const std::vector<CellRectangle> rects = merge_blocked_cells(blocked, 4, 3);
  REQUIRE(rects.size() == 3);
  CHECK((rects[0].row == 0 && rects[0].row_end == 2 && rects[0].column == 0 &&
         rects[0].column_end == 2));
  CHECK((rects[1].row == 0 && rects[1].row_end == 2 && rects[1].column == 3 &&
         rects[1].column_end == 4));
  CHECK((rects[2].row == 2 && rects[2].row_end == 3 && rects[2].column == 0 &&
         rects[2].column_end == 3));
  // Row 0 at the top: rows 0-1 span y in [1, 3] cells of 2 m, i.e. [2, 6] m.
  CHECK(cell_rectangle_polygon(rects[0], 3, 2.0) ==
        std::vector<Vec2>{{0, 2}, {4, 2}, {4, 6}, {0, 6}});
  CHECK(blocked_rectangles({0, 0, 0, 0}, 2, 2, 1.0).empty());
  CHECK(blocked_rectangles({1, 1, 1, 1}, 2, 2, 1.0) ==
        std::vector<std::vector<Vec2>>{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
}

TEST_CASE("grid rectangles: the union is exactly the blocked cells on random grids",
          "[geometry][map]") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int width = 1 + static_cast<int>(rng() % 13);
    const int height = 1 + static_cast<int>(rng() % 11);
    const double density = static_cast<double>(rng() % 100) / 100.0;
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(width) * height);
    for (auto& b : blocked) b = static_cast<double>(rng() % 1000) / 1000.0 < density ? 1 : 0;
    INFO("trial " << trial << ": " << width << " x " << height);
    require_exact_union(blocked, width, height, trial % 2 == 0 ? 1.0 : 0.75);
  }
}

TEST_CASE("grid rectangles: the shipped maps are covered exactly", "[geometry][map]") {
  const std::string dir = std::string(RELAYFLEET_SOURCE_DIR) + "/worlds/maps/";
  const io::GridMap warehouse = io::load_grid_map_file(dir + "warehouse-20-40-10-2-1.map");
  REQUIRE(warehouse.width == 321);
  REQUIRE(warehouse.height == 123);
  long long blocked = 0;
  for (std::uint8_t b : warehouse.blocked) blocked += b;
  CHECK(blocked == 16884);  // as the map's publication states (worlds/maps/README.md)
  require_exact_cover(warehouse);
  // 800 shelves of 10 x 2 cells and the outer wall's 4 pieces.
  CHECK(merge_blocked_cells(warehouse.blocked, warehouse.width, warehouse.height).size() == 804);

  const io::GridMap lorr = io::load_grid_map_file(dir + "lorr_warehouse_long_corridor_large.map");
  REQUIRE(lorr.width == 500);
  REQUIRE(lorr.height == 140);
  require_exact_cover(lorr);
}

}  // namespace relayfleet::geometry
