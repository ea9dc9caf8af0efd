// The HUD of a scenario with operating limits (docs/renderer.md): values two to a line, the
// deadline with the time left, the range each robot used as bars, and a denser legend with two
// swatches a row that explains the limit marks the run shows.

#include <algorithm>
#include <cstdio>

#include "render/scene_parts.hpp"
#include "render/text_metrics.hpp"

namespace relayfleet::render {

namespace {

// Compact HUD: values two to a line, a denser legend with two swatches a row.
constexpr double kRowStep = 0.078;
constexpr double kColumn = 0.215;         // from the left column to the right one
constexpr double kColumnGap = 0.012;      // text in the left column ends this far before the right
constexpr double kMinColumnText = 0.022;  // a value smaller than this to fit takes a whole line
constexpr double kSwatchA = 0.012;        // swatch centres, from the HUD's left edge
constexpr double kSwatchB = 0.040;
constexpr double kCompactTextX = 0.062;
constexpr double kSwatchScale = 0.8;
constexpr double kChartHeight = 0.05;  // height of the range-use bars at the scale's top
constexpr int kMaxBarLabels = 10;      // more robots than this: no percentage under each bar

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * share);
  return buf;
}

}  // namespace

void SceneBuilder::add_compact_hud(const HudInfo& hud, bool with_cells) {
  double y = add_compact_rows(hud);
  if (!hud.footer.empty()) add_text(hud.footer, {hud_x_, y + 0.02}, kSmallText, palette::kMutedInk);
  y += 0.05;
  if (!hud.range_use.empty()) y = add_range_chart(y + 0.02, hud);
  add_compact_legend(y + 0.035, hud, with_cells);
}

double SceneBuilder::add_compact_rows(const HudInfo& hud) {
  double y = 0.225;
  int column = 0;
  const double room = kColumn - kColumnGap;
  for (const HudRow& row : hud.rows) {
    // A value that would shrink below kMinColumnText to fit its column takes a line of its own.
    const bool wide = row.wide ||
                      fit_text_size(row.value, kValueText, true, false, room) < kMinColumnText ||
                      fit_text_size(row.label, kSmallText, false, false, room) < kSmallText;
    if (wide && column == 1) {
      y += kRowStep;
      column = 0;
    }
    const double x = hud_x_ + column * kColumn;
    const double width = wide ? 0.0 : room;  // 0: to the panel's edge
    add_text(row.label, {x, y}, kSmallText, palette::kMutedInk, HAlign::kLeft, VAlign::kBottom,
             false, width);
    add_text(row.value, {x, y + kValueDrop}, kValueText, row.colour, HAlign::kLeft, VAlign::kBottom,
             true, width);
    if (row.progress) add_progress_bar(x, y + kRowStep, kColumn - 0.02, hud.progress);
    if (wide || column == 1) {
      y += kRowStep;
      column = 0;
    } else {
      column = 1;
    }
  }
  return column == 1 ? y + kRowStep : y;
}

double SceneBuilder::add_range_chart(double y, const HudInfo& hud) {
  const double x = hud_x_;
  const int n = static_cast<int>(hud.range_use.size());
  const double top = *std::max_element(hud.range_use.begin(), hud.range_use.end());
  const int worst = static_cast<int>(std::max_element(hud.range_use.begin(), hud.range_use.end()) -
                                     hud.range_use.begin());
  add_text("range used (most: robot " + std::to_string(worst) + ", " + percent(top) + ")", {x, y},
           kSmallText, palette::kMutedInk);
  // Bars to a common scale whose top is 100 % or the largest share; a track marks 100 %.
  const double scale = std::max(1.0, top);
  const double width = kPanelWidth - 0.06;
  const double slot = width / n;
  const double bar = std::min(0.7 * slot, 0.03);
  const double base = y + 0.014 + kChartHeight;
  for (int m = 0; m < n; ++m) {
    const double x0 = x + slot * m + 0.5 * (slot - bar);
    const double x1 = x0 + bar;
    const double full = base - kChartHeight / scale;
    const double used = base - kChartHeight * std::max(hud.range_use[m], 0.0) / scale;
    scene_.polygons.push_back({{{x0, full}, {x1, full}, {x1, base}, {x0, base}},
                               palette::kTrack,
                               kLayerHud,
                               m,
                               Space::kScreen});
    scene_.polygons.push_back({{{x0, used}, {x1, used}, {x1, base}, {x0, base}},
                               hud.robot_colour[m],
                               kLayerHud + 1,
                               m,
                               Space::kScreen});
    if (n <= kMaxBarLabels) {
      add_text(percent(hud.range_use[m]), {0.5 * (x0 + x1), base + 0.006}, kLoadText, palette::kInk,
               HAlign::kCenter, VAlign::kTop);
    }
  }
  return base + (n <= kMaxBarLabels ? 0.03 : 0.01);
}

void SceneBuilder::add_compact_label(double* y, const std::string& text) {
  add_text(text, {hud_x_ + kCompactTextX, *y}, kSmallText, palette::kInk, HAlign::kLeft,
           VAlign::kMiddle);
  *y += kCompactStep;
}

void SceneBuilder::add_compact_legend(double y, const HudInfo& hud, bool with_cells) {
  y = add_compact_lines(add_compact_markers(y, hud), hud, with_cells);
  if (!hud.chain_caption.empty()) add_chain_caption(y + 0.5 * kCompactStep, hud);
}

double SceneBuilder::add_compact_markers(double y, const HudInfo& hud) {
  const double a = hud_x_ + kSwatchA;
  const double b = hud_x_ + kSwatchB;
  const double s = kSwatchScale;
  if (!hud.no_depot) {
    add_square({a, y}, kDepotHalf * 0.7, palette::kInk, kWhite, kLayerHud, Space::kScreen);
    add_compact_label(&y, "depot");
  }
  add_compact_goals(&y, hud.limits);
  add_general_legend(&y, hud, a);
  if (!plan_.relays.empty()) {
    add_diamond({a, y}, kRelayHalf * s, kWhite, kLayerHud, -1, Space::kScreen);
    const bool live = hud.handoffs && !hud.summary;  // a replay frame of a run with handoffs
    if (live) {
      add_stack_swatch({b, y + 0.004}, kRelayHalf * 0.55);
    } else {
      add_diamond({b, y}, kRelayHalf * s, palette::kRelayBusy, kLayerHud, -1, Space::kScreen);
    }
    add_compact_label(&y, !hud.summary   ? "relay: empty, packages waiting"
                          : hud.handoffs ? "relay: unused, sized by relayed"
                                         : "relay: unused, packages relayed");
    if (live) {
      add_pulse_swatch({a, y}, kRelayHalf * 0.55);
      add_compact_label(&y, "handoff: deposit or pickup");
    }
  }
  add_compact_robots(&y, hud);
  return y;
}

void SceneBuilder::add_compact_goals(double* y, const LimitLegend& lim) {
  Disc goal{.center = {hud_x_ + kSwatchA, *y},
            .radius = kGoalRadius * 1.3,
            .fill = kWhite,
            .outline_width = kOutline,
            .outline = palette::kInk,
            .layer = kLayerHud,
            .space = Space::kScreen};
  scene_.discs.push_back(goal);
  Disc delivered = goal;
  delivered.center.x = hud_x_ + kSwatchB;
  delivered.fill = palette::kRobots[2];
  scene_.discs.push_back(delivered);
  add_compact_label(y, "goal: pending, delivered");
  if (lim.late) {
    delivered.center = goal.center = {hud_x_ + kSwatchA, *y};
    scene_.discs.push_back(delivered);
    scene_.discs.push_back({.center = goal.center,
                            .radius = 2.0 * goal.radius,
                            .fill = with_alpha(kWhite, 0.0F),
                            .outline_width = 0.7 * goal.radius,
                            .outline = palette::kAlarm,
                            .layer = kLayerHud + 1,
                            .space = Space::kScreen});
    add_compact_label(y, "goal: delivered late");
  }
  if (lim.undelivered) {
    goal.center = {hud_x_ + kSwatchA, *y};
    scene_.discs.push_back(goal);
    add_cross(goal.center, 1.6 * goal.radius, 1.3 * kOutline, kLayerHud + 1, Space::kScreen, -1);
    add_compact_label(y, "goal: never delivered");
  }
}

void SceneBuilder::add_compact_robots(double* y, const HudInfo& hud) {
  const LimitLegend& lim = hud.limits;
  const double s = kSwatchScale;
  Disc robot{.center = {hud_x_ + kSwatchA, *y},
             .radius = kRobotRadius * s,
             .fill = palette::kRobots[0],
             .outline_width = kOutline,
             .outline = palette::kInk,
             .layer = kLayerHud,
             .space = Space::kScreen};
  scene_.discs.push_back(robot);
  add_text("2", robot.center, kLoadText * s, kWhite, HAlign::kCenter, VAlign::kMiddle, true);
  add_tag("7", {hud_x_ + kSwatchB, *y}, palette::kRobots[0], -1, Space::kScreen);
  add_compact_label(
      y, hud.summary ? "robot at its end: id, packages left" : "robot: id, packages carried");
  if (!lim.range) return;
  const double ring = (kRobotRadius + kRingGap + 0.5 * kRingWidth) * s;
  robot.center.y = *y;
  scene_.discs.push_back(robot);
  add_range_ring(robot.center, ring, kRingWidth * s, 0.65, Space::kScreen, -1);
  if (lim.exhausted) {
    robot.center.x = hud_x_ + kSwatchB;
    robot.fill = palette::kExhausted;
    scene_.discs.push_back(robot);
    add_range_ring(robot.center, ring, kRingWidth * s, 0.0, Space::kScreen, -1);
    add_cross(robot.center, 0.72 * robot.radius, 1.8 * kOutline, kLayerHud + 1, Space::kScreen, -1);
  }
  add_compact_label(y, lim.exhausted ? "robot: range left, out of range" : "robot: range left");
}

double SceneBuilder::add_compact_lines(double y, const HudInfo& hud, bool with_cells) {
  const double a = hud_x_ + kSwatchA;
  const double b = hud_x_ + kSwatchB;
  const LimitLegend& lim = hud.limits;
  if (!plan_.trunk.empty()) {
    for (const double dx : {-0.01, 0.016}) {
      scene_.polylines.push_back({.points = {{a + dx, y + 0.008}, {a + dx + 0.012, y - 0.008}},
                                  .width = dx < 0.0 ? kTrunkMin : kTrunkMax,
                                  .color = palette::kTrunk,
                                  .layer = kLayerHud,
                                  .space = Space::kScreen});
    }
    add_compact_label(&y, "trunk edge, width by flow");
  }
  scene_.polylines.push_back({.points = {{a - 0.004, y}, {b + 0.01, y}},
                              .width = kTrailWidth,
                              .color = palette::kRobots[0],
                              .alpha = {hud.summary ? 0.6F : 0.1F, 0.9F},
                              .layer = kLayerHud,
                              .space = Space::kScreen});
  add_triangle({a - 0.004, y}, kStartHalf * kSwatchScale, palette::kRobots[0], kLayerHud + 1, -1,
               Space::kScreen);
  add_compact_label(&y, hud.summary ? "robot's start and path" : "robot's start; trail");
  if (lim.zones || with_cells) {
    const double h = 0.011;
    const std::vector<Vec2> square = {
        {a - h, y - h}, {a + h, y - h}, {a + h, y + h}, {a - h, y + h}};
    scene_.polygons.push_back({square, with_alpha(palette::kRobots[0], palette::kZoneTint * 2.0F),
                               kLayerHud, -1, Space::kScreen});
    if (lim.zones) {
      scene_.polylines.push_back({.points = square,
                                  .width = kZoneEdge,
                                  .color = palette::kInk,
                                  .closed = true,
                                  .layer = kLayerHud,
                                  .space = Space::kScreen});
    }
    add_compact_label(&y, !lim.zones          ? "Voronoi cell of a robot"
                          : lim.voronoi_zones ? "zone: Voronoi cell of its robot"
                                              : "zone; its robots in shades of it");
  }
  return y;
}

}  // namespace relayfleet::render
