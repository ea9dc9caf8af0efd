#include "planner/geometry/clip.hpp"

#include <algorithm>
#include <cassert>

namespace relayfleet::geometry {

double side_of(const HalfPlane& h, Vec2 x) { return dot(h.normal, x - h.origin) - h.offset; }

HalfPlane left_of(Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  // Outward normal of the left side: d turned clockwise. side = -cross(d, x - a).
  return {{d.y, -d.x}, a};
}

bool clip_half_plane(std::span<const Vec2> in, std::span<const int> in_labels, const HalfPlane& h,
                     const ClipRule& rule, int cut_label, std::vector<Vec2>& out,
                     std::vector<int>& out_labels) {
  assert(in_labels.empty() || in_labels.size() == in.size());
  const double eps = rule.tolerance > 0.0 ? rule.tolerance * norm(h.normal) : 0.0;
  const std::size_t n = in.size();
  bool any_out = false;
  for (std::size_t k = 0; k < n && !any_out; ++k) any_out = side_of(h, in[k]) > eps;
  if (!any_out) return false;

  const bool labelled = !in_labels.empty();
  out.clear();
  out_labels.clear();
  const auto emit = [&](Vec2 v, int label) {
    out.push_back(v);
    if (labelled) out_labels.push_back(label);
  };
  const bool boundary = rule.on_line == OnLine::kBoundary;
  const double first_side = side_of(h, in[0]);
  double side_k = first_side;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    const double side_k1 = k1 == 0 ? first_side : side_of(h, in[k1]);
    const int label_k = labelled ? in_labels[k] : -1;
    const bool in_k = side_k <= eps;
    const bool in_k1 = side_k1 <= eps;
    // kBoundary cuts only edges from strictly inside to strictly outside, or back.
    const bool cut = boundary ? (side_k < -eps && side_k1 > eps) || (side_k > eps && side_k1 < -eps)
                              : in_k != in_k1;
    if (in_k) {
      // A kept vertex whose edge leaves without a cut (kBoundary, on the line) starts the new
      // edge along the line.
      emit(in[k], !in_k1 && !cut ? cut_label : label_k);
    }
    if (cut) {
      // Clamped: a vertex within eps of the line counts as inside, which can push t past [0, 1].
      const double t = std::clamp(side_k / (side_k - side_k1), 0.0, 1.0);
      // Leaving the half-plane starts the new edge; entering it resumes the old edge k.
      emit(lerp(in[k], in[k1], t), in_k ? cut_label : label_k);
    }
    side_k = side_k1;
  }
  return true;
}

std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& polygon, const HalfPlane& h,
                                  const ClipRule& rule) {
  std::vector<Vec2> out;
  std::vector<int> no_labels;
  if (!clip_half_plane(polygon, {}, h, rule, -1, out, no_labels)) return polygon;
  return out;
}

std::vector<Vec2> clip_convex(const std::vector<Vec2>& subject, const std::vector<Vec2>& clip,
                              const ClipRule& rule) {
  std::vector<Vec2> out = subject;
  std::vector<Vec2> next;
  std::vector<int> no_labels;
  for (std::size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const HalfPlane h = left_of(clip[i], clip[(i + 1) % clip.size()]);
    if (clip_half_plane(out, {}, h, rule, -1, next, no_labels)) std::swap(out, next);
  }
  return out;
}

}  // namespace relayfleet::geometry
