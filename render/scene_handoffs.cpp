// Handoffs in the draw list (docs/renderer.md): packages waiting at a point as a stack, the ring
// and link line of each deposit and pickup, the still's highlighted chain and the legend rows
// that explain them. Drawn only for runs that hand packages over.

#include <algorithm>
#include <cmath>

#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

constexpr float kPulseDarken = 0.25F;  // like trails: light robot colours still show on a tint
constexpr float kEdgeAlpha = 0.7F;     // the chain's dark outer edge
constexpr double kPulseGrowth = 1.6;   // the ring widens from 1.3 to 1.3 + this times the diamond

}  // namespace

double relay_half(int throughput, int busiest) {
  if (throughput <= 0 || busiest <= 0) return kRelayHalf;
  const double share = static_cast<double>(throughput) / static_cast<double>(busiest);
  return kRelayHalf * (1.0 + kRelayGrowth * std::sqrt(std::min(share, 1.0)));
}

void SceneBuilder::add_stack(Vec2 base, const std::vector<Rgba>& colours, double scale, int layer,
                             int ref, Space space) {
  const double unit = space == Space::kWorld ? metres(1.0) : 1.0;
  const double up = space == Space::kWorld ? unit : -unit;  // world y points up, screen y down
  const double half = kStackHalf * scale * unit;
  const double pitch = kStackPitch * scale;
  const int n = std::min(static_cast<int>(colours.size()), kStackMax);
  for (int i = 0; i < n; ++i) {
    // Two wide, bottom row first: the left square of a row is the earlier deposit.
    const double x = base.x + (i % 2 == 0 ? -0.5 : 0.5) * pitch * unit;
    const double y = base.y + up * (0.003 * scale + kStackHalf * scale + (i / 2) * pitch);
    const std::vector<Vec2> square = {
        {x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}};
    scene_.polygons.push_back({square, colours[i], layer, ref, space});
    scene_.polylines.push_back({.points = square,
                                .width = 0.7 * kOutline * unit,
                                .color = palette::kInk,
                                .closed = true,
                                .layer = layer,
                                .ref = ref,
                                .space = space});
  }
}

void SceneBuilder::add_handoff_pulse(Vec2 point, double half, Vec2 robot, Rgba colour,
                                     double strength, int ref) {
  const float s = static_cast<float>(std::clamp(strength, 0.0, 1.0));
  const Rgba ink = darker(colour, kPulseDarken);
  scene_.discs.push_back({.center = point,
                          .radius = metres(half * (1.3 + kPulseGrowth * (1.0 - s))),
                          .fill = with_alpha(ink, 0.0F),
                          .outline_width = metres(kPulseWidth),
                          .outline = with_alpha(ink, 0.95F * s),
                          .layer = kLayerHandoffs,
                          .ref = ref});
  // While the robot is still on the point there is no line to draw.
  if (distance(point, robot) <= metres(half)) return;
  scene_.polylines.push_back({.points = {point, robot},
                              .width = metres(kLinkWidth),
                              .color = with_alpha(ink, 0.85F * s),
                              .layer = kLayerHandoffLinks,
                              .ref = ref});
}

void SceneBuilder::add_chain(const PackageChain& chain, const std::vector<Rgba>& robot_colour) {
  if (chain.legs.empty()) return;
  const int n = static_cast<int>(chain.legs.size());
  // Casings under every leg first (a dark edge, then white), so that the legs stand out from
  // the robots' paths in the same colours and meet cleanly at the handoff points.
  const double casing[3] = {kChainWidth + 2.0 * (kChainCasing + kChainEdge),
                            kChainWidth + 2.0 * kChainCasing, kChainWidth};
  for (int pass = 0; pass < 3; ++pass) {
    for (int i = 0; i < n; ++i) {
      const ChainLeg& leg = chain.legs[i];
      const Rgba colour = pass == 0   ? with_alpha(palette::kInk, kEdgeAlpha)
                          : pass == 1 ? kWhite
                                      : robot_colour[leg.robot];
      scene_.polylines.push_back({.points = {leg.from.pos, leg.to.pos},
                                  .width = metres(casing[pass]),
                                  .color = colour,
                                  .layer = kLayerChain,
                                  .ref = i});
    }
  }
  const ChainLeg& last = chain.legs.back();
  scene_.discs.push_back({.center = last.to.pos,
                          .radius = metres(2.4 * kGoalRadius),
                          .fill = with_alpha(kWhite, 0.0F),
                          .outline_width = metres(0.0026),
                          .outline = robot_colour[last.robot],
                          .layer = kLayerChain,
                          .ref = n - 1});
}

void SceneBuilder::add_stack_swatch(Vec2 centre, double half) {
  add_diamond(centre, half, palette::kRelayBusy, kLayerHud, -1, Space::kScreen);
  add_stack({centre.x, centre.y - half}, {palette::kRobots[0], palette::kRobots[2]}, 0.9, kLayerHud,
            -1, Space::kScreen);
}

void SceneBuilder::add_pulse_swatch(Vec2 centre, double half) {
  const Rgba ink = darker(palette::kRobots[2], kPulseDarken);
  add_diamond(centre, half * 0.7, kWhite, kLayerHud, -1, Space::kScreen);
  scene_.discs.push_back({.center = centre,
                          .radius = 1.5 * half,
                          .fill = with_alpha(ink, 0.0F),
                          .outline_width = kPulseWidth,
                          .outline = ink,
                          .layer = kLayerHud + 1,
                          .space = Space::kScreen});
}

double SceneBuilder::add_chain_caption(double y, const HudInfo& hud) {
  // The swatch: a short chain in the colours of the first legs, on its casing.
  const double x0 = hud_x_ + 0.002;
  const double x1 = hud_x_ + 0.05;
  const int n = std::min(static_cast<int>(hud.chain_colours.size()), 3);
  scene_.polylines.push_back({.points = {{x0, y}, {x1, y}},
                              .width = kChainWidth + 2.0 * kChainCasing,
                              .color = kWhite,
                              .layer = kLayerHud,
                              .space = Space::kScreen});
  for (int i = 0; i < n; ++i) {
    const double a = x0 + (x1 - x0) * i / n;
    const double b = x0 + (x1 - x0) * (i + 1) / n;
    scene_.polylines.push_back({.points = {{a, y}, {b, y}},
                                .width = kChainWidth,
                                .color = hud.chain_colours[i],
                                .layer = kLayerHud + 1,
                                .space = Space::kScreen});
  }
  // Lines that would run off the frame give way: the last line that fits ends with "... -> "
  // and the last robot; where only one fits, the heading and the robots share it (add_text
  // shrinks it to the panel's width).
  const int room =
      std::max(1, static_cast<int>(std::floor((1.0 - kMargin - y) / kCompactStep)) + 1);
  std::vector<std::string> lines = hud.chain_caption;
  if (static_cast<int>(lines.size()) > room) {
    const std::string& last = lines.back();
    const std::size_t arrow = last.rfind("->");
    const std::string tail = "... " + (arrow == std::string::npos ? last : last.substr(arrow));
    if (room == 1) {
      lines = {lines[0] + ", " + (lines.size() == 2 ? lines[1] : lines[1] + " " + tail)};
    } else {
      lines.resize(room);
      lines.back() = tail;
    }
  }
  for (const std::string& line : lines) add_compact_label(&y, line);
  return y;
}

}  // namespace relayfleet::render
