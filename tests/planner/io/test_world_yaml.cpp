// World YAML loader (planner/io/world_yaml.cpp, schema in docs/worlds.md) and the shipped
// worlds in worlds/*.yaml.

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/world/world.hpp"
#include "tests/support/world_errors.hpp"

#ifndef RELAYFLEET_SOURCE_DIR
#error "RELAYFLEET_SOURCE_DIR must name the source tree (the test locates worlds/ from it)"
#endif

namespace relayfleet::io {
namespace {

using world::Placement;

world::World load_text(const std::string& yaml) {
  return load_world(parse_yaml(yaml, "inline.yaml"));
}

// A valid world; tests replace one line of it to make it invalid.
const std::string& kValid = testing::kInlineWorld;

// kValid with the line starting with `prefix` replaced by `line` (appended when absent).
std::string with_line(const std::string& prefix, const std::string& line) {
  std::string out;
  bool replaced = false;
  std::size_t start = 0;
  while (start < kValid.size()) {
    const std::size_t end = kValid.find('\n', start);
    const std::string current = kValid.substr(start, end - start);
    if (!replaced && current.rfind(prefix, 0) == 0) {
      out += line + "\n";
      replaced = true;
    } else {
      out += current + "\n";
    }
    start = end + 1;
  }
  if (!replaced) out += line + "\n";
  return out;
}

using testing::require_world_error;

std::vector<std::string> shipped_world_files() {
  const std::filesystem::path dir = std::filesystem::path(RELAYFLEET_SOURCE_DIR) / "worlds";
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("world yaml: a world loads with every field", "[io][world]") {
  const world::World w = load_text(kValid);
  REQUIRE(w.name == "inline");
  REQUIRE(w.source == "inline.yaml");
  REQUIRE(w.workspace == std::vector<Vec2>{{0, 0}, {100, 0}, {100, 80}, {0, 80}});
  REQUIRE(w.depot.placement == Placement::kExplicit);
  REQUIRE(w.depot.position == Vec2{50, 40});
  REQUIRE(w.robots.placement == Placement::kUniform);  // the default
  REQUIRE(w.robots.count == 4);
  REQUIRE(w.goals.placement == Placement::kClustered);
  REQUIRE(w.goals.count == 30);
  REQUIRE(w.goals.clusters == 3);
  REQUIRE(w.goals.spread == 5.0);
  REQUIRE(w.goals.centres.empty());
  REQUIRE(w.capacity == 3);
  REQUIRE(w.speed == 1.5);
  REQUIRE(w.service_time == 2.0);
}

TEST_CASE("world yaml: polygons, origins, fixed centres and explicit lists load as written",
          "[io][world]") {
  const world::World w = load_text(
      "name: shapes\n"
      "description: a clockwise pentagon\n"
      "workspace:\n"
      "  polygon: [[0, 0], [20, 250], [250, 300], [400, 150], [300, 0]]\n"
      "depot: {placement: uniform}\n"
      "robots:\n"
      "  placement: explicit\n"
      "  count: 2\n"
      "  positions: [[10.5, 10.25], [200, 200]]\n"
      "goals:\n"
      "  placement: clustered\n"
      "  count: 40\n"
      "  centres: [[100, 100], [300, 100]]\n"
      "  spread: 12.5\n"
      "capacity: 2\n"
      "speed: 2\n"
      "service_time: 0\n");
  REQUIRE(w.description == "a clockwise pentagon");
  REQUIRE(geometry::signed_area2(w.workspace) > 0.0);  // stored counter-clockwise
  REQUIRE(w.workspace.size() == 5);
  REQUIRE(w.depot.placement == Placement::kUniform);
  REQUIRE(w.robots.placement == Placement::kExplicit);
  REQUIRE(w.robots.positions == std::vector<Vec2>{{10.5, 10.25}, {200, 200}});
  REQUIRE(w.robots.count == 2);
  REQUIRE(w.goals.centres == std::vector<Vec2>{{100, 100}, {300, 100}});
  REQUIRE(w.goals.clusters == 2);

  const Scenario s = world::sample_scenario(w, 9);
  REQUIRE(s.robots == w.robots.positions);
  REQUIRE(s.goals.size() == 40);
  REQUIRE(find_scenario_problems(s).empty());

  std::string yaml =
      with_line("workspace:", "workspace: {rectangle: {width: 10, height: 5, origin: [-5, 100]}}");
  yaml.replace(yaml.find("[50, 40]"), 8, "[0, 102]");
  const world::World moved = load_text(yaml);
  REQUIRE(moved.workspace == std::vector<Vec2>{{-5, 100}, {5, 100}, {5, 105}, {-5, 105}});
}

TEST_CASE("world yaml: explicit goals are honoured by the sampler", "[io][world]") {
  const world::World w = load_text(
      with_line("goals:", "goals: {placement: explicit, positions: [[1, 2], [3, 4], [99, 79]]}"));
  REQUIRE(w.goals.count == 3);
  const Scenario s = world::sample_scenario(w, 1);
  REQUIRE(s.goals == std::vector<Vec2>{{1, 2}, {3, 4}, {99, 79}});
}

TEST_CASE("world yaml: bad world YAML names file, line, column and key", "[io][world]") {
  SECTION("capacity < 1") {
    require_world_error(with_line("capacity:", "capacity: 0"), 6, 11, "capacity",
                        "expected an integer in [1, 1000000000], got 0");
  }
  SECTION("capacity not an integer") {
    require_world_error(with_line("capacity:", "capacity: 2.5"), 6, 11, "capacity", "integer");
  }
  SECTION("speed <= 0") {
    require_world_error(with_line("speed:", "speed: -1.5"), 7, 8, "speed", "> 0");
  }
  SECTION("negative service time") {
    require_world_error(with_line("service_time:", "service_time: -0.5"), 8, 15, "service_time",
                        ">= 0");
  }
  SECTION("negative goal count") {
    require_world_error(with_line("goals:", "goals: {count: -3}"), 5, 16, "goals.count", ">= 0");
  }
  SECTION("no robots") {
    require_world_error(with_line("robots:", "robots: {count: 0}"), 4, 17, "robots.count", ">= 1");
  }
  SECTION("spread <= 0") {
    require_world_error(
        with_line("goals:", "goals: {placement: clustered, count: 3, clusters: 2, spread: 0}"), 5,
        62, "goals.spread", "> 0");
  }
  SECTION("clusters < 1") {
    require_world_error(
        with_line("goals:", "goals: {placement: clustered, count: 3, clusters: 0, spread: 1}"), 5,
        51, "goals.clusters", ">= 1");
  }
  SECTION("clustered without clusters or centres") {
    require_world_error(with_line("goals:", "goals: {placement: clustered, count: 3, spread: 1}"),
                        5, 8, "goals.clusters", "'centres'");
  }
  SECTION("clusters disagreeing with centres") {
    require_world_error(with_line("goals:",
                                  "goals: {placement: clustered, count: 3, clusters: 3, spread: 1, "
                                  "centres: [[1, 1], [2, 2]]}"),
                        5, 51, "goals.clusters", "expected 2 (the number of centres listed)");
  }
  SECTION("a self-intersecting workspace") {
    // A workspace may be any simple polygon; one whose edges cross is refused in the words of
    // simplicity_problem, with what is supported instead.
    require_world_error(
        with_line("workspace:", "workspace: {polygon: [[0, 0], [100, 80], [100, 0], [0, 80]]}"), 2,
        22, "workspace.polygon", "expected a simple polygon");
    require_world_error(
        with_line("workspace:", "workspace: {polygon: [[0, 0], [100, 80], [100, 0], [0, 80]]}"), 2,
        22, "workspace.polygon", "'obstacles'");
  }
  SECTION("a degenerate workspace") {
    require_world_error(
        with_line("workspace:", "workspace: {polygon: [[0, 0], [50, 0], [100, 0]]}"), 2, 22,
        "workspace.polygon", "simple polygon");
  }
  SECTION("a rectangle without area") {
    require_world_error(with_line("workspace:", "workspace: {rectangle: {width: 100, height: 0}}"),
                        2, 45, "workspace.rectangle.height", "> 0");
  }
  SECTION("both rectangle and polygon") {
    require_world_error(with_line("workspace:",
                                  "workspace: {rectangle: {width: 1, height: 1}, polygon: [[0, 0], "
                                  "[1, 0], [0, 1]]}"),
                        2, 12, "workspace", "exactly one");
  }
  SECTION("a depot outside the workspace") {
    require_world_error(with_line("depot:", "depot: {position: [50, 80.5]}"), 3, 19,
                        "depot.position", "outside the workspace");
  }
  SECTION("an explicit robot outside the workspace") {
    require_world_error(
        with_line("robots:", "robots: {placement: explicit, positions: [[1, 1], [101, 1]]}"), 4, 51,
        "robots.positions[1]", "outside the workspace");
  }
  SECTION("a fixed centre outside the workspace") {
    require_world_error(with_line("goals:",
                                  "goals: {placement: clustered, count: 3, spread: 1, centres: "
                                  "[[-1, 1]]}"),
                        5, 62, "goals.centres[0]", "outside the workspace");
  }
  SECTION("an explicit goal outside the workspace") {
    // Repeated goals are legal (two deliveries at one point); a goal off the floor is not.
    require_world_error(
        with_line("goals:", "goals: {placement: explicit, positions: [[1, 1], [2, 2], [1, 101]]}"),
        5, 58, "goals.positions[2]", "point (1, 101) lies outside the workspace");
  }
  SECTION("explicit list and count disagree") {
    require_world_error(
        with_line("goals:", "goals: {placement: explicit, count: 3, positions: [[1, 1], [2, 2]]}"),
        5, 37, "goals.count", "expected 2 (the number of positions listed), got 3");
  }
  SECTION("spread with uniform placement") {
    require_world_error(with_line("robots:", "robots: {count: 4, spread: 3}"), 4, 20,
                        "robots.spread", "applies only when 'robots.placement' is clustered");
  }
  SECTION("positions with clustered placement") {
    require_world_error(with_line("goals:",
                                  "goals: {placement: clustered, count: 3, clusters: 1, spread: 1, "
                                  "positions: [[1, 1]]}"),
                        5, 65, "goals.positions",
                        "applies only when 'goals.placement' is explicit");
  }
  SECTION("clusters with explicit placement") {
    require_world_error(
        with_line("goals:", "goals: {placement: explicit, clusters: 2, positions: [[1, 1]]}"), 5,
        30, "goals.clusters", "is clustered");
  }
  SECTION("position with a uniform depot") {
    require_world_error(with_line("depot:", "depot: {placement: uniform, position: [1, 1]}"), 3, 29,
                        "depot.position", "applies only when 'depot.placement' is explicit");
  }
  SECTION("an unknown placement") {
    require_world_error(with_line("robots:", "robots: {placement: clusterd, count: 4}"), 4, 21,
                        "robots.placement", "did you mean 'clustered'");
  }
  SECTION("an unknown key") {
    require_world_error(with_line("speed:", "sped: 1.5"), 7, 1, "sped", "speed");
  }
  SECTION("an unknown nested key") {
    require_world_error(with_line("goals:", "goals: {count: 3, cluster: 2}"), 5, 19,
                        "goals.cluster", "clusters");
  }
  SECTION("a missing required key") {
    std::string yaml = kValid;
    yaml.erase(yaml.find("capacity: 3\n"), 12);
    try {
      load_text(yaml);
      FAIL("expected an InputError");
    } catch (const InputError& e) {
      REQUIRE(e.where().file == "inline.yaml");
      REQUIRE(e.where().key == "capacity");
      REQUIRE(e.where().line >= 1);
    }
  }
  SECTION("a point that is not [x, y]") {
    require_world_error(with_line("depot:", "depot: {position: [50]}"), 3, 19, "depot.position",
                        "");
  }
}

TEST_CASE("world yaml: operating limits load in every form", "[io][world][limits]") {
  const world::World plain = load_text(kValid);
  CHECK(plain.zones.mode == world::ZoneMode::kNone);
  CHECK(plain.range.min == kUnlimited);
  CHECK(plain.deadline == kUnlimited);

  CHECK(load_text(kValid + "zones: voronoi\n").zones.mode == world::ZoneMode::kVoronoi);
  const world::World grid = load_text(kValid + "zones: {grid: [3, 2]}\n");
  CHECK(grid.zones.mode == world::ZoneMode::kGrid);
  CHECK(grid.zones.cols == 3);
  CHECK(grid.zones.rows == 2);
  const world::World polygons =
      load_text(kValid +
                "zones:\n  - {polygon: [[0, 0], [50, 0], [50, 80], [0, 80]]}\n"
                "  - {polygon: [[100, 0], [100, 80], [50, 80], [50, 0]]}\n");  // clockwise
  REQUIRE(polygons.zones.polygons.size() == 2);
  CHECK_FALSE(polygons.zones.robots_listed);
  CHECK(geometry::signed_area2(polygons.zones.polygons[1].polygon) > 0.0);  // stored ccw

  const world::World fixed = load_text(kValid + "range: 250\ndeadline: 3600\n");
  CHECK(fixed.range.min == 250);
  CHECK(fixed.range.max == 250);
  CHECK(fixed.deadline == 3600);
  const world::World drawn = load_text(kValid + "range: {min: 200, max: 300}\n");
  CHECK(drawn.range.min == 200);
  CHECK(drawn.range.max == 300);
  const Scenario s = world::sample_scenario(drawn, 5);
  REQUIRE(s.range.size() == 4);
  for (double b : s.range) {
    CHECK(b >= 200);
    CHECK(b <= 300);
  }
  // Ranges are drawn after every point: the points are those of the world without them.
  const Scenario unlimited = world::sample_scenario(plain, 5);
  CHECK(s.goals == unlimited.goals);
  CHECK(s.robots == unlimited.robots);
}

TEST_CASE("world yaml: bad operating limits name file, line, column and key",
          "[io][world][limits]") {
  // kValid has 8 lines; each limit is appended as line 9.
  SECTION("a negative range") { require_world_error(kValid + "range: -5\n", 9, 8, "range", "> 0"); }
  SECTION("a non-numeric range") {
    require_world_error(kValid + "range: far\n", 9, 8, "range", "a number");
  }
  SECTION("max below min") {
    require_world_error(kValid + "range: {min: 500, max: 100}\n", 9, 24, "range.max", "max >= min");
  }
  SECTION("a deadline of 0") {
    require_world_error(kValid + "deadline: 0\n", 9, 11, "deadline", "> 0");
  }
  SECTION("overlapping zone polygons") {
    require_world_error(kValid +
                            "zones: [{polygon: [[0, 0], [60, 0], [60, 80], [0, 80]]}, "
                            "{polygon: [[50, 0], [100, 0], [100, 80], [50, 80]]}]\n",
                        9, 68, "zones[1].polygon", "overlaps zones[0]");
  }
  SECTION("a non-convex zone polygon") {
    require_world_error(
        kValid + "zones: [{polygon: [[0, 0], [100, 0], [50, 10], [100, 80], [0, 80]]}]\n", 9, 19,
        "zones[0].polygon", "convex");
  }
  SECTION("an explicit goal in no zone") {
    require_world_error(
        with_line("goals:", "goals: {placement: explicit, positions: [[10, 10], [90, 70]]}") +
            "zones: [{polygon: [[0, 0], [60, 0], [60, 80], [0, 80]], robots: [0, 1, 2, 3]}]\n",
        5, 52, "goals.positions[1]", "point (90, 70) lies in no zone");
  }
  SECTION("a drawn goal in no zone is the zones' fault, named with its seed and point") {
    // 30 goals drawn around 3 centres: some land outside the one strip of a zone.
    require_world_error(kValid + "zones: [{polygon: [[40, 0], [60, 0], [60, 80], [40, 80]]}]\n", 9,
                        8, "zones", "(seed 1): point (");
  }
  SECTION("a grid of 0 columns") {
    require_world_error(kValid + "zones: {grid: [0, 2]}\n", 9, 15, "zones.grid",
                        "two integers >= 1");
  }
  SECTION("an unknown zones word") {
    require_world_error(kValid + "zones: vornoi\n", 9, 8, "zones", "expected voronoi");
  }
  SECTION("a misspelt limit key") {
    require_world_error(kValid + "rnage: 100\n", 9, 1, "rnage", "did you mean 'range'");
  }
}

TEST_CASE("world yaml: every shipped world loads", "[io][world]") {
  const std::vector<std::string> expected = {
      "campus-couriers",    "capacity-constrained", "deadline-rush",
      "large-distribution", "large-warehouse",      "long-haul",
      "lorr-warehouse",     "medium-balanced",      "medium-high-capacity",
      "office-floor",       "order-picking",        "small-dense",
      "small-sparse",       "tight-battery",        "warehouse-movingai",
      "zoned-floors"};
  const auto files = shipped_world_files();
  std::vector<std::string> names;
  for (const std::string& file : files) {
    INFO(file);
    const world::World w = load_world_file(file);
    REQUIRE(w.source == file);
    REQUIRE(w.name == std::filesystem::path(file).stem().string());  // name matches file
    REQUIRE_FALSE(w.description.empty());
    names.push_back(w.name);
  }
  REQUIRE(names == expected);
}

TEST_CASE("world yaml: shipped worlds sample valid scenarios for 50 seeds",
          "[io][world][sampler]") {
  for (const std::string& file : shipped_world_files()) {
    const world::World w = load_world_file(file);
    // Worlds with walls: tests/planner/world/test_walled_worlds.cpp.
    if (world::has_obstacles(w)) continue;
    const auto ccw = geometry::counter_clockwise(w.workspace);
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(find_scenario_problems(s).empty());
      REQUIRE(s.world == w.name);
      REQUIRE(s.seed == seed);
      REQUIRE(s.goals.size() == static_cast<std::size_t>(w.goals.count));
      REQUIRE(s.robots.size() == static_cast<std::size_t>(world::robot_count(w)));
      std::set<std::pair<double, double>> seen;
      for (const Vec2& g : s.goals) {
        REQUIRE(geometry::convex_contains(ccw, g, 0.0));
        REQUIRE(seen.insert({g.x, g.y}).second);
      }
      for (const Vec2& r : s.robots) REQUIRE(geometry::convex_contains(ccw, r, 0.0));
      REQUIRE(s.has_depot == w.has_depot);
      if (s.has_depot) REQUIRE(geometry::convex_contains(ccw, s.depot, 0.0));
    }
  }
}

TEST_CASE("world yaml: capacity-constrained is medium-balanced with capacity 2", "[io][world]") {
  const std::string dir = std::string(RELAYFLEET_SOURCE_DIR) + "/worlds/";
  const world::World balanced = load_world_file(dir + "medium-balanced.yaml");
  const world::World constrained = load_world_file(dir + "capacity-constrained.yaml");
  REQUIRE(balanced.capacity == 4);
  REQUIRE(constrained.capacity == 2);
  for (std::uint64_t seed : {1ull, 77ull}) {
    const Scenario a = world::sample_scenario(balanced, seed);
    const Scenario b = world::sample_scenario(constrained, seed);
    REQUIRE(a.goals == b.goals);
    REQUIRE(a.robots == b.robots);
    REQUIRE(a.depot == b.depot);
  }
}

TEST_CASE("world yaml: a missing world file is an InputError naming it", "[io][world]") {
  try {
    load_world_file("/nonexistent/world.yaml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    REQUIRE_THAT(e.what(), Catch::Contains("/nonexistent/world.yaml"));
  }
}

}  // namespace relayfleet::io
