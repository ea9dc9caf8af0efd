#include <algorithm>
#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

Scenario read_scenario(const std::string& text) {
  return io::scenario_from_doc(io::parse_json(text, "s.json"));
}

const char* kV3 = R"({
  "format": "relayfleet-scenario", "version": 3, "world": "hand", "seed": 3,
  "workspace": [[0, 0], [10, 0], [10, 10], [0, 10]],
  "depot": [5, 5],
  "capacity": [2, 4], "speed": [1.5, 2], "service_time": 2,
  "robots": [[0, 0], [10, 10]],
  "ends": [null, [10, 0]],
  "goals": [[1, 1], [9, 1]],
  "origins": [[5, 5], [2, 8]],
  "sizes": [1, 3],
  "transfer_points": [[5, 0], [5, 10]]
})";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

void fails_with(const std::string& text, const std::string& key, const std::string& part) {
  const std::string what = testing::input_error_of([&] { read_scenario(text); }).what();
  INFO(what);
  CHECK_THAT(what, Contains("s.json:"));
  CHECK_THAT(what, Contains("'" + key + "'"));
  CHECK_THAT(what, Contains(part));
}

}  // namespace

TEST_CASE("scenario files of the repository and sampled worlds are written as before version 3",
          "[io][json][general]") {
  // These files are laid out by hand; what they read to is written as it was before version 3
  // existed: the scenario hash `relayfleet plan FILE` recorded then.
  const std::vector<std::pair<const char*, std::uint64_t>> files = {
      {"/tests/fuzz/plan_sim_scenario.json", 7635172785574043625ULL},
      {"/tests/data/fuzz/scenario_json/seed-zoned-floors.json", 2819340608222179366ULL},
      {"/docs/figures/limits/scenario.json", 8152951797807302330ULL},
  };
  for (const auto& [file, hash] : files) {
    const std::string path = std::string(RELAYFLEET_SOURCE_DIR) + file;
    INFO(path);
    const std::string written = io::scenario_to_json(io::load_scenario_file(path));
    CHECK(io::fnv1a64(written) == hash);
    CHECK(io::scenario_to_json(read_scenario(written)) == written);
  }
  std::vector<std::string> worlds = testing::world_files();
  for (const auto& f : testing::limit_world_files()) worlds.push_back(f);
  std::sort(worlds.begin(), worlds.end());
  std::string all;  // every sampled scenario's text, worlds by name, seeds 1 and 2
  for (const auto& file : worlds) {
    const world::World w = io::load_world_file(file);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = world::sample_scenario(w, seed);
      const std::string text = io::scenario_to_json(s);
      // Sampled worlds know no general keys: versions 1 and 2 only.
      CHECK_THAT(text, !Contains("\"version\": 3"));
      CHECK(io::scenario_to_json(read_scenario(text)) == text);
      all += text;
    }
  }
  // The bytes these worlds sampled to before version 3 existed (`relayfleet sample`, 75337 bytes).
  CHECK(all.size() == 75337);
  CHECK(io::fnv1a64(all) == 0xf1186322956788e5ULL);
}

TEST_CASE("scenario JSON version 3 reads and writes the general keys", "[io][json][general]") {
  const Scenario s = read_scenario(kV3);
  CHECK(s.capacities == std::vector<int>{2, 4});
  CHECK(s.capacity == 2);
  CHECK(s.speeds == std::vector<double>{1.5, 2});
  CHECK(s.speed == 1.5);
  REQUIRE(s.ends.size() == 2);
  CHECK_FALSE(s.ends[0].has_value());
  CHECK(s.end_of(1) == Vec2{10, 0});
  CHECK(s.origin_of(1) == Vec2{2, 8});
  CHECK(s.size_of(1) == 3);
  CHECK(s.transfer_points == std::vector<Vec2>{{5, 0}, {5, 10}});
  const std::string text = io::scenario_to_json(s);
  CHECK_THAT(text, Contains("\"version\": 3"));
  CHECK(io::scenario_to_json(read_scenario(text)) == text);

  // Without a depot every package has an origin; the file then has no depot key.
  const Scenario no_depot = read_scenario(replace(kV3, R"("depot": [5, 5],)", ""));
  CHECK_FALSE(no_depot.has_depot);
  const std::string no_depot_text = io::scenario_to_json(no_depot);
  CHECK_THAT(no_depot_text, !Contains("depot"));
  CHECK(io::scenario_to_json(read_scenario(no_depot_text)) == no_depot_text);

  // A scenario without any general key is written as before: version 1.
  Scenario plain = s;
  plain.capacities.clear();
  plain.speeds.clear();
  plain.ends.clear();
  plain.origins.clear();
  plain.sizes.clear();
  plain.transfer_points.clear();
  CHECK_THAT(io::scenario_to_json(plain), Contains("\"version\": 1"));
}

TEST_CASE("bad version-3 keys name file, line, column and key", "[io][json][general]") {
  const std::string v2 = replace(kV3, R"("version": 3)", R"("version": 2)");
  fails_with(v2, "origins", "'origins' is a version-3 key; this file says version 2");
  const std::string v1 = replace(kV3, R"("version": 3)", R"("version": 1)");
  fails_with(v1, "origins", "'origins' is a version-3 key; this file says version 1");
  std::string v2_lists = v2;
  for (const char* key :
       {R"("ends": [null, [10, 0]],)", R"("origins": [[5, 5], [2, 8]],)", R"("sizes": [1, 3],)"}) {
    v2_lists = replace(v2_lists, key, "");
  }
  v2_lists = replace(v2_lists, R"("transfer_points": [[5, 0], [5, 10]])", "");
  v2_lists = replace(v2_lists, R"("goals": [[1, 1], [9, 1]],)", R"("goals": [[1, 1], [9, 1]])");
  fails_with(v2_lists, "capacity", "one capacity per robot is version 3; this file says version 2");
  fails_with(replace(v2_lists, R"("capacity": [2, 4])", R"("capacity": 2)"), "speed",
             "one speed per robot is version 3");
  // Version 2 still needs its depot.
  const std::string v2_plain = R"({"format": "relayfleet-scenario", "version": 2,
    "workspace": [[0, 0], [10, 0], [10, 10], [0, 10]], "capacity": 1, "speed": 1,
    "service_time": 0, "robots": [[0, 0]], "goals": [[1, 1]]})";
  fails_with(v2_plain, "depot", "missing required key");

  fails_with(replace(kV3, R"("sizes": [1, 3])", R"("sizes": [1, 0])"), "sizes[1]", "in [1, ");
  fails_with(replace(kV3, R"("sizes": [1, 3])", R"("sizes": [1, 5])"), "sizes[1]",
             "more than any robot carries (at most 4)");
  fails_with(replace(kV3, R"("sizes": [1, 3])", R"("sizes": [1])"), "sizes",
             "one entry per package (2)");
  fails_with(replace(kV3, R"("capacity": [2, 4])", R"("capacity": [2, 0])"), "capacity[1]", "in [1, ");
  fails_with(replace(kV3, R"("capacity": [2, 4])", R"("capacity": [4])"), "capacity",
             "one entry per robot (2)");
  fails_with(replace(kV3, R"("capacity": [2, 4])", R"("capacity": [])"), "capacity", "got []");
  fails_with(replace(kV3, R"("speed": [1.5, 2])", R"("speed": [1.5, -2])"), "speed[1]", "m/s");
  fails_with(replace(kV3, R"("ends": [null, [10, 0]])", R"("ends": [null, [11, 0]])"), "ends[1]",
             "outside the workspace");
  fails_with(replace(kV3, R"("ends": [null, [10, 0]])", R"("ends": [null, 3])"), "ends[1]",
             "expected");
  fails_with(replace(kV3, R"("origins": [[5, 5], [2, 8]])", R"("origins": [[5, 5], [2, 18]])"),
             "origins[1]", "outside the workspace");
  fails_with(replace(kV3, R"([[5, 0], [5, 10]])", R"([[5, 0], [5, 11]])"), "transfer_points[1]",
             "outside the workspace");
  fails_with(replace(kV3, R"([[5, 0], [5, 10]])", "[]"), "transfer_points", "at least one point");
  // No depot and a package without an origin.
  fails_with(
      replace(replace(kV3, R"("depot": [5, 5],)", ""), R"("origins": [[5, 5], [2, 8]],)", ""),
      "depot", "every package needs an origin");
  // The error is located at the key's line.
  fails_with(replace(kV3, R"("sizes": [1, 3])", R"("sizes": [1, 0])"), "sizes[1]", "s.json:10:");
}
