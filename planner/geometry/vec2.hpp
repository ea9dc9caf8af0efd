#pragma once
// The plane's vocabulary (docs/design.md §2): a point or displacement, metres, and every vector,
// distance, segment and interpolation helper the modules use on it. Polygons are in
// planner/geometry/polygon.hpp, clipping in planner/geometry/clip.hpp.

#include <algorithm>
#include <cmath>

namespace relayfleet {

struct Vec2 {
  double x = 0.0;  // m
  double y = 0.0;  // m

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

/// a . b, m^2.
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the 3-D cross product, m^2: > 0 when b is counter-clockwise of a.
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// Orientation of b seen from o along o -> a: cross(a - o, b - o), m^2, twice the signed area
/// of the triangle o, a, b; > 0 when b lies left of the directed line o -> a.
constexpr double cross(Vec2 o, Vec2 a, Vec2 b) { return cross(a - o, b - o); }
/// v turned a quarter turn counter-clockwise; same length.
constexpr Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }

/// |a|, m, through std::hypot (no overflow or underflow in the squares).
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
/// |a - b|, m.
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
/// |a - b|^2, m^2: for comparing distances without a square root.
constexpr double squared_distance(Vec2 a, Vec2 b) { return dot(a - b, a - b); }
/// |a - b|, m, as sqrt(dx^2 + dy^2): std::hypot guards against overflow that metre-scale
/// coordinates never reach and costs several times more, which matters in the simulator's
/// per-step loop. Differs from distance() in the last bits, so each caller keeps to one.
inline double fast_distance(Vec2 a, Vec2 b) { return std::sqrt(squared_distance(a, b)); }
/// v scaled to length 1; the zero vector stays zero.
inline Vec2 normalized(Vec2 v) {
  const double n = norm(v);
  return n > 0.0 ? (1.0 / n) * v : Vec2{0.0, 0.0};
}

/// a + t (b - a): a at t = 0, b at t = 1 (t unitless, not clamped; t = 1 may differ from b in
/// the last bit).
constexpr Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + t * (b - a); }
constexpr double lerp(double a, double b, double t) { return a + t * (b - a); }

/// The parameter t in [0, 1] of the point of segment [a, b] nearest p: the projection of p on
/// the line, clamped to the segment; 0 when a == b.
inline double segment_parameter(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  return len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
}
/// The point of segment [a, b] nearest p, m: lerp(a, b, segment_parameter(p, a, b)).
inline Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  return lerp(a, b, segment_parameter(p, a, b));
}

}  // namespace relayfleet
