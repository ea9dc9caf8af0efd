#include <catch2/catch.hpp>
#include <cmath>

#include "planner/core/scenario.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using relayfleet::testing::hand_scenario;
using relayfleet::testing::rectangle;

namespace {

// Every problem's key, in order.
std::vector<std::string> problem_keys(const Scenario& s) {
  std::vector<std::string> keys;
  for (const auto& p : find_scenario_problems(s)) keys.push_back(p.key);
  return keys;
}

std::string message_of(const Scenario& s, const std::string& key) {
  for (const auto& p : find_scenario_problems(s)) {
    if (p.key == key) return p.message;
  }
  return "";
}

Scenario two_robots() {
  return hand_scenario(rectangle(10, 10), {5, 5}, {{1, 1}, {2, 2}, {3, 3}}, {{0, 0}, {9, 9}}, 2);
}

}  // namespace

TEST_CASE("the accessors give today's values without the general keys", "[scenario][general]") {
  const Scenario s = two_robots();
  for (int k = 0; k < s.packages(); ++k) {
    CHECK(s.origin_of(k) == s.depot);
    CHECK(s.size_of(k) == 1);
  }
  for (int m = 0; m < s.fleet_size(); ++m) {
    CHECK_FALSE(s.end_of(m).has_value());
    CHECK(s.capacity_of(m) == 2);
    CHECK(s.speed_of(m) == 1.5);
  }
  CHECK(find_features(s).empty());
}

TEST_CASE("the accessors read the general keys", "[scenario][general]") {
  Scenario s = two_robots();
  s.origins = {{5, 5}, {8, 1}, {5, 5}};
  s.sizes = {1, 3, 2};
  s.ends = {std::nullopt, Vec2{9, 0}};
  s.capacities = {2, 4};
  s.speeds = {1.5, 2.0};
  s.transfer_points = {{5, 0}, {5, 10}};
  REQUIRE(find_scenario_problems(s).empty());
  CHECK(s.origin_of(1) == Vec2{8, 1});
  CHECK(s.size_of(1) == 3);
  CHECK_FALSE(s.end_of(0).has_value());
  CHECK(s.end_of(1) == Vec2{9, 0});
  CHECK(s.capacity_of(1) == 4);
  CHECK(s.speed_of(1) == 2.0);

  const auto uses = find_features(s);
  REQUIRE(uses.size() == 6);
  CHECK(uses[0].feature == Feature::kOrigins);
  CHECK(uses[0].what == "package 1 starts at (8, 1)");
  CHECK(uses[1].feature == Feature::kSizes);
  CHECK(uses[1].what == "package 1 has size 3");
  CHECK(uses[2].feature == Feature::kEnds);
  CHECK(uses[2].what == "robot 1 must end at (9, 0)");
  CHECK(uses[3].feature == Feature::kRobotCapacity);
  CHECK(uses[3].what == "robot 1 carries 4 where the fleet's capacity is 2");
  CHECK(uses[4].feature == Feature::kRobotSpeed);
  CHECK(uses[4].what == "robot 1 drives at 2 m/s where the fleet's speed is 1.5 m/s");
  CHECK(uses[5].feature == Feature::kTransferPoints);
  CHECK(std::string(to_string(uses[5].feature)) == "transfer points");
}

TEST_CASE("general keys equal to today's values use no feature", "[scenario][general]") {
  Scenario s = two_robots();
  s.origins = {s.depot, s.depot, s.depot};
  s.sizes = {1, 1, 1};
  s.ends = {std::nullopt, std::nullopt};
  s.capacities = {2, 2};
  s.speeds = {1.5, 1.5};
  REQUIRE(find_scenario_problems(s).empty());
  CHECK(find_features(s).empty());
  // Without a depot, origins are a feature even where they all coincide.
  s.has_depot = false;
  REQUIRE(find_scenario_problems(s).empty());
  const auto uses = find_features(s);
  REQUIRE(uses.size() == 2);
  CHECK(uses[0].feature == Feature::kOrigins);
  CHECK(uses[0].what == "package 0 starts at (5, 5)");
  CHECK(uses[1].feature == Feature::kNoDepot);
}

TEST_CASE("each kind of bad general key is named by its key", "[scenario][general]") {
  const Scenario good = two_robots();
  Scenario s = good;
  s.origins = {{1, 1}};
  CHECK(problem_keys(s) == std::vector<std::string>{"origins"});
  CHECK(message_of(s, "origins") == "expected one entry per package (3), got a list of 1");
  s.origins = {{1, 1}, {11, 1}, {1, 1}};
  CHECK(problem_keys(s) == std::vector<std::string>{"origins[1]"});
  s = good;
  s.has_depot = false;
  CHECK(problem_keys(s) == std::vector<std::string>{"depot"});
  s = good;
  s.has_depot = false;
  s.depot = {50, 50};  // ignored without a depot
  s.origins = {{1, 1}, {1, 1}, {1, 1}};
  CHECK(find_scenario_problems(s).empty());
  s = good;
  s.sizes = {1, 0, 1};
  CHECK(problem_keys(s) == std::vector<std::string>{"sizes[1]"});
  s.sizes = {1, 3, 1};
  CHECK(problem_keys(s) == std::vector<std::string>{"sizes[1]"});
  CHECK(message_of(s, "sizes[1]") ==
        "package 1 has size 3, more than any robot carries (at most 2)");
  s.capacities = {2, 3};  // one robot that can carry it is enough
  CHECK(find_scenario_problems(s).empty());
  s.capacities = {2, 0};
  CHECK(problem_keys(s) == std::vector<std::string>{"capacity[1]", "sizes[1]"});
  s = good;
  s.capacities = {2, 2, 2};
  CHECK(problem_keys(s) == std::vector<std::string>{"capacity"});
  s = good;
  s.speeds = {1.5, NAN};
  CHECK(problem_keys(s) == std::vector<std::string>{"speed[1]"});
  s.speeds = {1.5};
  CHECK(problem_keys(s) == std::vector<std::string>{"speed"});
  s = good;
  s.ends = {std::nullopt, Vec2{-1, 0}};
  CHECK(problem_keys(s) == std::vector<std::string>{"ends[1]"});
  s.ends = {std::nullopt};
  CHECK(problem_keys(s) == std::vector<std::string>{"ends"});
  s = good;
  s.transfer_points = {{5, 5}, {5, 12}};
  CHECK(problem_keys(s) == std::vector<std::string>{"transfer_points[1]"});
}

