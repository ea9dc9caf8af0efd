#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "planner/geometry/clip.hpp"
#include "planner/geometry/polygon.hpp"

using namespace relayfleet;
using namespace relayfleet::geometry;

namespace {

// The square [0, s]^2, counter-clockwise from the origin.
std::vector<Vec2> square(double s) { return {{0, 0}, {s, 0}, {s, s}, {0, s}}; }

void require_same(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    INFO("vertex " << k);
    CHECK(got[k].x == Approx(want[k].x).margin(1e-12));
    CHECK(got[k].y == Approx(want[k].y).margin(1e-12));
  }
}

struct Clipped {
  bool changed = false;
  std::vector<Vec2> polygon;
  std::vector<int> labels;
};

Clipped clip_labelled(const std::vector<Vec2>& polygon, const std::vector<int>& labels,
                      const HalfPlane& h, const ClipRule& rule, int cut_label) {
  Clipped c;
  c.changed = clip_half_plane(polygon, labels, h, rule, cut_label, c.polygon, c.labels);
  return c;
}

const ClipRule kInsideRule{0.0, OnLine::kInside};
const ClipRule kBoundaryRule{0.0, OnLine::kBoundary};

}  // namespace

TEST_CASE("clip: side_of and left_of measure from the origin along the normal", "[geometry]") {
  const HalfPlane x_below_1{{2, 0}, {1, 5}};
  CHECK(side_of(x_below_1, {0, 0}) == -2.0);  // |normal| = 2 times the distance
  CHECK(side_of(x_below_1, {1, -3}) == 0.0);
  CHECK(side_of({{0, 1}, {}, 3.0}, {7, 4}) == 1.0);  // y <= 3
  const HalfPlane left = left_of({0, 0}, {1, 0});    // y >= 0
  CHECK(side_of(left, {0.5, 1}) < 0.0);
  CHECK(side_of(left, {0.5, -1}) > 0.0);
  CHECK(side_of(left, {9, 0}) == 0.0);
}

TEST_CASE("clip: a square cut by one half-plane", "[geometry]") {
  // x <= 1 halves [0, 2]^2; the two cuts sit at the midpoints of the bottom and top edges.
  const HalfPlane h{{1, 0}, {1, 0}};
  for (const ClipRule& rule : {kInsideRule, kBoundaryRule}) {
    require_same(clip_half_plane(square(2), h, rule), {{0, 0}, {1, 0}, {1, 2}, {0, 2}});
  }
}

TEST_CASE("clip: a square cut by three half-planes against hand-computed vertices", "[geometry]") {
  // [0, 4]^2 with x <= 3, then y <= 3, then x + y >= 1.
  std::vector<Vec2> p = square(4);
  p = clip_half_plane(p, {{1, 0}, {3, 0}});
  require_same(p, {{0, 0}, {3, 0}, {3, 4}, {0, 4}});
  p = clip_half_plane(p, {{0, 1}, {0, 3}});
  require_same(p, {{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  p = clip_half_plane(p, {{-1, -1}, {1, 0}});
  require_same(p, {{1, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 1}});
  CHECK(0.5 * signed_area2(p) == Approx(8.5).epsilon(1e-14));
  // The same through the offset form: -x - y <= -1.
  const std::vector<Vec2> q = clip_half_plane(square(3), {{-1, -1}, {}, -1.0});
  require_same(q, {{1, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 1}});
}

TEST_CASE("clip: the tie rule decides whether a vertex on the line is cut against", "[geometry]") {
  // x + y <= 2 through the corners (2, 0) and (0, 2) of [0, 2]^2; (2, 2) lies outside.
  const HalfPlane h{{1, 1}, {1, 1}};
  const std::vector<int> labels = {10, 11, 12, 13};  // bottom, right, top, left
  SECTION("kBoundary: the corners on the line are the cut points, none repeats") {
    const Clipped c = clip_labelled(square(2), labels, h, kBoundaryRule, 99);
    CHECK(c.changed);
    require_same(c.polygon, {{0, 0}, {2, 0}, {0, 2}});
    // Bottom edge, then the new edge along the line, then the left edge.
    CHECK(c.labels == std::vector<int>{10, 99, 13});
  }
  SECTION("kInside: each edge leaving or entering is cut too, so both corners repeat exactly") {
    const Clipped c = clip_labelled(square(2), labels, h, kInsideRule, 99);
    CHECK(c.changed);
    REQUIRE(c.polygon.size() == 5);
    CHECK(c.polygon[1] == Vec2{2, 0});
    CHECK(c.polygon[2] == Vec2{2, 0});  // t = 0 on the right edge
    CHECK(c.polygon[3] == Vec2{0, 2});  // t = 1 on the top edge
    CHECK(c.polygon[4] == Vec2{0, 2});
    // The repeats carry the labels that, once merged (the kept vertex takes the dropped one's
    // outgoing label), give kBoundary's: 11 -> 99 at (2, 0), 12 -> 13 at (0, 2).
    CHECK(c.labels == std::vector<int>{10, 11, 99, 12, 13});
  }
  SECTION("both keep a polygon that touches the line from inside") {
    const HalfPlane touching{{1, 1}, {2, 2}};  // x + y <= 4: only (2, 2) on it
    for (const ClipRule& rule : {kInsideRule, kBoundaryRule}) {
      const Clipped c = clip_labelled(square(2), labels, touching, rule, 99);
      CHECK_FALSE(c.changed);
      CHECK(c.polygon.empty());  // left alone
    }
  }
}

TEST_CASE("clip: the tolerance widens the line into a band", "[geometry]") {
  const HalfPlane just_inside{{1, 0}, {2.0 - 1e-10, 0}};  // x <= 2 - 1e-10
  SECTION("a vertex within the tolerance counts as on the line") {
    for (const OnLine on_line : {OnLine::kInside, OnLine::kBoundary}) {
      require_same(clip_half_plane(square(2), just_inside, {1e-9, on_line}), square(2));
    }
  }
  SECTION("without it the square is cut") {
    const std::vector<Vec2> cut = clip_half_plane(square(2), just_inside, kBoundaryRule);
    CHECK(cut.size() == 4);
    CHECK(cut[1].x == Approx(2.0 - 1e-10).margin(1e-15));
    CHECK(cut[1].x < 2.0);
  }
  SECTION("kInside clamps the cut of an edge leaving the band onto the edge") {
    // (1, 0) lies inside the band of x + y <= 1 - 1e-12 (tolerance 1e-9 m): the cut of the edge
    // (1, 0) -> (1, 1) would fall below the edge; clamped, it is (1, 0) itself.
    const std::vector<Vec2> tri = {{0, 0}, {1, 0}, {1, 1}};
    const HalfPlane h{{1, 1}, {}, 1.0 - 1e-12};
    const std::vector<Vec2> c = clip_half_plane(tri, h, {1e-9, OnLine::kInside});
    REQUIRE(c.size() == 4);
    CHECK(c[1] == Vec2{1, 0});
    CHECK(c[2] == Vec2{1, 0});
    for (const Vec2 v : c) CHECK(v.x + v.y <= 1.0);
  }
}

TEST_CASE("clip: degenerate inputs", "[geometry]") {
  const HalfPlane x_below_1{{1, 0}, {1, 0}};
  SECTION("an empty polygon stays empty") {
    CHECK(clip_half_plane(std::vector<Vec2>{}, x_below_1).empty());
    CHECK(clip_convex({}, square(1)).empty());
  }
  SECTION("a polygon wholly outside vanishes") {
    const std::vector<Vec2> far = {{5, 0}, {6, 0}, {6, 1}};
    for (const ClipRule& rule : {kInsideRule, kBoundaryRule}) {
      std::vector<Vec2> out = {{9, 9}};
      std::vector<int> labels;
      CHECK(clip_half_plane(far, {}, x_below_1, rule, -1, out, labels));
      CHECK(out.empty());
    }
  }
  SECTION("a polygon on the line itself is kept whole") {
    const std::vector<Vec2> on = {{1, 0}, {1, 1}, {1, 2}};
    require_same(clip_half_plane(on, x_below_1, kBoundaryRule), on);
  }
  SECTION("a zero normal (a line through one point) keeps everything") {
    require_same(clip_half_plane(square(2), left_of({1, 1}, {1, 1})), square(2));
  }
  SECTION("a segment (no area) crossing the line is cut to its inside part") {
    const std::vector<Vec2> c = clip_half_plane(std::vector<Vec2>{{0, 0}, {2, 0}}, x_below_1);
    require_same(c, {{0, 0}, {1, 0}, {1, 0}});  // the closed loop crosses the line twice
  }
}

TEST_CASE("clip: convex intersections", "[geometry]") {
  const auto shifted = [](std::vector<Vec2> p, Vec2 d) {
    for (Vec2& v : p) v = v + d;
    return p;
  };
  SECTION("overlapping squares meet in a square") {
    const std::vector<Vec2> c = clip_convex(square(2), shifted(square(2), {1, 1}));
    require_same(c, {{2, 1}, {2, 2}, {1, 2}, {1, 1}});
  }
  SECTION("a polygon clipped by itself is itself") {
    require_same(clip_convex(square(2), square(2)), square(2));
  }
  SECTION("squares sharing an edge meet in that edge, of no area, with no repeated vertex") {
    const std::vector<Vec2> c = clip_convex(square(1), shifted(square(1), {1, 0}));
    require_same(c, {{1, 0}, {1, 1}});
    CHECK(signed_area2(c) == 0.0);
  }
  SECTION("disjoint squares do not meet") {
    CHECK(clip_convex(square(1), shifted(square(1), {3, 0})).empty());
  }
  SECTION("a clockwise subject keeps its orientation") {
    std::vector<Vec2> cw = square(2);
    std::reverse(cw.begin(), cw.end());
    const std::vector<Vec2> c = clip_convex(cw, shifted(square(2), {1, 1}));
    CHECK(0.5 * signed_area2(c) == Approx(-1.0));
  }
}
