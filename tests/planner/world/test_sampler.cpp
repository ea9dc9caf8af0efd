// Scenario sampling (planner/world/sampler.cpp, procedure in docs/worlds.md).
// Worlds are built in code here; the shipped YAML worlds are swept in test_world_yaml.cpp.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::world {
namespace {

std::vector<Vec2> rectangle(double width, double height) {
  return {{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}};
}

World uniform_world(double width, double height, int robots, int goals) {
  World w;
  w.name = "test-uniform";
  w.workspace = rectangle(width, height);
  w.depot.position = {width / 2, height / 2};
  w.robots.count = robots;
  w.goals.count = goals;
  w.capacity = 3;
  w.speed = 1.5;
  w.service_time = 2.0;
  return w;
}

World clustered_world() {
  World w;
  w.name = "test-clustered";
  w.workspace = {{0, 0}, {300, 0}, {400, 150}, {250, 300}, {20, 250}};  // convex pentagon
  w.depot.placement = Placement::kUniform;
  w.robots.placement = Placement::kClustered;
  w.robots.count = 12;
  w.robots.clusters = 2;
  w.robots.spread = 20.0;
  w.goals.placement = Placement::kClustered;
  w.goals.count = 150;
  w.goals.clusters = 4;
  w.goals.spread = 15.0;
  w.capacity = 4;
  return w;
}

void require_identical(const Scenario& a, const Scenario& b) {
  REQUIRE(a.workspace == b.workspace);
  REQUIRE(a.depot == b.depot);
  REQUIRE(a.robots == b.robots);  // Vec2 == compares x and y exactly
  REQUIRE(a.goals == b.goals);
  REQUIRE(a.capacity == b.capacity);
  REQUIRE(a.speed == b.speed);
  REQUIRE(a.service_time == b.service_time);
  REQUIRE(a.seed == b.seed);
  REQUIRE(a.world == b.world);
}

bool on_mm_grid(Vec2 p) { return round_to_mm(p) == p; }

double nearest(Vec2 p, const std::vector<Vec2>& centres) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& c : centres) best = std::min(best, distance(p, c));
  return best;
}

void require_valid(const Scenario& s) {
  const auto problems = find_scenario_problems(s);
  for (const auto& p : problems) INFO(p.key << ": " << p.message);
  REQUIRE(problems.empty());
  const auto ccw = geometry::counter_clockwise(s.workspace);
  std::set<std::pair<double, double>> goals;
  for (const Vec2& g : s.goals) {
    REQUIRE(geometry::convex_contains(ccw, g, 0.0));
    REQUIRE(goals.insert({g.x, g.y}).second);
  }
  for (const Vec2& r : s.robots) REQUIRE(geometry::convex_contains(ccw, r, 0.0));
  REQUIRE(geometry::convex_contains(ccw, s.depot, 0.0));
}

}  // namespace

TEST_CASE("sampler: uniform01 takes the top 53 bits of one engine output", "[world][sampler]") {
  std::mt19937_64 a(5489u);
  std::mt19937_64 b(5489u);
  const std::uint64_t x = b();
  REQUIRE(x == 14514284786278117030ull);  // the standard's first output for the default seed
  const double u = uniform01(a);
  REQUIRE(u == static_cast<double>(x >> 11) / 9007199254740992.0);
  for (int i = 0; i < 10000; ++i) {
    const double v = uniform01(a);
    REQUIRE(v >= 0.0);
    REQUIRE(v < 1.0);
  }
}

TEST_CASE("sampler: standard_normal2 has mean 0 and variance 1", "[world][sampler]") {
  std::mt19937_64 rng(7);
  const int n = 20000;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 z = standard_normal2(rng);
    sx += z.x, sy += z.y, sxx += z.x * z.x, syy += z.y * z.y, sxy += z.x * z.y;
  }
  REQUIRE(std::abs(sx / n) < 0.03);
  REQUIRE(std::abs(sy / n) < 0.03);
  REQUIRE(std::abs(sxx / n - 1.0) < 0.04);
  REQUIRE(std::abs(syy / n - 1.0) < 0.04);
  REQUIRE(std::abs(sxy / n) < 0.03);
}

TEST_CASE("sampler: same world and seed give the identical scenario", "[world][sampler]") {
  for (const World& w : {uniform_world(120, 80, 6, 50), clustered_world()}) {
    for (std::uint64_t seed : {0ull, 1ull, 42ull, 0xffffffffffffffffull}) {
      const Scenario a = sample_scenario(w, seed);
      const Scenario b = sample_scenario(w, seed);
      require_identical(a, b);
      REQUIRE(a.seed == seed);
      REQUIRE(a.world == w.name);
    }
  }
}

TEST_CASE("sampler: different seeds give different scenarios", "[world][sampler]") {
  const World w = clustered_world();
  const Scenario a = sample_scenario(w, 1);
  const Scenario b = sample_scenario(w, 2);
  REQUIRE(a.depot != b.depot);
  REQUIRE(a.robots != b.robots);
  REQUIRE(a.goals != b.goals);
  // Not just a shuffle or a shift of a few points: most goals differ.
  std::set<std::pair<double, double>> in_a;
  for (const Vec2& g : a.goals) in_a.insert({g.x, g.y});
  int shared = 0;
  for (const Vec2& g : b.goals) shared += static_cast<int>(in_a.count({g.x, g.y}));
  REQUIRE(shared < 5);
}

TEST_CASE("sampler: a rectangle world follows the documented draw order exactly",
          "[world][sampler]") {
  // Depot fixed, robots then goals uniform; the rectangle is its own bounding box, so every
  // draw is accepted and point i uses engine outputs 2i (x) and 2i+1 (y).
  const World w = uniform_world(250, 90, 5, 20);
  const Scenario s = sample_scenario(w, 1234);
  std::mt19937_64 rng(1234);
  auto next = [&](double extent) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::round(extent * u * 1000.0) / 1000.0;
  };
  for (const Vec2& r : s.robots) {
    const double x = next(250), y = next(90);
    REQUIRE(r == Vec2{x, y});
  }
  for (const Vec2& g : s.goals) {
    const double x = next(250), y = next(90);
    REQUIRE(g == Vec2{x, y});
  }
  REQUIRE(s.depot == Vec2{125, 45});
}

TEST_CASE("sampler: sites and sizes are drawn after every older key, as documented",
          "[world][sampler][general]") {
  // As the rectangle world above, then step 7 (one site index per package) and step 8 (one
  // size per package) from the engine outputs that follow the goals.
  World w = uniform_world(250, 90, 3, 12);
  w.origins.mode = OriginMode::kSites;
  w.origins.sites = {{1, 1}, {2, 2}, {3, 3}};
  w.sizes.min = 2;
  w.sizes.max = 5;
  w.capacity = 5;
  const Scenario s = sample_scenario(w, 77);
  const Scenario plain = sample_scenario(uniform_world(250, 90, 3, 12), 77);
  REQUIRE(s.robots == plain.robots);
  REQUIRE(s.goals == plain.goals);
  std::mt19937_64 rng(77);
  for (int i = 0; i < 2 * (3 + 12); ++i) rng();
  for (const Vec2& o : s.origins) {
    const auto k = std::min<std::size_t>(2, static_cast<std::size_t>(uniform01(rng) * 3.0));
    REQUIRE(o == w.origins.sites[k]);
  }
  REQUIRE(s.sizes.size() == 12);
  for (int q : s.sizes) REQUIRE(q == 2 + std::min(3, static_cast<int>(uniform01(rng) * 4.0)));
  REQUIRE(find_scenario_problems(s).empty());
}

TEST_CASE("sampler: fleet groups draw their starts in turn and keep their kinds",
          "[world][sampler][general]") {
  World w = uniform_world(200, 100, 0, 20);
  FleetGroup carts;
  carts.starts.count = 2;
  carts.capacity = 8;
  carts.speed = 3.0;
  carts.end.mode = EndMode::kPoint;
  carts.end.point = {0, 0};
  FleetGroup couriers;
  couriers.starts.placement = Placement::kClustered;
  couriers.starts.count = 5;
  couriers.starts.centres = {{150, 50}};
  couriers.starts.spread = 5.0;
  couriers.capacity = 2;
  couriers.speed = 1.5;
  w.fleet = {carts, couriers};
  REQUIRE(robot_count(w) == 7);
  const Scenario s = sample_scenario(w, 3);
  REQUIRE(find_scenario_problems(s).empty());
  REQUIRE(s.robots.size() == 7);
  REQUIRE(s.capacities == std::vector<int>{8, 8, 2, 2, 2, 2, 2});
  REQUIRE(s.speeds == std::vector<double>{3, 3, 1.5, 1.5, 1.5, 1.5, 1.5});
  REQUIRE(s.end_of(1) == Vec2{0, 0});
  REQUIRE_FALSE(s.end_of(2).has_value());
  for (std::size_t m = 2; m < 7; ++m) REQUIRE(distance(s.robots[m], {150, 50}) < 30.0);
  // The first group draws first: its starts are the robots of a world with two uniform robots.
  const Scenario two = sample_scenario(uniform_world(200, 100, 2, 0), 3);
  REQUIRE(s.robots[0] == two.robots[0]);
  REQUIRE(s.robots[1] == two.robots[1]);
  // A range on one group only says nothing of the others' robots: an error naming the fleet.
  w.fleet[0].range.min = w.fleet[0].range.max = 100.0;
  REQUIRE_THROWS_AS(sample_scenario(w, 3), InputError);
}

TEST_CASE("sampler: golden scenario for a pinned seed", "[world][sampler]") {
  // Changes only when the sampling procedure changes on purpose (then update docs/worlds.md).
  const Scenario s = sample_scenario(clustered_world(), 2024);
  REQUIRE(s.depot == Vec2{245.074, 238.415});
  REQUIRE(s.robots.front() == Vec2{131.272, 149.31});
  REQUIRE(s.goals.front() == Vec2{323.987, 156.359});
  REQUIRE(s.goals.back() == Vec2{232.744, 207.149});
}

TEST_CASE("sampler: sampled points are inside, on the millimetre grid and distinct",
          "[world][sampler]") {
  World w = clustered_world();
  w.workspace = {{0, 0}, {250, 0}, {100, 180}};  // triangle: half its bounding box is outside
  w.robots.placement = Placement::kUniform;
  w.goals.spread = 40.0;  // wide clusters: many draws land outside and are redrawn
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Scenario s = sample_scenario(w, seed);
    require_valid(s);
    REQUIRE(s.goals.size() == 150);
    REQUIRE(s.robots.size() == 12);
    REQUIRE(on_mm_grid(s.depot));
    for (const Vec2& p : s.goals) REQUIRE(on_mm_grid(p));
    for (const Vec2& p : s.robots) REQUIRE(on_mm_grid(p));
  }
}

TEST_CASE("sampler: duplicates are redrawn until the millimetre grid is full", "[world][sampler]") {
  // A 10 mm square holds 11 x 11 = 121 millimetre points.
  World w = uniform_world(0.01, 0.01, 1, 121);
  const Scenario s = sample_scenario(w, 5);
  require_valid(s);
  w.goals.count = 122;
  REQUIRE_THROWS_AS(sample_scenario(w, 5), InputError);
}

TEST_CASE("sampler: the workspace comes out counter-clockwise", "[world][sampler]") {
  World w = uniform_world(100, 50, 2, 5);
  w.workspace = {{0, 0}, {0, 50}, {100, 50}, {100, 0}};  // clockwise
  const Scenario s = sample_scenario(w, 3);
  REQUIRE(geometry::signed_area2(s.workspace) > 0.0);
  REQUIRE(s.capacity == 3);
  REQUIRE(s.speed == 1.5);
  REQUIRE(s.service_time == 2.0);
}

TEST_CASE("sampler: uniform placement is uniform over the workspace", "[world][sampler]") {
  const Scenario s = sample_scenario(uniform_world(200, 100, 1, 4000), 11);
  double sx = 0, sy = 0;
  int left = 0, bottom = 0;
  for (const Vec2& g : s.goals) {
    sx += g.x, sy += g.y;
    left += g.x < 100 ? 1 : 0;
    bottom += g.y < 50 ? 1 : 0;
  }
  const double n = static_cast<double>(s.goals.size());
  REQUIRE(std::abs(sx / n - 100.0) < 3.0);
  REQUIRE(std::abs(sy / n - 50.0) < 1.5);
  REQUIRE(std::abs(left / n - 0.5) < 0.04);
  REQUIRE(std::abs(bottom / n - 0.5) < 0.04);
}

TEST_CASE("sampler: clustered goals concentrate around their centres", "[world][sampler]") {
  World w = uniform_world(400, 400, 3, 600);
  const std::vector<Vec2> centres = {{80, 90}, {300, 120}, {200, 320}};
  const Scenario uniform = sample_scenario(w, 8);
  w.goals.placement = Placement::kClustered;
  w.goals.centres = centres;
  w.goals.spread = 8.0;
  const Scenario clustered = sample_scenario(w, 8);
  require_valid(clustered);

  double d_uniform = 0, d_clustered = 0;
  for (const Vec2& g : uniform.goals) d_uniform += nearest(g, centres);
  for (const Vec2& g : clustered.goals) d_clustered += nearest(g, centres);
  d_uniform /= static_cast<double>(uniform.goals.size());
  d_clustered /= static_cast<double>(clustered.goals.size());
  // E|N(0, s^2 I)| = s sqrt(pi/2) = 10.03 m for s = 8 m; uniform is near 90 m here.
  REQUIRE(d_clustered == Approx(8.0 * std::sqrt(M_PI / 2)).epsilon(0.1));
  REQUIRE(d_uniform > 5.0 * d_clustered);
}

TEST_CASE("sampler: one cluster has the requested mean and spread", "[world][sampler]") {
  World w = uniform_world(1000, 1000, 1, 3000);
  w.goals.placement = Placement::kClustered;
  w.goals.centres = {{400, 600}};
  w.goals.spread = 20.0;
  const Scenario s = sample_scenario(w, 99);
  double sx = 0, sy = 0, sxx = 0, syy = 0;
  for (const Vec2& g : s.goals) {
    const Vec2 d = g - Vec2{400, 600};
    sx += d.x, sy += d.y, sxx += d.x * d.x, syy += d.y * d.y;
  }
  const double n = static_cast<double>(s.goals.size());
  REQUIRE(std::abs(sx / n) < 1.5);
  REQUIRE(std::abs(sy / n) < 1.5);
  REQUIRE(std::sqrt(sxx / n) == Approx(20.0).epsilon(0.05));
  REQUIRE(std::sqrt(syy / n) == Approx(20.0).epsilon(0.05));
}

TEST_CASE("sampler: explicit positions are used as given and consume no draws",
          "[world][sampler]") {
  World w = uniform_world(100, 100, 0, 30);
  w.robots.placement = Placement::kExplicit;
  w.robots.positions = {{10.1234567, 20}, {90, 80}, {50, 50}};
  const Scenario a = sample_scenario(w, 17);
  REQUIRE(a.robots == w.robots.positions);  // not rounded

  w.robots.positions = {{1, 1}};
  const Scenario b = sample_scenario(w, 17);
  REQUIRE(b.robots == w.robots.positions);
  REQUIRE(a.goals == b.goals);  // the goals start from the same engine state

  w.goals.placement = Placement::kExplicit;
  w.goals.positions = {{5, 5}, {6, 5}, {99.5, 0}};
  const Scenario c = sample_scenario(w, 17);
  REQUIRE(c.goals == w.goals.positions);
  require_valid(c);
}

TEST_CASE("sampler: a uniform depot is drawn first, inside and on the grid", "[world][sampler]") {
  World w = uniform_world(300, 200, 4, 10);
  w.depot.placement = Placement::kUniform;
  std::set<std::pair<double, double>> depots;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Scenario s = sample_scenario(w, seed);
    require_valid(s);
    REQUIRE(on_mm_grid(s.depot));
    depots.insert({s.depot.x, s.depot.y});
    std::mt19937_64 rng(seed);
    const double x = std::round(300.0 * uniform01(rng) * 1000.0) / 1000.0;
    REQUIRE(s.depot.x == x);
  }
  REQUIRE(depots.size() == 20);
}

TEST_CASE("sampler: a distribution that cannot reach the workspace fails instead of looping",
          "[world][sampler]") {
  World w = uniform_world(10, 10, 2, 5);
  w.source = "far.yaml";
  w.goals.placement = Placement::kClustered;
  w.goals.centres = {{500, 500}};
  w.goals.spread = 1.0;
  try {
    sample_scenario(w, 1);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    REQUIRE(e.where().file == "far.yaml");
    REQUIRE(e.where().key == "goals");
    REQUIRE_THAT(e.what(), Catch::Contains("could not place point 0"));
  }
  w.goals.centres.clear();
  w.goals.clusters = 2;
  w.goals.spread = 1e7;  // centres inside, but almost every draw lands far outside
  REQUIRE_THROWS_AS(sample_scenario(w, 1), InputError);
}

TEST_CASE("sampler: unusable worlds throw InputError naming the world key", "[world][sampler]") {
  auto key_of = [](const World& w) {
    try {
      sample_scenario(w, 1);
    } catch (const InputError& e) {
      return e.where().key;
    }
    return std::string("(no error)");
  };
  const World good = uniform_world(100, 100, 3, 10);
  REQUIRE(key_of(good) == "(no error)");

  World w = good;
  w.workspace = {{0, 0}, {100, 100}, {100, 0}, {0, 100}};  // a bow tie: not simple
  REQUIRE(key_of(w) == "workspace");
  w = good;
  w.workspace = {{0, 0}, {100, 0}, {200, 0}};  // no area
  REQUIRE(key_of(w) == "workspace");
  w = good;
  w.goals.count = -1;
  REQUIRE(key_of(w) == "goals.count");
  w = good;
  w.robots.count = 0;
  REQUIRE(key_of(w) == "robots");
  w = good;
  w.goals.placement = Placement::kClustered;
  w.goals.spread = 0.0;
  REQUIRE(key_of(w) == "goals.spread");
  w.goals.spread = 5.0;
  w.goals.clusters = 0;
  REQUIRE(key_of(w) == "goals.clusters");
  w = good;
  w.goals.placement = Placement::kExplicit;
  w.goals.positions = {{1, 1}, {2, 2}, {1, 1}};  // repeated goals are legal
  REQUIRE(key_of(w) == "(no error)");
  w.goals.positions = {{1, 1}, {2, 2}, {1, 500}};
  REQUIRE(key_of(w) == "goals.positions[2]");
  w = good;
  w.robots.placement = Placement::kExplicit;
  w.robots.positions = {{1, 1}, {200, 2}};
  REQUIRE(key_of(w) == "robots.positions[1]");  // the world key the scenario's robots[1] came from
  w = good;
  w.depot.position = {-1, 50};
  REQUIRE(key_of(w) == "depot.position");
  w = good;
  w.capacity = 0;
  REQUIRE(key_of(w) == "capacity");
  w = good;
  w.speed = 0.0;
  REQUIRE(key_of(w) == "speed");
  w = good;
  w.service_time = -1.0;
  REQUIRE(key_of(w) == "service_time");
}

}  // namespace relayfleet::world
