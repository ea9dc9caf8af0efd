// Shortest paths around obstacles (docs/design.md §12), checked against the test oracle of
// tests/support/path_oracle.hpp.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "planner/geometry/free_space.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/geometry/polygon.hpp"
#include "tests/support/path_oracle.hpp"

namespace relayfleet {
namespace {

using Poly = std::vector<Vec2>;
using testing::Oracle;
using testing::oracle_blocked;
using testing::oracle_inside;

Poly rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Vec2 free_point(const geometry::FreeSpace& space, std::mt19937_64& rng) {
  const auto box = geometry::bounding_box(space.workspace());
  std::uniform_real_distribution<double> ux(box.lo.x, box.hi.x), uy(box.lo.y, box.hi.y);
  for (;;) {
    const Vec2 p{ux(rng), uy(rng)};
    bool in = geometry::polygon_contains(space.workspace(), p, 0.0);
    for (const auto& g : space.pieces()) in = in && !oracle_inside(g.polygon, p);
    if (in) return p;
  }
}

// Checks distance and path on `pairs` random point pairs of one world.
void check_world(const Poly& workspace, const std::vector<Poly>& obstacles, double radius,
                 std::uint64_t seed, int pairs) {
  const geometry::FreeSpace space(workspace, obstacles, radius);
  const Oracle oracle(space);
  std::mt19937_64 rng(seed);
  std::vector<Vec2> points;
  for (int i = 0; i < 2 * pairs; ++i) points.push_back(free_point(space, rng));
  // Half the points go into the metric's table, half are joined on demand.
  const paths::Metric metric(space, std::vector<Vec2>(points.begin(), points.begin() + pairs));
  for (int i = 0; i < 2 * pairs; i += 2) {
    const Vec2 a = points[static_cast<std::size_t>(i)];
    const Vec2 b = points[static_cast<std::size_t>(i + 1)];
    const double expected = oracle.shortest(a, b);
    const double got = metric.distance(a, b);
    INFO("seed " << seed << " pair " << i << " a (" << a.x << ", " << a.y << ") b (" << b.x << ", "
                 << b.y << ")");
    CHECK(got == Approx(expected).margin(1e-6));
    CHECK(got >= distance(a, b) - 1e-12);
    CHECK(metric.distance(b, a) == Approx(got).margin(1e-9));
    const auto path = metric.path(a, b);
    REQUIRE(path.size() >= 2);
    CHECK(path.front() == a);
    CHECK(path.back() == b);
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      length += distance(path[k], path[k + 1]);
      CHECK_FALSE(oracle_blocked(space.pieces(), path[k], path[k + 1]));
      CHECK(space.clear(path[k], path[k + 1]));
    }
    CHECK(length == Approx(got).margin(1e-6));
  }
  // Pairs within the table.
  for (int i = 0; i + 1 < pairs; i += 3) {
    const Vec2 a = points[static_cast<std::size_t>(i)];
    const Vec2 b = points[static_cast<std::size_t>(i + 1)];
    CHECK(metric.distance(a, b) == Approx(oracle.shortest(a, b)).margin(1e-6));
  }
}

}  // namespace

TEST_CASE("simple polygons: crossings refused, L shapes contained, pieces and hull",
          "[geometry][paths]") {
  CHECK(geometry::simplicity_problem(rect(0, 0, 2, 1)).empty());
  const Poly bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  CHECK_THAT(geometry::simplicity_problem(bowtie), Catch::Contains("cross"));
  const Poly l_shape{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
  CHECK(geometry::simplicity_problem(l_shape).empty());
  CHECK(geometry::polygon_contains(l_shape, {0.5, 3.0}));
  CHECK_FALSE(geometry::polygon_contains(l_shape, {3.0, 3.0}));
  CHECK(geometry::polygon_contains(l_shape, {4.0, 0.5}));  // on the boundary
  const auto pieces = geometry::convex_pieces(l_shape);
  double area = 0.0;
  for (const auto& p : pieces) {
    CHECK(geometry::is_convex(p));
    area += geometry::signed_area2(p);
  }
  CHECK(area == Approx(geometry::signed_area2(l_shape)));
  CHECK(geometry::convex_hull(l_shape).size() == 5);
}

TEST_CASE("free space: a point in a grown obstacle names it, a segment through it is blocked",
          "[geometry][paths]") {
  const geometry::FreeSpace space(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)}, 0.3);
  CHECK(space.blocking({5, 5}) == 0);
  CHECK(space.blocking({3.8, 5}) == 0);  // within radius + skin of the square
  CHECK(space.blocking({3.5, 5}) == -1);
  CHECK(space.blocking({11, 5}) == geometry::kOutside);
  const auto c = space.crossing({1, 5}, {9, 5});
  REQUIRE(c.has_value());
  CHECK(c->obstacle == 0);
  CHECK(space.blocking(c->point) == 0);
  CHECK(space.clear({1, 1}, {9, 1}));
  // The L-shaped workspace's missing corner is outside.
  const Poly l_shape{{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}};
  const geometry::FreeSpace l(l_shape, {}, 0.0);
  CHECK(l.blocking({8, 8}) == geometry::kOutside);
  CHECK_FALSE(l.clear({2, 8}, {8, 2}));
  CHECK(l.clear({2, 2}, {8, 2}));
}

TEST_CASE("paths: around one square the metric matches the oracle", "[geometry][paths]") {
  const geometry::FreeSpace space(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)}, 0.3);
  const paths::Metric metric(space, {});
  const double d = metric.distance({2, 5}, {8, 5});
  CHECK(d > 6.0);
  const Oracle oracle(space);
  CHECK(d == Approx(oracle.shortest({2, 5}, {8, 5})).margin(1e-9));
  CHECK(metric.path({2, 5}, {8, 5}).size() >= 3);
  CHECK(metric.distance({1, 1}, {9, 1}) == Approx(8.0));
}

TEST_CASE("paths: random worlds of rectangles, triangles and L walls match the oracle",
          "[geometry][paths]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed * 7919);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Poly> obstacles;
    for (int k = 0; k < 6; ++k) {
      const double x = 2 + 26 * u(rng);
      const double y = 2 + 16 * u(rng);
      if (k % 3 == 0) {
        obstacles.push_back(rect(x, y, x + 1 + 4 * u(rng), y + 0.5 + 3 * u(rng)));
      } else if (k % 3 == 1) {
        obstacles.push_back({{x, y}, {x + 3, y + 0.5}, {x + 1, y + 3}});
      } else {
        obstacles.push_back({{x, y},
                             {x + 4, y},
                             {x + 4, y + 0.6},
                             {x + 0.6, y + 0.6},
                             {x + 0.6, y + 4},
                             {x, y + 4}});  // an L wall, not convex
      }
    }
    check_world(rect(0, 0, 32, 22), obstacles, 0.25, seed, 12);
  }
}

TEST_CASE("paths: an L-shaped workspace with shelves matches the oracle", "[geometry][paths]") {
  const Poly l_shape{{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 30}, {0, 30}};
  std::vector<Poly> shelves;
  for (int i = 0; i < 4; ++i) shelves.push_back(rect(12.0 + 4 * i, 3, 13.0 + 4 * i, 8));
  for (int i = 0; i < 4; ++i) shelves.push_back(rect(2, 12.0 + 4 * i, 8, 13.0 + 4 * i));
  for (std::uint64_t seed = 11; seed <= 13; ++seed) check_world(l_shape, shelves, 0.3, seed, 14);
}

TEST_CASE("paths: a scenario without obstacles measures straight lines", "[geometry][paths]") {
  Scenario s;
  s.workspace = rect(0, 0, 10, 10);
  CHECK(paths::metric_of(s) == nullptr);
  CHECK(paths::travel_distance(s, {1, 1}, {4, 5}) == Approx(5.0));
  s.obstacles = {rect(2, 0, 3, 8)};
  s.robot_radius = 0.2;
  const paths::Metric* m = paths::metric_of(s);
  REQUIRE(m != nullptr);
  CHECK(paths::metric_of(s) == m);                          // built once
  CHECK(paths::travel_distance(s, {1, 1}, {4, 1}) > 14.0);  // over the wall, 8 m high
  const auto w = m->path({1, 1}, {4, 1});  // the start, at least two corners, the end
  CHECK(w.size() >= 4);
  CHECK(w.back() == Vec2{4, 1});
}

}  // namespace relayfleet
