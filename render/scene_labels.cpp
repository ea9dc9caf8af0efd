// The map's labels and the marks that help read it (docs/renderer.md, "Labels"): robots' ids on
// tags in their colours, their loads, relay counts, robots' start triangles, the scale bar, and
// the shades that tell apart the robots of one zone.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "render/labels.hpp"
#include "render/scene_parts.hpp"
#include "render/text_metrics.hpp"

namespace relayfleet::render {

namespace {

// Shades of one zone's robots: lightness steps of at most kShadeStep, all of them within
// [kShadeMin, kShadeMax] so that none turns black or white.
constexpr double kShadeStep = 0.2;
constexpr double kShadeSpan = 0.56;
constexpr double kShadeMin = 0.2;
constexpr double kShadeMax = 0.85;
// The scale bar: as long as a round length up to this share of the map's width.
constexpr double kScaleShare = 0.25;
constexpr double kScaleWidth = 0.0022;  // the bar's stroke
constexpr double kScaleTick = 0.007;    // the end ticks' height

struct Hsl {
  double h = 0.0;  // [0, 1)
  double s = 0.0;
  double l = 0.0;
};

Hsl to_hsl(Rgba c) {
  const double r = c.r, g = c.g, b = c.b;
  const double hi = std::max({r, g, b});
  const double lo = std::min({r, g, b});
  Hsl out;
  out.l = 0.5 * (hi + lo);
  const double d = hi - lo;
  if (d <= 0.0) return out;
  out.s = out.l > 0.5 ? d / (2.0 - hi - lo) : d / (hi + lo);
  double h = hi == r   ? (g - b) / d + (g < b ? 6.0 : 0.0)
             : hi == g ? (b - r) / d + 2.0
                       : (r - g) / d + 4.0;
  out.h = h / 6.0;
  return out;
}

double hue_channel(double p, double q, double t) {
  if (t < 0.0) t += 1.0;
  if (t > 1.0) t -= 1.0;
  if (t < 1.0 / 6.0) return p + (q - p) * 6.0 * t;
  if (t < 0.5) return q;
  if (t < 2.0 / 3.0) return p + (q - p) * (2.0 / 3.0 - t) * 6.0;
  return p;
}

Rgba from_hsl(Hsl c, float alpha) {
  if (c.s <= 0.0) {
    const auto v = static_cast<float>(c.l);
    return {v, v, v, alpha};
  }
  const double q = c.l < 0.5 ? c.l * (1.0 + c.s) : c.l + c.s - c.l * c.s;
  const double p = 2.0 * c.l - q;
  return {static_cast<float>(hue_channel(p, q, c.h + 1.0 / 3.0)),
          static_cast<float>(hue_channel(p, q, c.h)),
          static_cast<float>(hue_channel(p, q, c.h - 1.0 / 3.0)), alpha};
}

// The largest 1, 2 or 5 x 10^k not above `limit` (> 0).
double round_length(double limit) {
  const double decade = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {5.0, 2.0}) {
    if (m * decade <= limit) return m * decade;
  }
  return decade;
}

std::string length_label(double metres) {
  char buf[32];
  if (metres >= 1000.0) {
    std::snprintf(buf, sizeof buf, "%g km", metres / 1000.0);
  } else {
    std::snprintf(buf, sizeof buf, "%g m", metres);
  }
  return buf;
}

ScreenBox shifted(const ScreenBox& b, Vec2 d) {
  return {b.x0 + d.x, b.y0 + d.y, b.x1 + d.x, b.y1 + d.y};
}

Vec2 centre_of(const ScreenBox& b) { return {0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)}; }

// The labelled marks (count > 0), those whose boxes overlap merged, transitively, into one
// with the sum of their counts (named by its lowest relay), largest sums first.
std::vector<RelayMark> merge_touching(const std::vector<RelayMark>& marks) {
  std::vector<RelayMark> busy;
  for (const RelayMark& m : marks) {
    if (m.count > 0) busy.push_back(m);
  }
  std::vector<int> root(busy.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t i = 0; i < busy.size(); ++i) {
    for (std::size_t j = i + 1; j < busy.size(); ++j) {
      if (!overlaps(busy[i].box, busy[j].box)) continue;
      const int a = find(static_cast<int>(i));
      const int b = find(static_cast<int>(j));
      root[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<RelayMark> groups;
  std::vector<int> slot(busy.size(), -1);  // per root: its group's index
  for (std::size_t i = 0; i < busy.size(); ++i) {
    const int top = find(static_cast<int>(i));
    if (slot[top] < 0) {
      slot[top] = static_cast<int>(groups.size());
      groups.push_back({busy[i].box, 0, busy[i].ref});
    }
    RelayMark& g = groups[slot[top]];
    g.box = merged(g.box, busy[i].box);
    g.count += busy[i].count;
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const RelayMark& a, const RelayMark& b) { return a.count > b.count; });
  return groups;
}

}  // namespace

Rgba shade(Rgba base, int i, int k) {
  if (k <= 1) return base;
  Hsl c = to_hsl(base);
  const double step = std::min(kShadeStep, kShadeSpan / (k - 1));
  const double span = step * (k - 1);
  // Centred on the base's lightness, moved inside [kShadeMin, kShadeMax].
  const double lo = std::clamp(c.l - 0.5 * span, kShadeMin, std::max(kShadeMin, kShadeMax - span));
  c.l = lo + step * i;
  return from_hsl(c, base.a);
}

void SceneBuilder::add_triangle(Vec2 c, double half, Rgba fill, int layer, int ref, Space space) {
  const double up = space == Space::kWorld ? 1.0 : -1.0;
  const double s = std::sqrt(3.0) / 2.0;
  const std::vector<Vec2> pts = {{c.x, c.y + up * half},
                                 {c.x - s * half, c.y - up * 0.5 * half},
                                 {c.x + s * half, c.y - up * 0.5 * half}};
  scene_.polygons.push_back({pts, fill, layer, ref, space});
  scene_.polylines.push_back({.points = pts,
                              .width = space == Space::kWorld ? metres(kOutline) : kOutline,
                              .color = palette::kInk,
                              .closed = true,
                              .layer = layer,
                              .ref = ref,
                              .space = space});
}

void SceneBuilder::add_starts(const std::vector<Vec2>& starts,
                              const std::vector<Rgba>& robot_colour) {
  for (std::size_t m = 0; m < starts.size(); ++m) {
    add_triangle(starts[m], metres(kStartHalf), robot_colour[m], kLayerStarts, static_cast<int>(m),
                 Space::kWorld);
  }
}

ScreenBox SceneBuilder::tag_box(const std::string& text) const {
  const TextItem item{.text = text,
                      .pos = {},
                      .size = kIdText,
                      .color = palette::kInk,
                      .h_align = HAlign::kCenter,
                      .v_align = VAlign::kMiddle,
                      .bold = true};
  const ScreenBox b = text_box(item, fit_);
  return {b.x0 - kTagPad, b.y0 - kTagPad, b.x1 + kTagPad, b.y1 + kTagPad};
}

void SceneBuilder::add_tag(const std::string& text, Vec2 centre, Rgba colour, int ref,
                           Space space) {
  // The text's box is not quite centred on its anchor (its descent, its strokes): the tag is
  // the box, and the text goes where its box lands on the tag.
  const ScreenBox local = tag_box(text);
  const Vec2 f = space == Space::kWorld ? fit_.to_frame(centre) : centre;
  const Vec2 off = centre_of(local);
  const ScreenBox b = shifted(local, f - off);
  const std::vector<Vec2> corners = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  std::vector<Vec2> pts;
  for (const Vec2 p : corners) pts.push_back(space == Space::kWorld ? to_world(p) : p);
  const int layer = space == Space::kWorld ? kLayerLabels : kLayerHud;
  scene_.polygons.push_back({pts, colour, layer, ref, space});
  scene_.polylines.push_back(
      {.points = pts,
       .width = space == Space::kWorld ? metres(0.7 * kOutline) : 0.7 * kOutline,
       .color = palette::kInk,
       .closed = true,
       .layer = layer,
       .ref = ref,
       .space = space});
  const Vec2 anchor = f - off;
  scene_.texts.push_back({.text = text,
                          .pos = space == Space::kWorld ? to_world(anchor) : anchor,
                          .size = kIdText,
                          .color = is_light(colour) ? palette::kInk : kWhite,
                          .h_align = HAlign::kCenter,
                          .v_align = VAlign::kMiddle,
                          .bold = true,
                          .layer = layer,
                          .ref = ref,
                          .space = space});
}

void SceneBuilder::add_scale_bar() {
  const geometry::Box box = geometry::bounding_box(scenario_.workspace);
  const double width = box.hi.x - box.lo.x;
  if (!(width > 0.0)) return;
  const double length = round_length(kScaleShare * width);
  const Vec2 start = fit_.to_frame(box.lo);
  const double y = start.y + 0.5 * (kMargin + kScaleStrip);
  const double x0 = start.x;
  const double x1 = x0 + length * fit_.scale;
  const double t = 0.5 * kScaleTick;
  scene_.polylines.push_back({.points = {{x0, y - t}, {x0, y}, {x1, y}, {x1, y - t}},
                              .width = kScaleWidth,
                              .color = palette::kInk,
                              .layer = kLayerHud,
                              .space = Space::kScreen});
  TextItem label{.text = length_label(length),
                 .pos = {x1 + 0.008, y - 0.5 * t},
                 .size = kSmallText,
                 .color = palette::kInk,
                 .v_align = VAlign::kMiddle};
  // The label's box, grown to hold the bar: map labels keep off both.
  const ScreenBox text = text_box(label, fit_);
  scene_.labels.push_back(text);
  scale_label_ =
      merged(text, {x0 - kScaleWidth, y - t - kScaleWidth, x1 + kScaleWidth, y + kScaleWidth});
  scene_.texts.push_back(std::move(label));
}

ScreenBox SceneBuilder::robot_box(Vec2 pos, double scale) const {
  const double r =
      kRobotRadius * scale + (scenario_.range.empty() ? 0.0 : kRingGap + kRingWidth);
  const Vec2 f = fit_.to_frame(pos);
  return {f.x - r, f.y - r, f.x + r, f.y + r};
}

void SceneBuilder::add_map_labels(const std::vector<Vec2>& pos, const std::vector<int>& load,
                                  const std::vector<Rgba>& fill, const std::vector<Rgba>& colour) {
  LabelPlacer placer(scene_.map_area);
  const bool scale = scale_label_.x1 > scale_label_.x0;
  if (scale) placer.reserve(scale_label_);
  // A robot's marker: its disc (sized by its kind), and its range ring where there is one.
  std::vector<double> disc_scale;
  kind_scales(robot_kinds(scenario_), scenario_.fleet_size(), &disc_scale);
  std::vector<ScreenBox> discs;
  for (std::size_t m = 0; m < pos.size(); ++m) {
    discs.push_back(robot_box(pos[m], disc_scale[m]));
    placer.add_marker(discs.back());
  }
  if (scenario_.has_depot) {
    const Vec2 depot = fit_.to_frame(scenario_.depot);
    placer.add_marker(
        {depot.x - kDepotHalf, depot.y - kDepotHalf, depot.x + kDepotHalf, depot.y + kDepotHalf});
  }
  for (const RelayMark& mark : relay_marks_) placer.add_marker(mark.box);
  place_loads(pos, load, fill, &placer);
  place_relay_counts(&placer);
  place_ids(discs, colour, &placer);
  // The scale bar's box was reserved first; add_scale_bar listed its label already.
  const std::vector<ScreenBox>& placed = placer.placed();
  scene_.labels.insert(scene_.labels.end(), placed.begin() + (scale ? 1 : 0), placed.end());
}

void SceneBuilder::place_loads(const std::vector<Vec2>& pos, const std::vector<int>& load,
                               const std::vector<Rgba>& fill, LabelPlacer* placer) {
  // On their discs: the robot drawn last (on top) wins where discs overlap.
  for (int m = static_cast<int>(pos.size()) - 1; m >= 0; --m) {
    if (load[m] <= 0) continue;
    TextItem text{.text = std::to_string(load[m]),
                  .pos = pos[m],
                  .size = kLoadText,
                  .color = is_light(fill[m]) ? palette::kInk : kWhite,
                  .h_align = HAlign::kCenter,
                  .v_align = VAlign::kMiddle,
                  .bold = true,
                  .layer = kLayerLabels,
                  .ref = m,
                  .space = Space::kWorld};
    if (placer->place({text_box(text, fit_)}) >= 0) scene_.texts.push_back(std::move(text));
  }
}

void SceneBuilder::place_relay_counts(LabelPlacer* placer) {
  for (const RelayMark& g : merge_touching(relay_marks_)) {
    TextItem text{.text = std::to_string(g.count),
                  .pos = {},
                  .size = kLabelText,
                  .color = palette::kInk,
                  .h_align = HAlign::kCenter,
                  .v_align = VAlign::kMiddle,
                  .halo = true,
                  .bold = true,
                  .layer = kLayerLabels,
                  .ref = g.ref,
                  .space = Space::kScreen};
    const ScreenBox local = text_box(text, fit_);  // round the frame's origin
    const std::vector<ScreenBox> candidates =
        candidates_around(g.box, local.x1 - local.x0, local.y1 - local.y0, kLabelGap);
    const int k = placer->place(candidates);
    if (k < 0) continue;
    text.pos = to_world(Vec2{candidates[k].x0, candidates[k].y0} - Vec2{local.x0, local.y0});
    text.space = Space::kWorld;
    scene_.texts.push_back(std::move(text));
  }
}

void SceneBuilder::place_ids(const std::vector<ScreenBox>& markers, const std::vector<Rgba>& colour,
                             LabelPlacer* placer) {
  // Beside the robot's marker, or one tag's height further out in a crowd.
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const std::string id = std::to_string(m);
    const ScreenBox local = tag_box(id);
    const double w = local.x1 - local.x0;
    const double h = local.y1 - local.y0;
    std::vector<ScreenBox> candidates = candidates_around(markers[m], w, h, kLabelGap);
    for (const ScreenBox& far : candidates_around(markers[m], w, h, kLabelGap + h)) {
      candidates.push_back(far);
    }
    const int k = placer->place(candidates);
    if (k < 0) continue;
    add_tag(id, to_world(centre_of(candidates[k])), colour[m], static_cast<int>(m), Space::kWorld);
  }
}

}  // namespace relayfleet::render
