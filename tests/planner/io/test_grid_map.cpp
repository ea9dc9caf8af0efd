// MovingAI grid maps (planner/io/grid_map.cpp): what reads, and every error at its line and
// column.

#include <catch2/catch.hpp>
#include <string>

#include "planner/core/error.hpp"
#include "planner/io/grid_map.hpp"

namespace relayfleet::io {
namespace {

const std::string kHeader = "type octile\nheight 2\nwidth 3\nmap\n";

// Parses `text` as m.map, expects an InputError at line:column naming `key`, with `text`.
void require_map_error(const std::string& text, int line, int column, const std::string& key,
                       const std::string& words) {
  INFO(text);
  try {
    parse_grid_map(text, "m.map");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.where().file == "m.map");
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    CHECK(e.where().key == key);
    CHECK_THAT(e.what(), Catch::Contains(words));
  }
}

}  // namespace

TEST_CASE("grid map: cells read row by row, E and S free, @ and T blocked", "[io][map]") {
  const GridMap map = parse_grid_map(kHeader + ".@E\nTS.\n", "m.map");
  CHECK(map.width == 3);
  CHECK(map.height == 2);
  CHECK(map.file == "m.map");
  CHECK(map.blocked == std::vector<std::uint8_t>{0, 1, 0, 1, 0, 0});
  // Windows line ends, width before height, blank lines after the rows.
  const GridMap crlf =
      parse_grid_map("type octile\r\nwidth 3\r\nheight 2\r\nmap\r\n.@E\r\nTS.\r\n\r\n", "m.map");
  CHECK(crlf.blocked == map.blocked);
}

TEST_CASE("grid map: errors name the file, line, column and what was expected", "[io][map]") {
  SECTION("an unknown cell") {
    require_map_error(kHeader + "..x\n...\n", 5, 3, "map row 0", "found 'x'");
  }
  SECTION("a row too short") {
    require_map_error(kHeader + "...\n..\n", 6, 3, "map row 1",
                      "expected 3 cells (the map's width), found 2");
  }
  SECTION("a row too long") {
    require_map_error(kHeader + "....\n...\n", 5, 4, "map row 0", "found 4");
  }
  SECTION("rows missing") {
    require_map_error(kHeader + "...\n", 5, 0, "map row 1", "the file ends after 1 of 2 rows");
  }
  SECTION("text after the last row") {
    require_map_error(kHeader + "...\n...\n...\n", 7, 1, "map", "expected the end of the file");
  }
  SECTION("a size that is not a positive integer") {
    require_map_error("type octile\nheight 0\nwidth 3\nmap\n", 2, 8, "height",
                      "expected an integer in [1, 100000] cells, found '0'");
    require_map_error("type octile\nheight 2\nwidth three\nmap\n", 3, 7, "width", "'three'");
  }
  SECTION("an unknown header line") {
    require_map_error("type octile\ndepth 2\n", 2, 1, "depth", "expected 'type octile'");
  }
  SECTION("another map type") {
    require_map_error("type hex\nheight 2\nwidth 3\nmap\n", 1, 6, "type", "expected 'type octile'");
  }
  SECTION("no width before the map") {
    require_map_error("type octile\nheight 2\nmap\n", 3, 1, "width", "before 'map'");
  }
  SECTION("no map line") {
    require_map_error("type octile\nheight 2\nwidth 3\n", 3, 0, "map", "ends before the 'map'");
  }
  SECTION("too many cells") {
    require_map_error("type octile\nheight 100000\nwidth 100000\nmap\n", 4, 1, "map",
                      "more than the limit");
  }
}

TEST_CASE("grid map: a file that cannot be read names it", "[io][map]") {
  try {
    load_grid_map_file("/nonexistent/m.map");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().file == "/nonexistent/m.map");
    CHECK_THAT(e.what(), Catch::Contains("cannot read file"));
  }
}

}  // namespace relayfleet::io
