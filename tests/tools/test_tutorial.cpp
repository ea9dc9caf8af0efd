// docs/tutorial.md shows the files of docs/tutorial/ in its ```yaml blocks; the commands of the
// page run them (test_doc_commands.cpp). This keeps what the page shows true to what runs: every
// block is one of the files with, at most, lines left out (comments, the description).

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/doc_commands.hpp"
#include "tests/support/scenarios.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string trimmed = relayfleet::testing::trim(line);
    if (!trimmed.empty()) out.push_back(trimmed);
  }
  return out;
}

// True when every line of `block` is a line of `file`, in the same order.
bool is_part_of(const std::vector<std::string>& block, const std::vector<std::string>& file) {
  std::size_t at = 0;
  for (const std::string& line : block) {
    while (at < file.size() && file[at] != line) ++at;
    if (at == file.size()) return false;
    ++at;
  }
  return true;
}

}  // namespace

TEST_CASE("the tutorial shows its files as they are", "[docs]") {
  const fs::path root(RELAYFLEET_SOURCE_DIR);
  const auto blocks = relayfleet::testing::fenced_blocks(
      relayfleet::testing::read_file((root / "docs/tutorial.md").string()), "yaml");
  REQUIRE(blocks.size() >= 3);  // the world, its limits, the study
  std::vector<std::vector<std::string>> files;
  for (const auto& e : fs::directory_iterator(root / "docs/tutorial"))
    if (e.path().extension() == ".yaml")
      files.push_back(lines_of(relayfleet::testing::read_file(e.path().string())));
  REQUIRE(files.size() >= 3);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    INFO("yaml block " << b + 1 << " of docs/tutorial.md, starting '" << blocks[b].front() << "'");
    bool found = false;
    for (const auto& lines : files) found = found || is_part_of(blocks[b], lines);
    CHECK(found);
  }
}

TEST_CASE("the tutorial's block check notices a changed line", "[docs]") {
  const std::vector<std::string> file = {"name: x", "# note", "capacity: 2", "speed: 1.0"};
  CHECK(is_part_of({"name: x", "capacity: 2"}, file));
  CHECK(is_part_of({"capacity: 2", "speed: 1.0"}, file));
  CHECK_FALSE(is_part_of({"capacity: 3"}, file));
  CHECK_FALSE(is_part_of({"speed: 1.0", "capacity: 2"}, file));  // out of order
}
