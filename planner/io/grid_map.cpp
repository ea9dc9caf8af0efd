// MovingAI grid maps (planner/io/grid_map.hpp; the format is in docs/worlds.md, "Grid maps").

#include "planner/io/grid_map.hpp"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/text_lines.hpp"

namespace relayfleet::io {
namespace {

class MapParser {
 public:
  MapParser(const std::string& text, std::string file)
      : file_(std::move(file)), lines_(split_lines(text)) {}

  GridMap parse();

 private:
  [[noreturn]] void fail(int line, int column, const std::string& key,
                         const std::string& what) const {
    throw InputError(InputLocation{file_, line, column, key}, what);
  }
  void parse_header();
  int size_value(const std::vector<Token>& tokens, int line) const;
  void parse_rows(GridMap* map) const;

  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;  // the next line to read, 0-based
  int height_ = -1;
  int width_ = -1;
};

// `height H` or `width W`: a positive integer within the limits.
int MapParser::size_value(const std::vector<Token>& tokens, int line) const {
  const std::string key(tokens[0].text);
  if (tokens.size() != 2) {
    fail(line, tokens[0].column, key, "expected '" + key + " N' with one positive integer");
  }
  const std::optional<long long> n = to_integer(tokens[1].text);
  if (!n || *n < 1 || *n > kMaxMapSide) {
    fail(line, tokens[1].column, key,
         "expected an integer in [1, " + std::to_string(kMaxMapSide) + "] cells, found '" +
             std::string(tokens[1].text) + "'");
  }
  return static_cast<int>(*n);
}

// type octile, height H, width W (height and width in either order), then `map`.
void MapParser::parse_header() {
  bool type_seen = false;
  for (; next_ < lines_.size(); ++next_) {
    const int line = static_cast<int>(next_) + 1;
    const std::vector<Token> tokens = tokenize(lines_[next_]);
    if (tokens.empty()) continue;
    const std::string_view word = tokens[0].text;
    if (word == "type") {
      if (tokens.size() != 2 || tokens[1].text != "octile") {
        fail(line, tokens.size() > 1 ? tokens[1].column : tokens[0].column, "type",
             "expected 'type octile'");
      }
      if (type_seen) fail(line, 1, "type", "key appears twice");
      type_seen = true;
    } else if (word == "height" || word == "width") {
      int& value = word == "height" ? height_ : width_;
      if (value > 0) fail(line, 1, std::string(word), "key appears twice");
      value = size_value(tokens, line);
    } else if (word == "map") {
      if (tokens.size() != 1)
        fail(line, tokens[1].column, "map", "expected 'map' alone on its line");
      if (!type_seen) fail(line, 1, "type", "expected 'type octile' before 'map'");
      if (height_ < 0) fail(line, 1, "height", "expected 'height H' before 'map'");
      if (width_ < 0) fail(line, 1, "width", "expected 'width W' before 'map'");
      if (static_cast<long long>(height_) * width_ > kMaxMapCells) {
        fail(line, 1, "map",
             std::to_string(static_cast<long long>(height_) * width_) +
                 " cells, more than the limit of " + std::to_string(kMaxMapCells));
      }
      ++next_;
      return;
    } else {
      fail(line, tokens[0].column, std::string(word),
           "expected 'type octile', 'height H', 'width W' or 'map', found '" + std::string(word) +
               "'");
    }
  }
  fail(static_cast<int>(lines_.size()), 0, "map", "the file ends before the 'map' line");
}

// H rows of W cells each; blank lines after the last row are allowed, nothing else.
void MapParser::parse_rows(GridMap* map) const {
  map->blocked.assign(static_cast<std::size_t>(height_) * static_cast<std::size_t>(width_), 0);
  for (int r = 0; r < height_; ++r) {
    const std::size_t index = next_ + static_cast<std::size_t>(r);
    const int line = static_cast<int>(index) + 1;
    const std::string key = "map row " + std::to_string(r);
    if (index >= lines_.size()) {
      fail(line - 1, 0, key,
           "the file ends after " + std::to_string(r) + " of " + std::to_string(height_) + " rows");
    }
    const std::string_view row = lines_[index];
    for (int c = 0; c < width_ && c < static_cast<int>(row.size()); ++c) {
      const char ch = row[static_cast<std::size_t>(c)];
      if (ch == '@' || ch == 'T') {
        map->blocked[static_cast<std::size_t>(r) * width_ + c] = 1;
      } else if (ch != '.' && ch != 'E' && ch != 'S') {
        const bool printable = ch >= ' ' && ch <= '~';
        fail(line, c + 1, key,
             std::string("expected a cell '.', 'E' or 'S' (free) or '@' or 'T' (blocked), found ") +
                 (printable ? "'" + std::string(1, ch) + "'"
                            : "byte " + std::to_string(static_cast<unsigned char>(ch))));
      }
    }
    if (row.size() != static_cast<std::size_t>(width_)) {
      fail(line, static_cast<int>(std::min(row.size(), static_cast<std::size_t>(width_))) + 1, key,
           "expected " + std::to_string(width_) + " cells (the map's width), found " +
               std::to_string(row.size()));
    }
  }
  for (std::size_t i = next_ + static_cast<std::size_t>(height_); i < lines_.size(); ++i) {
    if (!trim(lines_[i]).empty()) {
      fail(static_cast<int>(i) + 1, 1, "map",
           "expected the end of the file after " + std::to_string(height_) + " rows");
    }
  }
}

GridMap MapParser::parse() {
  parse_header();
  GridMap map;
  map.file = file_;
  map.width = width_;
  map.height = height_;
  parse_rows(&map);
  return map;
}

}  // namespace

GridMap parse_grid_map(const std::string& text, const std::string& file) {
  return MapParser(text, file).parse();
}

GridMap load_grid_map_file(const std::string& path) {
  return parse_grid_map(read_text_file(path, kGridMapFileLimit), path);
}

}  // namespace relayfleet::io
