// Shortest paths on every obstacle world (docs/design.md §12): on the whole map, every path is
// clear of the grown obstacles, as long as the distance and never shorter than the straight
// line; on windows cut from the map, the distance matches the exact oracle of
// tests/support/path_oracle.hpp (which is cubic, so it cannot take a whole warehouse).

#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "tests/support/path_oracle.hpp"

using namespace relayfleet;

namespace {

Scenario world_scenario(const std::string& name) {
  return world::sample_scenario(
      io::load_world_file(std::string(RELAYFLEET_SOURCE_DIR "/worlds/") + name + ".yaml"), 1);
}

std::vector<Vec2> named_points(const Scenario& s) {
  std::vector<Vec2> p = s.goals;
  p.insert(p.end(), s.robots.begin(), s.robots.end());
  if (s.has_depot) p.push_back(s.depot);
  p.insert(p.end(), s.origins.begin(), s.origins.end());
  p.insert(p.end(), s.transfer_points.begin(), s.transfer_points.end());
  return p;
}

}  // namespace

TEST_CASE(
    "paths on the obstacle worlds: clear, as long as measured, never below the line, and "
    "exact on windows of the map",
    "[geometry][paths][worlds]") {
  for (const std::string name : {"warehouse-movingai", "lorr-warehouse", "office-floor"}) {
    INFO("world " << name);
    const Scenario s = world_scenario(name);
    const paths::Metric* metric = paths::metric_of(s);
    REQUIRE(metric != nullptr);
    const std::vector<Vec2> points = named_points(s);
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
    for (int i = 0; i < 40; ++i) {
      const Vec2 a = points[pick(rng)];
      const Vec2 b = points[pick(rng)];
      const double d = metric->distance(a, b);
      REQUIRE(std::isfinite(d));
      CHECK(d >= distance(a, b) - 1e-12);
      const auto path = metric->path(a, b);
      REQUIRE(path.size() >= 2);
      double length = 0.0;
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        length += distance(path[k], path[k + 1]);
        CHECK_FALSE(testing::oracle_blocked(metric->space().pieces(), path[k], path[k + 1]));
      }
      CHECK(length == Approx(d).margin(1e-6));
    }
    // Windows of 36 m x 24 m around three goals, with the obstacles wholly inside each.
    for (int w = 0; w < 3; ++w) {
      const Vec2 c = s.goals[pick(rng) % s.goals.size()];
      const std::vector<Vec2> window{
          {c.x - 18, c.y - 12}, {c.x + 18, c.y - 12}, {c.x + 18, c.y + 12}, {c.x - 18, c.y + 12}};
      std::vector<std::vector<Vec2>> inside;
      for (const auto& o : s.obstacles) {
        const auto box = geometry::bounding_box(o);
        if (box.lo.x > c.x - 18 && box.hi.x < c.x + 18 && box.lo.y > c.y - 12 &&
            box.hi.y < c.y + 12) {
          inside.push_back(o);
        }
      }
      const geometry::FreeSpace space(window, inside, s.robot_radius);
      const testing::Oracle oracle(space);
      std::vector<Vec2> free;
      std::uniform_real_distribution<double> ux(c.x - 18, c.x + 18), uy(c.y - 12, c.y + 12);
      while (free.size() < 16) {
        const Vec2 p{ux(rng), uy(rng)};
        bool ok = true;
        for (const auto& g : space.pieces()) ok = ok && !testing::oracle_inside(g.polygon, p);
        if (ok) free.push_back(p);
      }
      const paths::Metric local(space, std::vector<Vec2>(free.begin(), free.begin() + 8));
      INFO("window around (" << c.x << ", " << c.y << "), " << inside.size() << " obstacles");
      for (std::size_t i = 0; i + 1 < free.size(); i += 2) {
        CHECK(local.distance(free[i], free[i + 1]) ==
              Approx(oracle.shortest(free[i], free[i + 1])).margin(1e-6));
      }
    }
  }
}
