#pragma once
// Internal to render/: turns the shapes of a Scene into one triangle list per frame for the
// drawer (draw.cpp), in pixel space (x right, y down) converted to normalised device coordinates.
//
// Anti-aliasing (docs/renderer.md): with `analytic` coverage every vertex carries a coordinate in
// pixels and the interval the shape covers along it; the fragment shader turns that into the share
// of the pixel the shape covers (a box filter one pixel wide), and the geometry is padded by half
// a pixel so the soft edge has room. Lines measure across and (at open ends) along themselves,
// discs and rings radially, convex polygons get a one-pixel fringe along their outer edges. This
// looks like 4x multisampling at a fraction of its cost on llvmpipe. Without it (multisampling
// on, or no anti-aliasing at all) the geometry is the exact outline and every coverage is 1.

#include <vector>

#include "render/scene.hpp"

namespace relayfleet::render {

/// One vertex of the frame's triangle list, as the shader in draw.cpp reads it.
struct GlVertex {
  float x, y;        // normalised device coordinates; y = -1 is the picture's top row
  float r, g, b, a;  // straight alpha
  float u, v;        // px: where this vertex lies in the shape's own coordinates
  float u_lo, u_hi;  // px: the interval the shape covers along u (radially when v_lo > v_hi)
  float v_lo, v_hi;  // px: the interval along v; v_lo > v_hi marks a disc or ring
};

/// Coverage intervals that never clip: a shape drawn with them is solid.
inline constexpr float kUnbounded = 1e9F;

class Tessellator {
 public:
  /// A width x height px frame; `analytic` selects the anti-aliased geometry (see above).
  Tessellator(int width, int height, bool analytic)
      : width_(width), height_(height), analytic_(analytic) {}

  std::vector<GlVertex>& vertices() { return out_; }
  void clear() { out_.clear(); }

  /// A convex polygon (either orientation) in one colour.
  void polygon(const std::vector<Vec2>& points, Rgba colour);
  /// The triangles `indices` (triples into `points`) filled in one colour, edges not
  /// anti-aliased (a polygon that is not convex, under its outline).
  void triangles(const std::vector<Vec2>& points, const std::vector<int>& indices, Rgba colour);
  /// A filled disc with an outline `outline` px wide drawn inside its radius (0 = none).
  void disc(Vec2 centre, double radius, double outline, Rgba fill, Rgba edge);
  /// A line `width` px wide through `pts`, its colour's alpha scaled by `alpha` per point
  /// (empty = 1); mitred joins, round ones where it turns by more than 120 degrees.
  void polyline(std::vector<Vec2> pts, std::vector<float> alpha, bool closed, double width,
                Rgba colour);

 private:
  struct Coverage {  // the coverage attributes shared by the vertices of one shape
    float u_lo = -kUnbounded, u_hi = kUnbounded, v_lo = -kUnbounded, v_hi = kUnbounded;
  };
  void emit(Vec2 p, Rgba c, Vec2 uv, const Coverage& cov);
  void solid_triangle(Vec2 a, Vec2 b, Vec2 c, Rgba colour);
  void solid_fan(Vec2 centre, double radius, int segments, Rgba colour);
  void radial_quad(Vec2 centre, double lo, double hi, Rgba colour);
  void segment(Vec2 a, Vec2 b, Vec2 a_out, Vec2 b_in, double half, double pad, Rgba ca, Rgba cb,
               bool cap_a, bool cap_b);

  int width_;
  int height_;
  bool analytic_;
  std::vector<GlVertex> out_;
};

}  // namespace relayfleet::render
