// Tests for the resource limits of planner/io/input_limits.hpp: what is refused and, as much,
// that inputs of real studies near the limits still load.

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "planner/core/error.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/world/world.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet::io;
using relayfleet::InputError;
using relayfleet::testing::input_error_of;

namespace {

std::string yaml_failure(const std::string& text) {
  try {
    parse_yaml(text, "in.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `levels` nested block mappings: "a:\n  a:\n    a: 1".
std::string block_mappings(int levels) {
  std::string s;
  for (int i = 0; i < levels; ++i) {
    s += std::string(static_cast<std::size_t>(2 * i), ' ') + "a:" + (i + 1 == levels ? " 1" : "") +
         "\n";
  }
  return s;
}

int depth_of(const DocNode& node) {
  int d = 0;
  for (const DocNode& item : node.items) d = std::max(d, depth_of(item));
  for (const auto& member : node.members) d = std::max(d, depth_of(member.second));
  return node.kind == DocKind::kArray || node.kind == DocKind::kObject ? d + 1 : d;
}

}  // namespace

TEST_CASE("yaml nesting: the limit holds for block, flow and compact styles", "[io][limits]") {
  // Block mappings: the scan counts one level per indentation, as yaml-cpp nests them.
  CHECK(yaml_failure(block_mappings(kMaxNestingDepth)).empty());
  CHECK_THAT(yaml_failure(block_mappings(kMaxNestingDepth + 1)),
             Catch::Contains("nesting deeper than 64 levels"));
  // Flow lists: exactly the bracket count.
  const auto flow = [](int n) { return "k: " + std::string(n - 1, '[') + std::string(n - 1, ']'); };
  CHECK(yaml_failure(flow(kMaxNestingDepth)).empty());
  CHECK_THAT(yaml_failure(flow(kMaxNestingDepth + 1)), Catch::StartsWith("in.yaml:1:"));
  // Compact sequences "- - - x".
  std::string dashes;
  for (int i = 0; i < 40; ++i) dashes += "- ";
  const Document doc = parse_yaml(dashes + "x\n", "in.yaml");
  CHECK(depth_of(doc.root) == 40);
  for (int i = 0; i < 40; ++i) dashes += "- ";
  CHECK_THAT(yaml_failure(dashes + "x\n"), Catch::Contains("nesting deeper"));
}

TEST_CASE("yaml nesting scan: quoted, block and commented brackets are not nesting",
          "[io][limits]") {
  const std::string brackets(200, '[');
  // None of these nest: the brackets are text.
  for (const std::string& text :
       {"a: \"" + brackets + "\"\n", "a: '" + brackets + "'\n", "a: x" + brackets + "\n",
        "a: 1  # " + brackets + "\n", "a: |\n  " + brackets + "\n      " + brackets + "\nb: 2\n",
        "a: >-\n" +
            [] {
              std::string s;
              for (int i = 0; i < 100; ++i)
                s += std::string(static_cast<std::size_t>(i + 2), ' ') + "x\n";
              return s;
            }() +
            "b: 2\n",
        "a: 'it''s " + brackets + "'\n", "- \"q \\\" " + brackets + "\"\n"}) {
    INFO(text.substr(0, 60));
    CHECK(yaml_failure(text).empty());
  }
  // Every world and configuration in the repository passes the scan.
  for (const auto& dir : {"worlds", "configs"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(RELAYFLEET_SOURCE_DIR) + "/" + dir)) {
      INFO(entry.path());
      CHECK_NOTHROW(
          parse_yaml(relayfleet::testing::read_file(entry.path().string()), entry.path().string()));
    }
  }
}

TEST_CASE("yaml nesting: what the scan misreads is still refused, by yaml-cpp's guard",
          "[io][limits]") {
  // A plain scalar continued on a line that starts with a quote: the scan takes the quote as
  // opening a quoted scalar and skips the rest, yaml-cpp reads on and stops at 500 levels.
  const std::string text =
      "a: plain\n  'continued\nb: " + std::string(600, '[') + std::string(600, ']');
  CHECK_THAT(yaml_failure(text), Catch::Contains("nesting deeper than"));
}

TEST_CASE("yaml aliases: ordinary use passes, exponential expansion is refused", "[io][limits]") {
  const Document doc =
      parse_yaml("base: &b {speed: 1.5, capacity: 3}\nx: *b\ny: {<<: *b, speed: 2}\n", "in.yaml");
  REQUIRE(doc.root.find("y") != nullptr);
  CHECK(doc.root.find("y")->find("capacity") != nullptr);
  // Ten aliases of ten aliases, five levels deep: 10^5 copies of the first list.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 5; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) bomb += ", " + prev;
    bomb += "]\n";
  }
  CHECK_THAT(yaml_failure(bomb), Catch::Contains("aliases copy more than 100000 nodes"));
}

TEST_CASE("json strings and file sizes are limited", "[io][limits]") {
  const std::string ok = "\"" + std::string(kMaxStringBytes, 'x') + "\"";
  CHECK_NOTHROW(parse_json(ok, "in.json"));
  const InputError e = input_error_of(
      [&] { parse_json("[\"" + std::string(kMaxStringBytes + 1, 'x') + "\"]", "in.json"); });
  CHECK(e.where().line == 1);
  CHECK(e.where().column == 2);
  CHECK_THAT(e.detail(), Catch::Contains("string longer than 1048576 bytes"));

  const std::string path = relayfleet::testing::temp_path("limit.json");
  std::ofstream(path) << "[1, 2, 3]";
  CHECK_NOTHROW(read_text_file(path, FileLimit{"a test file", 9}));
  const InputError big = input_error_of([&] { read_text_file(path, FileLimit{"a test file", 8}); });
  CHECK(big.where().file == path);
  CHECK(big.detail() == "file is 9 bytes (0 MiB); a test file is limited to 8 bytes (0 MiB)");
}

TEST_CASE("a world of 20,000 goals and 1,000 robots loads and round-trips as a scenario",
          "[io][limits]") {
  const Document doc = parse_yaml(
      "name: big\n"
      "workspace: {rectangle: {width: 5000, height: 5000}}\n"
      "depot: {position: [2500, 2500]}\n"
      "robots: {count: 1000}\n"
      "goals: {count: 20000}\n"
      "capacity: 3\nspeed: 1.5\nservice_time: 2\n",
      "big.yaml");
  const relayfleet::Scenario s = relayfleet::world::sample_scenario(load_world(doc), 7);
  REQUIRE(s.goals.size() == 20000);
  REQUIRE(s.robots.size() == 1000);
  const relayfleet::Scenario back = scenario_from_doc(parse_json(scenario_to_json(s), "big.json"));
  CHECK(back.goals.size() == 20000);
  CHECK(back.robots.size() == 1000);
  CHECK(scenario_to_json(back) == scenario_to_json(s));
}

TEST_CASE("coordinates and extents are bounded", "[io][limits]") {
  const auto scenario = [](const std::string& workspace, const std::string& goal) {
    return "{\"format\": \"relayfleet-scenario\", \"version\": 1, \"workspace\": " + workspace +
           ", \"depot\": [0, 0], \"capacity\": 1, \"speed\": 1, \"service_time\": 0, "
           "\"robots\": [[0, 0]], \"goals\": [" +
           goal + "]}";
  };
  const std::string square = "[[-4e6, -4e6], [4e6, -4e6], [4e6, 4e6], [-4e6, 4e6]]";
  CHECK_NOTHROW(scenario_from_doc(parse_json(scenario(square, "[3e6, -3e6]"), "s.json")));
  const InputError far = input_error_of(
      [&] { scenario_from_doc(parse_json(scenario(square, "[1e12, 0]"), "s.json")); });
  CHECK(far.where().key == "goals[0][0]");
  CHECK_THAT(far.detail(), Catch::Contains("within +-1e7 m"));
  const std::string wide = "[[-6e6, -1], [6e6, -1], [6e6, 1], [-6e6, 1]]";
  const InputError extent =
      input_error_of([&] { scenario_from_doc(parse_json(scenario(wide, ""), "s.json")); });
  CHECK(extent.where().key == "workspace");
  CHECK_THAT(extent.detail(), Catch::Contains("1.2e+07 m across"));
}
