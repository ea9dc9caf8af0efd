#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "tests/support/errors.hpp"
#include "tools/study/config.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/world/world.hpp"
#include "sim/check.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

study::RunConfig read(const std::string& text) {
  return study::run_config_from_doc(io::parse_yaml(text, "configs/c.yaml"));
}

void fails_with(const std::string& text, const std::string& part) {
  const std::string what = testing::input_error_of([&] { read(text); }).what();
  INFO(what);
  CHECK_THAT(what, Contains("configs/c.yaml:"));
  CHECK_THAT(what, Contains(part));
}

}  // namespace

TEST_CASE("a run config resolves paths and method parameters", "[study][config]") {
  const auto c = read(
      "world: ../worlds/small-dense.yaml\nseed: 4\nmethods:\n  - hungarian\n"
      "  - {method: hungarian, label: hungarian-return, params: {return: true}}\n");
  CHECK(c.world_path == "worlds/small-dense.yaml");
  CHECK(c.seed == 4);
  CHECK(c.output == "out/c");
  REQUIRE(c.methods.size() == 2);
  CHECK(c.methods[0].label == "hungarian");
  CHECK_FALSE(c.methods[0].params.get_bool("return"));
  CHECK(c.methods[1].label == "hungarian-return");
  CHECK(c.methods[1].params.get_bool("return"));
}

TEST_CASE("bad run configs name line, column and key", "[study][config]") {
  fails_with("world: w.yaml\nmethods: [hungarain]\n", "did you mean 'hungarian'");
  fails_with("world: w.yaml\nmethods:\n  - {method: hungarian, params: {retrun: true}}\n",
             "did you mean 'return'");
  fails_with("world: w.yaml\nmethods:\n  - {method: hungarian, params: {return: maybe}}\n",
             ":3:");
  fails_with("world: w.yaml\nmethods: [hungarian, hungarian]\n", "used twice");
  fails_with("world: w.yaml\nscenario: s.json\nmethods: [hungarian]\n", "exactly one of");
  fails_with("wrold: w.yaml\nmethods: [hungarian]\n", "did you mean 'world'");
  fails_with("world: w.yaml\nmethods: []\n", "'methods'");
  fails_with("world: w.yaml\nseed: -3\nmethods: [hungarian]\n", "'seed'");
}

TEST_CASE("a config's time_limit applies to every method that searches, below their own",
          "[study][config][budget]") {
  const auto c = read(
      "world: w.yaml\ntime_limit: 12\nmethods:\n  - hungarian\n  - cvrp\n"
      "  - {method: cvrp, label: own, params: {time_limit: 3}}\n"
      "  - {method: relay, params: {iterations: 40}}\n");
  REQUIRE(c.methods.size() == 4);
  CHECK(methods::find_param(*c.methods[0].method, "time_limit") == nullptr);
  CHECK(c.methods[1].params.get_double("time_limit") == 12.0);
  CHECK(c.methods[2].params.get_double("time_limit") == 3.0);
  // An iteration budget next to the file's time limit keeps the limit.
  CHECK(c.methods[3].params.get_double("time_limit") == 12.0);
  CHECK(c.methods[3].params.get_int("iterations") == 40);
  // Without the key: auto, unless an iteration budget is given.
  const auto d = read("world: w.yaml\nmethods:\n  - cvrp\n  - {method: relay, params: {iterations: 40}}\n");
  CHECK(d.methods[0].params.is_word("time_limit", "auto"));
  CHECK(d.methods[1].params.get_double("time_limit") == 0.0);
  CHECK(read("world: w.yaml\ntime_limit: auto\nmethods: [cvrp]\n").methods[0].params.is_word("time_limit", "auto"));
  fails_with("world: w.yaml\ntime_limit: soon\nmethods: [cvrp]\n", ":2:13: 'time_limit': expected a number");
  fails_with("world: w.yaml\ntime_limit: -1\nmethods: [cvrp]\n", "'time_limit'");
  fails_with("world: w.yaml\nmethods:\n  - {method: cvrp, params: {time_limit: soon}}\n", "or auto");
}

namespace {

const std::string kWorlds = std::string(RELAYFLEET_SOURCE_DIR) + "/worlds/";

study::BatchConfig read_batch(const std::string& text) {
  // Paths in a batch file are relative to it: place it in worlds/'s parent.
  return study::batch_config_from_doc(
      io::parse_yaml(text, std::string(RELAYFLEET_SOURCE_DIR) + "/configs/b.yaml"));
}

std::string batch_error(const std::string& text) {
  return testing::input_error_of([&] { read_batch(text); }).what();
}

}  // namespace

TEST_CASE("run and batch files share one reader for methods and sections", "[study][config]") {
  const std::string sections =
      "sim: {dt: 0.25, collisions: true}\ncheck: {tol_distance: 0.02, tol_makespan: 0.1}\n"
      "render: {enabled: false, width: 640, height: 360}\n";
  const std::string methods = "methods:\n  - {method: cvrp, params: {iterations: 5e3, fleet: all}}\n";
  const auto run = read("world: ../worlds/small-dense.yaml\n" + methods + sections);
  const auto batch = read_batch("worlds: [../worlds/small-dense.yaml]\ntrials: 2\nsimulate: true\n" +
                                methods + sections);
  for (const study::Sections* s : {&run.sections, &batch.sections}) {
    CHECK(s->sim.dt == 0.25);
    CHECK(s->sim.collisions);
    CHECK(s->check.fleet_distance == 0.02);
    REQUIRE(s->check.makespan.has_value());
    CHECK(*s->check.makespan == 0.1);
    CHECK_FALSE(s->render.enabled);
    CHECK(s->render.options.width == 640);
  }
  for (const auto* m : {&run.methods, &batch.methods}) {
    REQUIRE(m->size() == 1);
    CHECK((*m)[0].params.get_int("iterations") == 5000);
    CHECK((*m)[0].params.get_string("fleet") == "all");
  }
  CHECK(batch.trials == 2);
  REQUIRE(batch.worlds.size() == 1);
  CHECK(batch.worlds[0].label == "small-dense");
  CHECK(batch.worlds[0].path == kWorlds + "small-dense.yaml");
}

TEST_CASE("bad batch sections name the key, as in a run file", "[study][config]") {
  const std::string head = "worlds: [../worlds/small-dense.yaml]\nmethods: [hungarian]\ntrials: 1\n";
  CHECK_THAT(batch_error(head + "simulate: true\nsim: {dt: 0}\n"), Contains("'sim.dt'"));
  CHECK_THAT(batch_error(head + "sim: {dt: 0.1}\n"), Contains("simulate: true"));
  CHECK_THAT(batch_error(head + "check: {tol: 1}\n"), Contains("'check.tol'"));
  CHECK_THAT(batch_error(head + "render: {width: 641}\n"), Contains("even"));
  CHECK_THAT(batch_error(head + "replays: some\n"), Contains("expected one of none, first"));
  CHECK_THAT(batch_error(head + "replays: first\n"), Contains("simulate: true"));
  CHECK_THAT(batch_error(head + "trails: 3\n"), Contains("did you mean 'trials'"));
  CHECK_THAT(batch_error("worlds: [../worlds/small-dense.yaml, ../worlds/small-dense.yaml]\n"
                         "methods: [hungarian]\ntrials: 1\n"),
             Contains("used twice"));
  CHECK_THAT(batch_error("worlds: [../worlds/nowhere.yaml]\nmethods: [hungarian]\ntrials: 1\n"),
             Contains("no world file"));
  fails_with("world: w.yaml\nmethods: [hungarian]\nsim: {dt: 0}\n", "'sim.dt'");
  fails_with("world: w.yaml\nmethods: [hungarian]\nrender: {fsp: 3}\n", "did you mean 'fps'");
  fails_with("world: w.yaml\nmethods:\n  - {method: cvrp, label: a b}\n", "without spaces");
}

TEST_CASE("a batch world entry overrides the world's limits before sampling", "[study][config][limits]") {
  const auto batch = read_batch(
      "worlds:\n"
      "  - ../worlds/small-dense.yaml\n"
      "  - {path: ../worlds/small-dense.yaml, label: small-dense-zoned, zones: voronoi}\n"
      "  - {path: ../worlds/small-dense.yaml, label: small-dense-grid, zones: {grid: [2, 2]},\n"
      "     range: {min: 300, max: 400}, deadline: 1800}\n"
      "  - {path: ../worlds/long-haul.yaml, label: long-haul-far, range: 2500}\n"
      "methods: [hungarian]\ntrials: 1\n");
  REQUIRE(batch.worlds.size() == 4);
  const world::World& plain = batch.worlds[0].world;
  CHECK(plain.zones.mode == world::ZoneMode::kNone);
  CHECK(batch.worlds[1].label == "small-dense-zoned");
  CHECK(batch.worlds[1].world.zones.mode == world::ZoneMode::kVoronoi);
  CHECK(batch.worlds[1].world.range.min == kUnlimited);
  const world::World& grid = batch.worlds[2].world;
  CHECK(grid.zones.mode == world::ZoneMode::kGrid);
  CHECK(grid.zones.cols == 2);
  CHECK(grid.range.min == 300);
  CHECK(grid.range.max == 400);
  CHECK(grid.deadline == 1800);
  // A key not given keeps the world's own; a given one replaces it.
  CHECK(batch.worlds[3].world.range.min == 2500);
  CHECK(batch.worlds[3].world.zones.mode == world::ZoneMode::kNone);

  // Limits change no point: the zoned variant's trial is the plain world's scenario, zoned.
  const Scenario a = world::sample_scenario(plain, 7);
  const Scenario b = world::sample_scenario(batch.worlds[1].world, 7);
  CHECK(a.goals == b.goals);
  CHECK(a.robots == b.robots);
  CHECK_FALSE(a.has_zones());
  CHECK(b.zones.size() == b.robots.size());
  CHECK(world::sample_scenario(grid, 7).range.size() == a.robots.size());
}

TEST_CASE("a run config sets limits at its root, next to world", "[study][config][limits]") {
  const auto c = read("world: ../worlds/small-dense.yaml\nzones: voronoi\nrange: 500\ndeadline: 900\n"
                      "methods: [hungarian]\n");
  REQUIRE(c.limits.zones.has_value());
  CHECK(c.limits.zones->mode == world::ZoneMode::kVoronoi);
  REQUIRE(c.limits.range.has_value());
  CHECK(c.limits.range->min == 500);
  REQUIRE(c.limits.deadline.has_value());
  CHECK(*c.limits.deadline == 900);
  CHECK(read("world: ../worlds/small-dense.yaml\nmethods: [hungarian]\n").limits.empty());
  world::World w;
  w.range = {100, 200};
  const world::World changed = study::with_limits(w, c.limits);
  CHECK(changed.zones.mode == world::ZoneMode::kVoronoi);
  CHECK(changed.range.max == 500);
  CHECK(changed.deadline == 900);
}

TEST_CASE("bad limit overrides name line, column and key", "[study][config][limits]") {
  fails_with("world: w.yaml\nrange: -1\nmethods: [hungarian]\n", ":2:8: 'range': expected a number > 0");
  fails_with("world: w.yaml\nrnage: 10\nmethods: [hungarian]\n", "did you mean 'range'");
  fails_with("scenario: s.json\ndeadline: 10\nmethods: [hungarian]\n",
             "'deadline': 'deadline' applies to 'world' only");
  const std::string tail = "methods: [hungarian]\ntrials: 1\n";
  CHECK_THAT(batch_error("worlds: [{path: ../worlds/small-dense.yaml, zones: {grid: [0, 1]}}]\n" + tail),
             Contains("b.yaml:1:59: 'worlds[0].zones.grid'"));
  CHECK_THAT(batch_error("worlds: [{path: ../worlds/small-dense.yaml, range: {min: 5, max: 1}}]\n" + tail),
             Contains("'worlds[0].range.max': expected max >= min"));
  CHECK_THAT(batch_error("worlds: [{path: ../worlds/small-dense.yaml, deadline: 0}]\n" + tail),
             Contains("'worlds[0].deadline'"));
  CHECK_THAT(batch_error("worlds: [{path: ../worlds/small-dense.yaml, zone: voronoi}]\n" + tail),
             Contains("did you mean 'zones'"));
}

TEST_CASE("configs/limits.yaml loads: the limit worlds and the paper worlds under voronoi zones",
          "[study][config][limits]") {
  const auto c = study::load_batch_config(std::string(RELAYFLEET_SOURCE_DIR) + "/configs/limits.yaml");
  REQUIRE(c.worlds.size() == 11);
  CHECK(c.methods.size() == 3);
  CHECK_FALSE(c.simulate);
  for (std::size_t i = 4; i < c.worlds.size(); ++i) {
    INFO(c.worlds[i].label);
    CHECK(c.worlds[i].world.zones.mode == world::ZoneMode::kVoronoi);
    CHECK(c.worlds[i].label == c.worlds[i].world.name + "-voronoi");
  }
}
