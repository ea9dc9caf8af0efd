#pragma once
// Grid maps in the MovingAI format (docs/worlds.md, "Grid maps"): the warehouse and city maps
// of the multi-agent path-finding benchmarks and of the League of Robot Runners.

#include <cstdint>
#include <string>
#include <vector>

namespace relayfleet::io {

/// A map of width x height square cells, row 0 first in the file (the map's top).
struct GridMap {
  int width = 0;                      // cells
  int height = 0;                     // cells
  std::vector<std::uint8_t> blocked;  // blocked[row * width + column]: 1 blocked, 0 free
  std::string file;                   // where it was read from, for messages
};

/// Parses MovingAI map text: `type octile`, `height H`, `width W` (either order), `map`, then H
/// lines of W characters. `.` is free, and so are `E` and `S` (the League of Robot Runners'
/// emitter and service cells); `@` and `T` are blocked. Throws InputError naming `file`,
/// the line and the column of anything else: an unknown header, a size that is not a positive
/// integer (at most kMaxMapSide a side, kMaxMapCells cells), a row of the wrong length, an
/// unknown character, missing rows or text after the last row.
GridMap parse_grid_map(const std::string& text, const std::string& file);

/// Reads the file at `path` (at most kGridMapFileLimit) and parses it.
GridMap load_grid_map_file(const std::string& path);

}  // namespace relayfleet::io
