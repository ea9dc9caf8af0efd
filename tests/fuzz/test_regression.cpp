// The regression corpus (docs/reliability.md): every file under tests/data/fuzz/<target>/ is an
// input a fuzzer once found; each is replayed through its target in the ordinary test suite.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "tests/fuzz/targets.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(RELAYFLEET_SOURCE_DIR) / "tests" / "data" / "fuzz";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("fuzz: every folder of the regression corpus names a target", "[fuzz]") {
  REQUIRE(fs::is_directory(kCorpus));
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    if (!e.is_directory()) continue;
    INFO(e.path().string());
    CHECK(relayfleet::fuzz::find_fuzz_target(e.path().filename().string()) != nullptr);
  }
}

TEST_CASE("fuzz: the regression inputs of every target are read or refused cleanly", "[fuzz]") {
  int replayed = 0;
  for (const auto& target : relayfleet::fuzz::fuzz_targets()) {
    for (const fs::path& file : files_in(kCorpus / target.name)) {
      INFO(file.string());
      CHECK_NOTHROW(target.run(read_bytes(file)));
      ++replayed;
    }
  }
  // Each target has at least its seed-independent regression files (tests/data/fuzz/README.md).
  CHECK(replayed >= static_cast<int>(relayfleet::fuzz::fuzz_targets().size()));
}

TEST_CASE("fuzz: the targets take empty and binary input", "[fuzz]") {
  const std::string binary("\0\xff\xfe{[\"\n", 7);
  for (const auto& target : relayfleet::fuzz::fuzz_targets()) {
    INFO(target.name);
    CHECK_NOTHROW(target.run(""));
    CHECK_NOTHROW(target.run(binary));
  }
}
