#include "render/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace relayfleet::render {

namespace {

// Half a pixel of padding round anti-aliased shapes: room for the soft edge of a box filter one
// pixel wide.
constexpr double kPad = 0.5;
// Mitres of polygon fringes are at most this many half-widths long (very sharp corners).
constexpr double kMaxMitre = 4.0;

// Drops points within a pixel of the last one kept and points on a straight run (within a
// quarter pixel): trails sampled at 2 Hz have thousands, and each point costs two triangles.
void simplify(std::vector<Vec2>* pts, std::vector<float>* alpha) {
  std::vector<Vec2>& p = *pts;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool last = i + 1 == p.size();
    if (kept > 0 && !last && distance(p[i], p[kept - 1]) < 1.0) continue;
    if (kept > 1 && !last) {
      const Vec2 d = normalized(p[i + 1] - p[kept - 1]);
      if (std::abs(cross(d, p[i] - p[kept - 1])) < 0.25 && dot(d, p[i] - p[kept - 1]) > 0.0 &&
          dot(d, p[i + 1] - p[i]) > 0.0) {
        continue;
      }
    }
    if (kept > 0 && distance(p[i], p[kept - 1]) < 1e-6) --kept;  // keep the later alpha
    p[kept] = p[i];
    (*alpha)[kept++] = (*alpha)[i];
  }
  p.resize(kept);
  alpha->resize(kept);
}

}  // namespace

void Tessellator::emit(Vec2 p, Rgba c, Vec2 uv, const Coverage& cov) {
  // Picture row 0 at NDC y = -1, which is the first row glReadPixels returns.
  out_.push_back({static_cast<float>(2.0 * p.x / width_ - 1.0),
                  static_cast<float>(2.0 * p.y / height_ - 1.0), c.r, c.g, c.b, c.a,
                  static_cast<float>(uv.x), static_cast<float>(uv.y), cov.u_lo, cov.u_hi, cov.v_lo,
                  cov.v_hi});
}

void Tessellator::solid_triangle(Vec2 a, Vec2 b, Vec2 c, Rgba colour) {
  const Coverage all;
  emit(a, colour, {0, 0}, all);
  emit(b, colour, {0, 0}, all);
  emit(c, colour, {0, 0}, all);
}

void Tessellator::solid_fan(Vec2 centre, double radius, int segments, Rgba colour) {
  Vec2 prev = centre + Vec2{radius, 0.0};
  for (int k = 1; k <= segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    const Vec2 next = centre + radius * Vec2{std::cos(a), std::sin(a)};
    solid_triangle(centre, prev, next, colour);
    prev = next;
  }
}

// A square round `centre` whose fragments measure their distance from it: the disc (lo = -hi)
// or ring (lo > 0) between radii lo and hi.
void Tessellator::radial_quad(Vec2 centre, double lo, double hi, Rgba colour) {
  const double s = hi + 2.0 * kPad;
  Coverage cov;
  cov.u_lo = static_cast<float>(lo);
  cov.u_hi = static_cast<float>(hi);
  cov.v_lo = 1.0F;  // v_lo > v_hi: radial
  cov.v_hi = -1.0F;
  const Vec2 corner[4] = {{-s, -s}, {s, -s}, {s, s}, {-s, s}};
  for (int k : {0, 1, 2, 0, 2, 3}) emit(centre + corner[k], colour, corner[k], cov);
}

void Tessellator::polygon(const std::vector<Vec2>& points, Rgba colour) {
  if (!analytic_) {
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      solid_triangle(points[0], points[i], points[i + 1], colour);
    }
    return;
  }
  std::vector<Vec2> p;
  p.reserve(points.size());
  for (Vec2 q : points) {
    if (p.empty() || distance(q, p.back()) > 1e-6) p.push_back(q);
  }
  while (p.size() > 1 && distance(p.front(), p.back()) <= 1e-6) p.pop_back();
  const std::size_t n = p.size();
  if (n < 3) return;
  double area2 = 0.0;
  double perimeter = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area2 += cross(p[i], p[(i + 1) % n]);
    perimeter += distance(p[i], p[(i + 1) % n]);
  }
  if (std::abs(area2) < 1e-9) return;
  const double side = area2 > 0.0 ? 1.0 : -1.0;  // outward normal of edge d is side * (d.y, -d.x)
  // Fringe half-width: half a pixel, less for a polygon under a pixel or two across (inradius
  // = 2 * area / perimeter) so its inset stays inside it.
  const double w = std::min(kPad, 0.5 * std::abs(area2) / perimeter);
  std::vector<Vec2> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = normalized(p[(i + 1) % n] - p[i]);
    normal[i] = side * Vec2{d.y, -d.x};
  }
  std::vector<Vec2> inset(n);
  std::vector<Vec2> outset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 n_prev = normal[(i + n - 1) % n];
    const Vec2 mitre = normalized(n_prev + normal[i]);
    const double cos_half = std::max(dot(mitre, normal[i]), 1.0 / kMaxMitre);
    inset[i] = p[i] - (w / cos_half) * mitre;
    outset[i] = p[i] + (w / cos_half) * mitre;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) solid_triangle(inset[0], inset[i], inset[i + 1], colour);
  // Each edge's fringe measures the distance out of its edge; full coverage half a pixel in.
  Coverage cov;
  cov.u_hi = 0.0F;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    auto at = [&](Vec2 q) { emit(q, colour, {dot(q - p[i], normal[i]), 0.0}, cov); };
    at(inset[i]);
    at(outset[i]);
    at(outset[j]);
    at(inset[i]);
    at(outset[j]);
    at(inset[j]);
  }
}

void Tessellator::triangles(const std::vector<Vec2>& points, const std::vector<int>& indices,
                            Rgba colour) {
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    solid_triangle(points[indices[i]], points[indices[i + 1]], points[indices[i + 2]], colour);
  }
}

void Tessellator::disc(Vec2 centre, double radius, double outline, Rgba fill, Rgba edge) {
  const double inner = outline > 0.0 ? std::max(radius - outline, 0.0) : radius;
  const bool draw_fill = fill.a > 0.0F;
  const bool draw_edge = outline > 0.0 && edge.a > 0.0F;
  if (analytic_) {
    if (draw_edge && fill.a >= 1.0F) {
      radial_quad(centre, -radius, radius, edge);  // an opaque fill covers the middle
      radial_quad(centre, -inner, inner, fill);
      return;
    }
    if (draw_fill) radial_quad(centre, -inner, inner, fill);
    if (draw_edge) radial_quad(centre, inner, radius, edge);
    return;
  }
  // As few segments as keep the chord within 0.15 px of the circle: small discs (goals) are
  // many, and llvmpipe's cost grows with the triangle count.
  const double chord = std::acos(std::clamp(1.0 - 0.15 / std::max(radius, 0.2), -1.0, 1.0));
  const int n = std::clamp(static_cast<int>(std::ceil(std::numbers::pi / chord)), 8, 96);
  if (draw_edge && fill.a >= 1.0F) {
    solid_fan(centre, radius, n, edge);
    solid_fan(centre, inner, n, fill);
    return;
  }
  if (draw_fill) solid_fan(centre, inner, n, fill);
  if (!draw_edge) return;
  Vec2 prev{1.0, 0.0};
  for (int k = 1; k <= n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    const Vec2 next{std::cos(a), std::sin(a)};
    const Vec2 o0 = centre + radius * prev;
    const Vec2 i0 = centre + inner * prev;
    const Vec2 o1 = centre + radius * next;
    const Vec2 i1 = centre + inner * next;
    solid_triangle(o0, i0, o1, edge);
    solid_triangle(i0, i1, o1, edge);
    prev = next;
  }
}

// One straight piece of a line from a to b; a_out and b_in are the offsets of its corners from
// a and b (mitres, or plain normals at round joins and ends), `half` + `pad` out of the line.
// With analytic coverage the fragments measure u across the line and v along it; open ends
// (caps) are padded and cut by v.
void Tessellator::segment(Vec2 a, Vec2 b, Vec2 a_out, Vec2 b_in, double half, double pad, Rgba ca,
                          Rgba cb, bool cap_a, bool cap_b) {
  const Vec2 d = normalized(b - a);
  const double length = distance(a, b);
  const Vec2 a_shift = cap_a ? -pad * d : Vec2{0.0, 0.0};
  const Vec2 b_shift = cap_b ? pad * d : Vec2{0.0, 0.0};
  const Vec2 corner[4] = {a + a_out + a_shift, a - a_out + a_shift, b + b_in + b_shift,
                          b - b_in + b_shift};
  Coverage cov;
  double v_origin = 0.0;  // v = distance along the line from here
  if (analytic_) {
    cov.u_lo = static_cast<float>(-half);
    cov.u_hi = static_cast<float>(half);
    if (cap_a) cov.v_lo = 0.0F;
    if (cap_b) {
      cov.v_hi = cap_a ? static_cast<float>(length) : 0.0F;
      if (!cap_a) v_origin = length;
    }
  }
  const Vec2 normal = perpendicular(d);
  auto at = [&](int k) {
    const Vec2 q = corner[k];
    const Vec2 uv = analytic_ ? Vec2{dot(q - a, normal), dot(q - a, d) - v_origin} : Vec2{0, 0};
    emit(q, k < 2 ? ca : cb, uv, cov);
  };
  for (int k : {0, 1, 2, 1, 3, 2}) at(k);
}

// A line of constant width. Where it turns by at most 120 degrees both segments meet at the
// mitre (at most 2 half-widths out); a sharper turn (a robot going back the way it came) gets
// a round join instead, since a capped mitre would stick out as a spike.
void Tessellator::polyline(std::vector<Vec2> pts, std::vector<float> alpha, bool closed,
                           double width, Rgba colour) {
  if (alpha.size() != pts.size()) alpha.assign(pts.size(), 1.0F);
  simplify(&pts, &alpha);
  if (closed && pts.size() > 2 && distance(pts.front(), pts.back()) < 1e-6) pts.pop_back();
  const std::size_t n = pts.size();
  if (n < 2) return;
  closed = closed && n > 2;
  const double half = 0.5 * width;
  const double pad = analytic_ ? kPad : 0.0;
  const double reach = half + pad;  // how far the geometry goes out of the line
  std::vector<Vec2> in(n);          // offset where the incoming segment ends
  std::vector<Vec2> out(n);         // offset where the outgoing segment starts
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 prev = pts[(i + n - 1) % n];
    const Vec2 next = pts[(i + 1) % n];
    const Vec2 n_in = perpendicular(normalized(closed || i > 0 ? pts[i] - prev : next - pts[i]));
    const Vec2 n_out =
        perpendicular(normalized(closed || i + 1 < n ? next - pts[i] : pts[i] - prev));
    const Vec2 mitre = normalized(n_in + n_out);
    const double cos_half = dot(mitre, n_in);
    if (cos_half >= 0.5) {
      in[i] = out[i] = (reach / cos_half) * mitre;
      continue;
    }
    in[i] = reach * n_in;
    out[i] = reach * n_out;
    Rgba c = colour;
    c.a *= alpha[i];
    disc(pts[i], half, 0.0, c, c);
  }
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    Rgba ci = colour;
    Rgba cj = colour;
    ci.a *= alpha[i];
    cj.a *= alpha[j];
    segment(pts[i], pts[j], out[i], in[j], half, pad, ci, cj, !closed && i == 0,
            !closed && j == n - 1);
  }
}

}  // namespace relayfleet::render
