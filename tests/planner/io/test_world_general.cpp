// World YAML keys of the general form (planner/io/world_general.cpp, schema in docs/worlds.md,
// "Packages, fleets and transfer points") and the worlds that use them (worlds/order-picking.yaml,
// worlds/campus-couriers.yaml).

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "planner/check/validator.hpp"
#include "planner/core/scenario.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/world_errors.hpp"

namespace relayfleet::io {
namespace {

using testing::require_world_error;

world::World load_text(const std::string& yaml) {
  return load_world(parse_yaml(yaml, "inline.yaml"));
}

Scenario sample_text(const std::string& yaml, std::uint64_t seed = 1) {
  const Document doc = parse_yaml(yaml, "inline.yaml");
  return sample_world(doc, load_world(doc), seed);
}

// A world of today's keys; the general keys are appended to it, from line 9 on.
const std::string& kPlain = testing::kInlineWorld;

// kPlain with its robots as a fleet of two groups (lines 4-6), without capacity and speed.
const std::string kFleet =
    "name: inline\n"
    "workspace: {rectangle: {width: 100, height: 80}}\n"
    "depot: {position: [50, 40]}\n"
    "fleet:\n"
    "  - {label: cart, count: 2, capacity: 6, speed: 3, end: start}\n"
    "  - {count: 3, placement: explicit, positions: [[1, 1], [2, 2], [3, 3]], capacity: 2, speed: "
    "1}\n"
    "goals: {placement: clustered, count: 30, clusters: 3, spread: 5}\n"
    "service_time: 2\n";

std::string without(std::string text, const std::string& line) {
  const auto at = text.find(line);
  REQUIRE(at != std::string::npos);
  return text.erase(at, line.size());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("world yaml: fleet groups load and sample one robot kind each", "[io][world][general]") {
  const world::World w = load_text(kFleet);
  REQUIRE(w.fleet.size() == 2);
  CHECK(w.fleet[0].label == "cart");
  CHECK(w.fleet[0].starts.placement == world::Placement::kUniform);
  CHECK(w.fleet[0].starts.count == 2);
  CHECK(w.fleet[0].capacity == 6);
  CHECK(w.fleet[0].speed == 3.0);
  CHECK(w.fleet[0].end.mode == world::EndMode::kStart);
  CHECK(w.fleet[1].label.empty());
  CHECK(w.fleet[1].starts.positions == std::vector<Vec2>{{1, 1}, {2, 2}, {3, 3}});
  CHECK(w.fleet[1].end.mode == world::EndMode::kNone);
  CHECK(world::robot_count(w) == 5);

  const Scenario s = world::sample_scenario(w, 4);
  REQUIRE(find_scenario_problems(s).empty());
  REQUIRE(s.robots.size() == 5);
  CHECK(s.capacities == std::vector<int>{6, 6, 2, 2, 2});
  CHECK(s.capacity == 6);
  CHECK(s.speeds == std::vector<double>{3, 3, 1, 1, 1});
  CHECK(s.robots[2] == Vec2{1, 1});
  REQUIRE(s.ends.size() == 5);
  CHECK(s.end_of(0) == s.robots[0]);  // back at its own start
  CHECK(s.end_of(1) == s.robots[1]);
  CHECK_FALSE(s.end_of(2).has_value());
  CHECK(s.origins.empty());
  CHECK(s.sizes.empty());
  CHECK_THAT(scenario_to_json(s), Catch::Contains("\"version\": 3"));

  // Ends at the depot and at a point; groups alike in capacity and speed give one value each.
  const Scenario alike = sample_text(replaced(
      replaced(kFleet, "capacity: 6, speed: 3, end: start", "capacity: 2, speed: 1, end: depot"),
      "capacity: 2, speed: 1}", "capacity: 2, speed: 1, end: [99, 0]}"));
  CHECK(alike.capacities.empty());
  CHECK(alike.capacity == 2);
  CHECK(alike.speeds.empty());
  CHECK(alike.speed == 1.0);
  CHECK(alike.end_of(0) == Vec2{50, 40});
  CHECK(alike.end_of(4) == Vec2{99, 0});
}

TEST_CASE("world yaml: a fleet of one group samples what robots, capacity and speed do",
          "[io][world][general]") {
  const std::string grouped =
      replaced(without(without(kPlain, "capacity: 3\n"), "speed: 1.5\n"), "robots: {count: 4}\n",
               "fleet: [{count: 4, capacity: 3, speed: 1.5, range: {min: 200, max: 300}}]\n");
  for (std::uint64_t seed : {1ull, 9ull}) {
    const Scenario a = sample_text(kPlain + "range: {min: 200, max: 300}\n", seed);
    const Scenario b = sample_text(grouped, seed);
    CHECK(scenario_to_json(a) == scenario_to_json(b));
    CHECK_THAT(scenario_to_json(b), Catch::Contains("\"version\": 2"));
  }
  // A group's own range wins over the world's; groups without one take the world's.
  const Scenario mixed =
      sample_text(replaced(kFleet, "end: start}", "end: start, range: 500}") + "range: 900\n");
  CHECK(mixed.range == std::vector<double>{500, 500, 900, 900, 900});
}

TEST_CASE("world yaml: origins load in every placement and are drawn after the old keys",
          "[io][world][general]") {
  const Scenario plain = sample_text(kPlain, 3);
  const auto same_points = [&](const Scenario& s) {
    CHECK(s.robots == plain.robots);
    CHECK(s.goals == plain.goals);
    CHECK(s.depot == plain.depot);
  };
  SECTION("depot, the default") {
    const world::World w = load_text(kPlain + "origins: {placement: depot}\n");
    CHECK(w.origins.mode == world::OriginMode::kDepot);
    CHECK(scenario_to_json(sample_text(kPlain + "origins: {placement: depot}\n", 3)) ==
          scenario_to_json(plain));
  }
  SECTION("uniform") {
    const Scenario s = sample_text(kPlain + "origins: {placement: uniform}\n", 3);
    same_points(s);
    REQUIRE(s.origins.size() == 30);
    std::set<std::pair<double, double>> distinct;
    for (const Vec2& o : s.origins) distinct.insert({o.x, o.y});
    CHECK(distinct.size() == 30);
    CHECK(find_scenario_problems(s).empty());
  }
  SECTION("clustered around fixed stores") {
    const Scenario s = sample_text(
        kPlain + "origins: {placement: clustered, centres: [[10, 10], [90, 70]], spread: 2}\n", 3);
    same_points(s);
    REQUIRE(s.origins.size() == 30);
    for (const Vec2& o : s.origins) {
      CHECK(std::min(distance(o, {10, 10}), distance(o, {90, 70})) < 12.0);
    }
  }
  SECTION("explicit, one per package") {
    std::string list;
    for (int k = 0; k < 30; ++k) list += (k ? ", [" : "[") + std::to_string(k) + ", 1]";
    const Scenario s =
        sample_text(kPlain + "origins: {placement: explicit, positions: [" + list + "]}\n", 3);
    same_points(s);
    CHECK(s.origin_of(7) == Vec2{7, 1});
  }
  SECTION("sites, listed or on a grid, drawn per package") {
    const Scenario s =
        sample_text(kPlain + "origins: {placement: sites, positions: [[5, 5], [95, 75]]}\n", 3);
    same_points(s);
    REQUIRE(s.origins.size() == 30);
    int at_first = 0;
    for (const Vec2& o : s.origins) {
      CHECK((o == Vec2{5, 5} || o == Vec2{95, 75}));
      at_first += o == Vec2{5, 5} ? 1 : 0;
    }
    CHECK(at_first > 0);
    CHECK(at_first < 30);
    const world::World grid = load_text(
        kPlain +
        "origins: {placement: sites, positions: {grid: {from: [10, 20], to: [90, 60], count: [5, "
        "3]}}}\n");
    REQUIRE(grid.origins.sites.size() == 15);
    CHECK(grid.origins.sites[0] == Vec2{10, 20});
    CHECK(grid.origins.sites[1] == Vec2{30, 20});
    CHECK(grid.origins.sites[5] == Vec2{10, 40});
    CHECK(grid.origins.sites[14] == Vec2{90, 60});
  }
  SECTION("no depot once every package has an origin") {
    const Scenario s = sample_text(without(kPlain, "depot: {position: [50, 40]}\n") +
                                   "origins: {placement: uniform}\n");
    CHECK_FALSE(s.has_depot);
    CHECK(find_scenario_problems(s).empty());
    CHECK_THAT(scenario_to_json(s), !Catch::Contains("depot"));
  }
}

TEST_CASE("world yaml: sizes are a constant, drawn in [min, max] or listed",
          "[io][world][general]") {
  const Scenario plain = sample_text(kPlain, 5);
  CHECK(sample_text(kPlain + "sizes: 2\n", 5).sizes == std::vector<int>(30, 2));
  CHECK(sample_text(kPlain + "sizes: 1\n", 5).sizes.empty());  // today's scenario
  const Scenario drawn = sample_text(kPlain + "sizes: {min: 1, max: 3}\n", 5);
  CHECK(drawn.goals == plain.goals);
  REQUIRE(drawn.sizes.size() == 30);
  std::set<int> seen(drawn.sizes.begin(), drawn.sizes.end());
  CHECK(seen == std::set<int>{1, 2, 3});
  CHECK(sample_text(kPlain + "sizes: {min: 2, max: 2}\n", 5).sizes == std::vector<int>(30, 2));
  std::string list = "sizes: [3";
  for (int k = 1; k < 30; ++k) list += ", 1";
  const Scenario listed = sample_text(kPlain + list + "]\n", 5);
  CHECK(listed.size_of(0) == 3);
  CHECK(listed.size_of(1) == 1);
}

TEST_CASE("world yaml: transfer points are a list or a grid", "[io][world][general]") {
  const Scenario listed = sample_text(kPlain + "transfer_points: [[10, 10], [90, 70]]\n");
  CHECK(listed.transfer_points == std::vector<Vec2>{{10, 10}, {90, 70}});
  const world::World grid = load_text(
      kPlain + "transfer_points: {grid: {from: [25, 20], to: [75, 20], count: [3, 1]}}\n");
  CHECK(grid.transfer_points == std::vector<Vec2>{{25, 20}, {50, 20}, {75, 20}});
  CHECK(scenario_to_json(sample_text(kPlain, 1)).find("transfer_points") == std::string::npos);
}

TEST_CASE("world yaml: bad keys of the general form name file, line, column and key",
          "[io][world][general]") {
  SECTION("both robots and fleet") {
    require_world_error(kPlain + "fleet: [{count: 2, capacity: 3, speed: 1}]\n", 4, 1, "robots",
                        "applies only without 'fleet'");
  }
  SECTION("capacity beside fleet") {
    require_world_error(kFleet + "capacity: 3\n", 9, 1, "capacity", "each group gives its own");
  }
  SECTION("a fleet group of no robots") {
    require_world_error(replaced(kFleet, "count: 2,", "count: 0,"), 5, 26, "fleet[0].count",
                        ">= 1");
  }
  SECTION("an empty fleet") {
    require_world_error(replaced(without(without(kPlain, "capacity: 3\n"), "speed: 1.5\n"),
                                 "robots: {count: 4}", "fleet: []"),
                        4, 8, "fleet", "at least one");
  }
  SECTION("a misspelt group key") {
    require_world_error(replaced(kFleet, "end: start", "ned: start"), 5, 52, "fleet[0].ned",
                        "did you mean 'end'");
  }
  SECTION("a group without speed") {
    require_world_error(replaced(kFleet, ", speed: 3", ""), 5, 5, "fleet[0].speed",
                        "missing required key");
  }
  SECTION("an end point outside the workspace") {
    require_world_error(replaced(kFleet, "end: start", "end: [130, 5]"), 5, 57, "fleet[0].end",
                        "point (130, 5) lies outside the workspace");
  }
  SECTION("an unknown end") {
    require_world_error(replaced(kFleet, "end: start", "end: home"), 5, 57, "fleet[0].end",
                        "expected one of start, depot");
  }
  SECTION("an end at the depot of a world without one") {
    require_world_error(
        without(replaced(kFleet, "end: start", "end: depot"), "depot: {position: [50, 40]}\n") +
            "origins: {placement: uniform}\n",
        4, 57, "fleet[0].end", "the world has no depot");
  }
  SECTION("a range in some groups only") {
    require_world_error(replaced(kFleet, "end: start", "end: start, range: 100"), 6, 5, "fleet[1]",
                        "a 'range' in every group or in none");
  }
  SECTION("a package larger than every robot") {
    require_world_error(kFleet + "sizes: 7\n", 9, 8, "sizes",
                        "size 7, more than any robot carries (the largest capacity is 6)");
    require_world_error(kPlain + "sizes: {min: 1, max: 4}\n", 9, 22, "sizes.max",
                        "more than any robot carries");
    require_world_error(kPlain + "sizes: [1, 1, 5]\n", 9, 8, "sizes",
                        "expected 30 sizes, one per package");
  }
  SECTION("sizes below 1 or reversed") {
    require_world_error(kPlain + "sizes: 0\n", 9, 8, "sizes", "expected an integer in [1,");
    require_world_error(kPlain + "sizes: {min: 3, max: 2}\n", 9, 22, "sizes.max", "max >= min");
  }
  SECTION("a misspelt origins placement") {
    require_world_error(kPlain + "origins: {placement: site}\n", 9, 22, "origins.placement",
                        "did you mean 'sites'");
  }
  SECTION("origins with a count") {
    require_world_error(kPlain + "origins: {placement: uniform, count: 3}\n", 9, 31,
                        "origins.count", "one point per package");
  }
  SECTION("explicit origins not one per package") {
    require_world_error(kPlain + "origins: {placement: explicit, positions: [[1, 1]]}\n", 9, 43,
                        "origins.positions", "expected 30 positions, one per package");
  }
  SECTION("an explicit origin outside the workspace") {
    std::string list = "[[1, 1]";
    for (int k = 1; k < 30; ++k) list += k == 3 ? ", [101, 1]" : ", [1, 1]";
    require_world_error(kPlain + "origins: {placement: explicit, positions: " + list + "]}\n", 9,
                        68, "origins.positions[3]", "point (101, 1) lies outside the workspace");
  }
  SECTION("a site outside the workspace") {
    require_world_error(kPlain + "origins: {placement: sites, positions: [[1, 1], [1, 81]]}\n", 9,
                        49, "origins.positions[1]", "outside the workspace");
  }
  SECTION("spread with sites") {
    require_world_error(kPlain + "origins: {placement: sites, spread: 2, positions: [[1, 1]]}\n", 9,
                        29, "origins.spread",
                        "applies only when 'origins.placement' is clustered (here it is sites)");
  }
  SECTION("no depot and no origins") {
    require_world_error(without(kPlain, "depot: {position: [50, 40]}\n"), 1, 1, "depot",
                        "missing required key 'depot'");
  }
  SECTION("a grid point outside the workspace") {
    require_world_error(
        kPlain + "transfer_points: {grid: {from: [10, 10], to: [110, 10], count: [3, 1]}}\n", 9, 25,
        "transfer_points.grid", "point 2 of the grid, (110, 10), lies outside");
  }
  SECTION("a grid of no columns") {
    require_world_error(
        kPlain + "transfer_points: {grid: {from: [10, 10], to: [90, 10], count: [0, 1]}}\n", 9, 63,
        "transfer_points.grid.count", "two integers >= 1");
  }
  SECTION("no transfer point") {
    require_world_error(kPlain + "transfer_points: []\n", 9, 18, "transfer_points",
                        "at least one point");
  }
  SECTION("a transfer point outside the workspace") {
    require_world_error(kPlain + "transfer_points: [[10, 10], [-1, 10]]\n", 9, 29,
                        "transfer_points[1]", "outside the workspace");
  }
}

TEST_CASE("world yaml: the worlds of the general form sample usable, repeatable scenarios",
          "[io][world][general]") {
  const std::vector<std::string> files = testing::general_world_files();
  std::vector<std::string> names;
  for (const std::string& f : files) names.push_back(std::filesystem::path(f).stem().string());
  REQUIRE(names == std::vector<std::string>{"campus-couriers", "order-picking"});
  for (const std::string& file : files) {
    const world::World w = load_world_file(file);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = sample_world_file(file, w, seed);
      REQUIRE(find_scenario_problems(s).empty());
      const std::string text = scenario_to_json(s);
      CHECK(scenario_to_json(world::sample_scenario(w, seed)) == text);  // same seed, same bytes
      CHECK_THAT(text, Catch::Contains("\"version\": 3"));
      CHECK(scenario_to_json(scenario_from_doc(parse_json(text, "s.json"))) == text);
      CHECK_FALSE(s.has_depot);
      CHECK(s.origins.size() == s.goals.size());
      CHECK(s.ends.size() == s.robots.size());
    }
    CHECK(scenario_to_json(world::sample_scenario(w, 1)) !=
          scenario_to_json(world::sample_scenario(w, 2)));
  }
}

TEST_CASE("world yaml: order-picking and campus-couriers use what their regimes say",
          "[io][world][general]") {
  const std::string dir = std::string(RELAYFLEET_SOURCE_DIR) + "/worlds/";
  const Scenario picking = world::sample_scenario(load_world_file(dir + "order-picking.yaml"), 1);
  std::set<std::pair<double, double>> slots;
  for (const Vec2& o : picking.origins) slots.insert({o.x, o.y});
  CHECK(slots.size() < picking.origins.size());  // packages share shelf slots
  for (int m = 0; m < picking.fleet_size(); ++m) CHECK(picking.end_of(m) == picking.robots[m]);

  const Scenario campus = world::sample_scenario(load_world_file(dir + "campus-couriers.yaml"), 1);
  REQUIRE(campus.fleet_size() == 14);
  CHECK(campus.capacity_of(0) == 12);
  CHECK(campus.speed_of(1) == 3.0);
  CHECK(campus.capacity_of(2) == 2);
  CHECK(campus.speed_of(13) == 1.2);
  CHECK(campus.end_of(0) == campus.robots[0]);
  CHECK_FALSE(campus.end_of(5).has_value());
  CHECK(campus.transfer_points.size() == 4);
}

}  // namespace relayfleet::io

TEST_CASE("methods on the worlds of the general form: unsupported only where they say so",
          "[methods][general][world]") {
  using namespace relayfleet;
  for (const std::string& file : testing::general_world_files()) {
    const Scenario s = world::sample_scenario(io::load_world_file(file), 1);
    const std::vector<FeatureUse> uses = find_features(s);
    REQUIRE_FALSE(uses.empty());
    for (const auto& method : methods::all_methods()) {
      INFO(file << ": " << method.name);
      // Its features cover the world's, and it refuses nothing else of it (cvrp: one origin).
      const bool covered = methods::unsupported_reason(method, s).empty();
      ParamList given;
      if (methods::find_param(method, "iterations") != nullptr)
        given.emplace_back("iterations", 50LL);
      std::vector<methods::ParamProblem> problems;
      const auto params = methods::resolve_params(method, given, &problems);
      REQUIRE(problems.empty());
      const Plan plan = methods::run_method(method, s, params);
      if (!covered) {
        CHECK(plan.status == PlanStatus::kUnsupported);
        CHECK_FALSE(plan.reason.empty());
        continue;
      }
      // A method that plans every feature of the world plans it, and soundly.
      CHECK(plan.status != PlanStatus::kUnsupported);
      CHECK(check::validate_plan(s, plan).empty());
    }
  }
}
