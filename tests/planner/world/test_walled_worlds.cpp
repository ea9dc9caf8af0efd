// The shipped worlds with walls and shelves (docs/worlds.md §6): every sampled point lies in
// free space, shelf faces are free cells beside a shelf, and a seed gives the same bytes.

#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/geometry/free_space.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/free_points.hpp"
#include "planner/world/world.hpp"
#include "tests/support/scenarios.hpp"

namespace relayfleet::world {
namespace {

// Every point of the scenario a robot's centre must reach, with its name.
std::vector<std::pair<std::string, Vec2>> points_of(const Scenario& s) {
  std::vector<std::pair<std::string, Vec2>> points;
  if (s.has_depot) points.emplace_back("depot", s.depot);
  for (std::size_t i = 0; i < s.goals.size(); ++i) points.emplace_back("goal", s.goals[i]);
  for (std::size_t i = 0; i < s.robots.size(); ++i) points.emplace_back("robot", s.robots[i]);
  for (std::size_t i = 0; i < s.origins.size(); ++i) points.emplace_back("origin", s.origins[i]);
  for (const Vec2& p : s.transfer_points) points.emplace_back("transfer point", p);
  return points;
}

// True when p is the centre of a free cell of side `cell` with a blocked cell beside it (one of
// the obstacles' rectangles holds the neighbouring centre).
bool beside_a_shelf(const Scenario& s, Vec2 p) {
  const double c = s.map_cell;
  for (const Vec2 step : {Vec2{c, 0}, Vec2{-c, 0}, Vec2{0, c}, Vec2{0, -c}}) {
    const Vec2 q = p + step;
    for (const std::vector<Vec2>& o : s.obstacles) {
      if (q.x > o[0].x && q.x < o[2].x && q.y > o[0].y && q.y < o[2].y) return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("walled worlds: the shipped ones sample every point in free space",
          "[world][sampler][obstacles]") {
  const std::vector<std::string> files = testing::walled_world_files();
  std::set<std::string> names;
  for (const std::string& file : files) names.insert(io::load_world_file(file).name);
  CHECK(names == std::set<std::string>{"lorr-warehouse", "office-floor", "warehouse-movingai"});
  for (const std::string& file : files) {
    const World w = io::load_world_file(file);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = io::sample_world_file(file, w, seed);
      REQUIRE(find_scenario_problems(s).empty());
      REQUIRE(s.obstacles == w.obstacles);
      REQUIRE(s.robot_radius == w.robot_radius);
      const auto space = free_space_of(s.workspace, s.obstacles, s.robot_radius);
      REQUIRE(space != nullptr);
      for (const auto& [what, p] : points_of(s)) {
        INFO(what << " " << p.x << ", " << p.y);
        REQUIRE(space->contains(p));
      }
      std::set<std::pair<double, double>> seen;
      for (const Vec2& g : s.goals) REQUIRE(seen.insert({g.x, g.y}).second);
      if (w.goals.placement == Placement::kShelfFaces) {
        for (const Vec2& g : s.goals) {
          INFO("goal " << g.x << ", " << g.y);
          REQUIRE(beside_a_shelf(s, g));
        }
      }
    }
  }
}

TEST_CASE("walled worlds: the same seed gives the same bytes, another seed other points",
          "[world][sampler][obstacles]") {
  for (const std::string& file : testing::walled_world_files()) {
    INFO(file);
    const World w = io::load_world_file(file);
    const std::string a = io::scenario_to_json(io::sample_world_file(file, w, 7));
    const std::string b =
        io::scenario_to_json(io::sample_world_file(file, io::load_world_file(file), 7));
    CHECK(a == b);
    CHECK(a != io::scenario_to_json(io::sample_world_file(file, w, 8)));
    CHECK_THAT(a, Catch::Contains("\"version\": 4"));
  }
}

}  // namespace relayfleet::world
