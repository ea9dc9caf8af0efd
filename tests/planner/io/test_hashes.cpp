// The hashes that tie a plan to its scenario (planner/io/hashes.hpp, docs/formats.md
// "Provenance"), and the plan keys that record them and the reason kind.

#include <catch2/catch.hpp>

#include "planner/baselines/hungarian.hpp"
#include "planner/core/provenance.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

Plan read_plan(const std::string& text) {
  return io::plan_from_doc(io::parse_json(text, "p.json"));
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("hashes: fnv1a64 matches the reference values", "[io][provenance]") {
  CHECK(io::fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(io::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(io::fnv1a64("foobar") == 0x85944171f73967e8ULL);
}

TEST_CASE("hashes: a sampled scenario hashes as the file sampling writes", "[io][provenance]") {
  world::World limited = io::load_world_file(RELAYFLEET_SOURCE_DIR "/worlds/small-dense.yaml");
  limited.zones.mode = world::ZoneMode::kVoronoi;
  std::vector<Scenario> scenarios = testing::sampled_scenarios(2);
  scenarios.push_back(world::sample_scenario(limited, 4));
  for (const Scenario& s : scenarios) {
    const std::string text = io::scenario_to_json(s);
    const Scenario back = io::scenario_from_doc(io::parse_json(text, "s.json"));
    CHECK(io::scenario_hash(back) == io::scenario_hash(s));
    CHECK(io::scenario_hash(s) == io::fnv1a64(text));
  }
  CHECK(io::scenario_hash(scenarios[0]) != io::scenario_hash(scenarios[1]));
}

TEST_CASE("hashes: a plan records its scenario, and its hash leaves the record out",
          "[io][provenance]") {
  const Scenario s = testing::sampled_scenarios(1).front();
  Plan plan = baselines::plan_hungarian_batched(s, {});
  plan.method = "hungarian-batched";
  const std::string before = io::plan_to_json(plan);
  CHECK_THAT(before, Contains("\"version\": 1,"));
  const std::uint64_t hash = io::plan_hash(plan);
  CHECK(hash == io::fnv1a64(before));  // planner_seconds is 0 here

  io::record_source(s, "worlds/small-dense.yaml", &plan);
  CHECK(plan.source.scenario_hash == io::scenario_hash(s));
  CHECK(plan.source.world_file == "worlds/small-dense.yaml");
  CHECK(plan.source.world_seed == s.seed);
  const std::string text = io::plan_to_json(plan);
  CHECK_THAT(text, Contains("\"scenario_hash\": " + std::to_string(io::scenario_hash(s))));
  CHECK_THAT(text, Contains("\"world_file\": \"worlds/small-dense.yaml\""));
  CHECK_THAT(text, Contains("\"version\": 2,"));
  // A version-1 file has none of the version-2 keys.
  const InputError v1 = testing::input_error_of(
      [&] { read_plan(replace(text, "\"version\": 2", "\"version\": 1")); });
  CHECK(v1.where().key == "scenario_hash");
  CHECK_THAT(v1.detail(), Contains("is a version-2 key; this file says version 1"));
  // The same plan, whatever its source and planning time: logs written before still tie to it.
  plan.planner_seconds = 2.5;
  CHECK(io::plan_hash(plan) == hash);
  const Plan back = read_plan(text);
  CHECK(io::plan_to_json(back) == text);
  CHECK(back.source.scenario_hash == plan.source.scenario_hash);
  CHECK(back.source.world_seed == plan.source.world_seed);

  // A scenario file records only the hash.
  io::record_source(s, "", &plan);
  CHECK(plan.source.world_file.empty());
  CHECK(plan.source.world_seed == 0);
  CHECK_FALSE(Contains("world_").match(io::plan_to_json(plan)));
  // A plan from before plans recorded it reads with no source, and keeps its bytes.
  const Plan old = read_plan(before);
  CHECK(old.source.scenario_hash == 0);
  CHECK(io::plan_to_json(old) == before);
  // A change to the plan itself changes its hash.
  plan.predicted.fleet_distance += 1.0;
  CHECK(io::plan_hash(plan) != hash);
}

TEST_CASE("hashes: a world seed without its world file is refused", "[io][provenance]") {
  Plan plan = baselines::plan_hungarian_batched(testing::sampled_scenarios(1).front(), {});
  plan.source.scenario_hash = 5;
  const std::string text = io::plan_to_json(plan);
  const InputError seed = testing::input_error_of(
      [&] { read_plan(replace(text, "\"method\"", "\"world_seed\": 4, \"method\"")); });
  CHECK(seed.where().key == "world_seed");
  CHECK_THAT(seed.detail(), Contains("goes with 'world_file'"));
}

TEST_CASE("hashes: a plan made for another scenario is refused, naming both files",
          "[io][provenance]") {
  const std::vector<Scenario> two = testing::sampled_scenarios(2);
  Plan plan = baselines::plan_hungarian_batched(two[0], {});
  io::record_source(two[0], "worlds/small-dense.yaml", &plan);
  CHECK_NOTHROW(io::require_plan_for(two[0], "s0.json", plan, "p0.json"));
  const InputError e =
      testing::input_error_of([&] { io::require_plan_for(two[1], "s1.json", plan, "p0.json"); });
  CHECK(e.where().file == "p0.json");
  CHECK(e.where().key == "scenario_hash");
  CHECK_THAT(e.detail(),
             Contains("p0.json was planned for scenario " + hash_text(io::scenario_hash(two[0]))));
  CHECK_THAT(e.detail(), Contains("but s1.json is " + hash_text(io::scenario_hash(two[1]))));
  CHECK_THAT(e.detail(),
             Contains("worlds/small-dense.yaml with seed " + std::to_string(two[0].seed)));
  // A plan that records no scenario (older files) is not checked.
  plan.source = {};
  CHECK_NOTHROW(io::require_plan_for(two[1], "s1.json", plan, "p0.json"));
}

TEST_CASE("provenance: a tie is compared only when both hashes are known", "[provenance]") {
  CHECK(hash_text(0x3f2aULL) == "0000000000003f2a");
  CHECK_NOTHROW(require_tie({"a.json", "plan_hash", "is a run of plan", 0, "b.json", 7}));
  CHECK_NOTHROW(require_tie({"a.json", "plan_hash", "is a run of plan", 7, "b.json", 0}));
  CHECK_NOTHROW(require_tie({"a.json", "plan_hash", "is a run of plan", 7, "b.json", 7}));
  const InputError e = testing::input_error_of([] {
    require_tie({"a.json", "plan_hash", "is a run of plan", 7, "b.json", 8});
  });
  CHECK(std::string(e.what()) ==
        "a.json: 'plan_hash': a.json is a run of plan 0000000000000007 but b.json is "
        "0000000000000008: they do not belong together");
}
