#include <catch2/catch.hpp>
#include <cmath>

#include "planner/geometry/vec2.hpp"

using namespace relayfleet;

TEST_CASE("vec2: products, orientation and distances", "[geometry]") {
  CHECK(dot({1, 2}, {3, -4}) == -5.0);
  CHECK(cross({1, 0}, {0, 1}) == 1.0);  // counter-clockwise
  CHECK(cross({0, 1}, {1, 0}) == -1.0);
  // Three points: twice the signed area of the triangle, > 0 when the third is on the left.
  CHECK(cross({1, 1}, {3, 1}, {1, 4}) == 6.0);
  CHECK(cross({1, 1}, {3, 1}, {2, -1}) == -4.0);
  CHECK(cross({0, 0}, {1, 1}, {2, 2}) == 0.0);
  CHECK(perpendicular({3, 1}) == Vec2{-1, 3});
  CHECK(distance({1, 1}, {4, 5}) == 5.0);
  CHECK(squared_distance({1, 1}, {4, 5}) == 25.0);
  CHECK(fast_distance({1, 1}, {4, 5}) == 5.0);
  CHECK(norm(normalized({0, -8})) == 1.0);
  CHECK(normalized({0, -8}) == Vec2{0, -1});
  CHECK(normalized({0, 0}) == Vec2{0, 0});
}

TEST_CASE("vec2: lerp runs from a at 0 to b at 1 and beyond", "[geometry]") {
  const Vec2 a{1, 2};
  const Vec2 b{5, -2};
  CHECK(lerp(a, b, 0.0) == a);
  CHECK(lerp(a, b, 1.0) == b);
  CHECK(lerp(a, b, 0.25) == Vec2{2, 1});
  CHECK(lerp(a, b, -1.0) == Vec2{-3, 6});  // not clamped
  CHECK(lerp(10.0, 20.0, 0.5) == 15.0);
}

TEST_CASE("vec2: closest point on a segment and its parameter", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{4, 0};
  SECTION("beside the segment: the foot of the perpendicular") {
    CHECK(segment_parameter({1, 3}, a, b) == 0.25);
    CHECK(closest_on_segment({1, 3}, a, b) == Vec2{1, 0});
    CHECK(closest_on_segment({1, -3}, a, b) == Vec2{1, 0});
  }
  SECTION("beyond either end: that end") {
    CHECK(segment_parameter({-2, 1}, a, b) == 0.0);
    CHECK(closest_on_segment({-2, 1}, a, b) == a);
    CHECK(segment_parameter({9, -1}, a, b) == 1.0);
    CHECK(closest_on_segment({9, -1}, a, b) == b);
  }
  SECTION("on the segment: the point itself") {
    CHECK(closest_on_segment({3, 0}, a, b) == Vec2{3, 0});
  }
  SECTION("a slanted segment, hand-computed") {
    // Segment (1, 1) -> (3, 5); (6, 0) projects at t = ((5, -1) . (2, 4)) / 20 = 0.3.
    CHECK(segment_parameter({6, 0}, {1, 1}, {3, 5}) == Approx(0.3).epsilon(1e-15));
    const Vec2 c = closest_on_segment({6, 0}, {1, 1}, {3, 5});
    CHECK(c.x == Approx(1.6).epsilon(1e-15));
    CHECK(c.y == Approx(2.2).epsilon(1e-15));
    CHECK(dot(Vec2{6, 0} - c, Vec2{2, 4}) == Approx(0.0).margin(1e-12));
  }
  SECTION("a segment of no length: its point, at t = 0") {
    CHECK(segment_parameter({5, 5}, {2, 3}, {2, 3}) == 0.0);
    CHECK(closest_on_segment({5, 5}, {2, 3}, {2, 3}) == Vec2{2, 3});
  }
}
