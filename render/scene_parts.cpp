#include "render/scene_parts.hpp"

#include <algorithm>
#include <cmath>

#include "render/handoffs.hpp"
#include "render/labels.hpp"
#include "render/text_metrics.hpp"

namespace relayfleet::render {

ViewFit fit_view(const geometry::Box& world, const ScreenBox& area) {
  const double ww = std::max(world.hi.x - world.lo.x, 1e-9);
  const double wh = std::max(world.hi.y - world.lo.y, 1e-9);
  ViewFit fit;
  fit.scale = std::min((area.x1 - area.x0) / ww, (area.y1 - area.y0) / wh);
  // Centre the world box: its centre maps to the area's centre.
  fit.offset_x = 0.5 * (area.x0 + area.x1) - fit.scale * 0.5 * (world.lo.x + world.hi.x);
  fit.offset_y = 0.5 * (area.y0 + area.y1) + fit.scale * 0.5 * (world.lo.y + world.hi.y);
  return fit;
}

double trail_width(const Scene& scene) {
  return kTrailWidth / fit_view(scene.world_view, scene.map_area).scale;
}

SceneBuilder::SceneBuilder(const Scenario& scenario, const Plan& plan, const SceneOptions& options)
    : scenario_(scenario), plan_(plan) {
  scene_.aspect = options.aspect;
  const double panel = options.hud ? kPanelWidth : 0.0;
  const double top = options.title.empty() ? 0.0 : kTitleHeight;
  scene_.map_area = {kMargin, top + kMargin, options.aspect - panel - kMargin,
                     1.0 - kMargin - kScaleStrip};
  // Pad the workspace so robots on its boundary stay whole; the pad depends on the scale.
  geometry::Box box = geometry::bounding_box(scenario.workspace);
  const double pad = 1.3 * kRobotRadius / fit_view(box, scene_.map_area).scale;
  box.lo = box.lo - Vec2{pad, pad};
  box.hi = box.hi + Vec2{pad, pad};
  scene_.world_view = box;
  // Shrink the map area to the map and centre map and HUD panel together, so that a square
  // workspace in a wide frame does not leave a gap between them.
  const double map_width = fit_view(box, scene_.map_area).scale * (box.hi.x - box.lo.x);
  const double left = std::max(kMargin, 0.5 * (options.aspect - map_width - panel));
  scene_.map_area.x0 = left;
  scene_.map_area.x1 = left + map_width;
  hud_x_ = scene_.map_area.x1 + 2.0 * kMargin;
  fit_ = fit_view(box, scene_.map_area);
  if (options.hud) scene_.panel = {hud_x_ - kMargin, 0.0, options.aspect - kTextPad, 1.0};
}

Vec2 SceneBuilder::to_world(Vec2 f) const {
  return {(f.x - fit_.offset_x) / fit_.scale, (fit_.offset_y - f.y) / fit_.scale};
}

bool SceneBuilder::fits(const MapLayer& map) const {
  const geometry::Box& w = scene_.world_view;
  const ScreenBox& a = scene_.map_area;
  return map.world_view.lo == w.lo && map.world_view.hi == w.hi && map.map_area.x0 == a.x0 &&
         map.map_area.y0 == a.y0 && map.map_area.x1 == a.x1 && map.map_area.y1 == a.y1 &&
         map.aspect == scene_.aspect;
}

MapLayer SceneBuilder::take_map(bool cells) {
  MapLayer map;
  map.world_view = scene_.world_view;
  map.map_area = scene_.map_area;
  map.aspect = scene_.aspect;
  map.cells = cells;
  map.polygons = std::move(scene_.polygons);
  map.polylines = std::move(scene_.polylines);
  map.discs = std::move(scene_.discs);
  scene_.polygons.clear();
  scene_.polylines.clear();
  scene_.discs.clear();
  return map;
}

void SceneBuilder::add_workspace(const std::vector<Vec2>& ccw_workspace,
                                 const std::vector<int>& triangles,
                                 const std::vector<std::vector<Vec2>>& pockets,
                                 const std::vector<std::vector<int>>& pocket_triangles) {
  scene_.polygons.push_back({.points = ccw_workspace,
                             .color = palette::kWorkspace,
                             .layer = kLayerWorkspace,
                             .triangles = triangles});
  // A convex workspace's outline goes with its fill; any other's over the pockets, which cover
  // what cells and zones drew between its outline and its hull.
  const int edge_layer = triangles.empty() ? kLayerWorkspace : kLayerPockets;
  for (std::size_t k = 0; k < pockets.size() && !triangles.empty(); ++k) {
    const std::vector<Vec2>& pocket = pockets[k];
    scene_.polygons.push_back({.points = pocket,
                               .color = scene_.background,
                               .layer = kLayerPockets,
                               .triangles = pocket_triangles[k]});
    // The pocket's last edge is the hull's: cell and zone edges along it are half outside, so a
    // strip across it covers them too (reaching into the pocket, so that no seam is left).
    const Vec2 b = pocket.back();
    const Vec2 f = pocket.front();
    const Vec2 d = normalized(f - b);
    const Vec2 out = metres(2.0 * kWorkspaceEdge) * Vec2{d.y, -d.x};
    scene_.polygons.push_back({{b - 0.5 * out, f - 0.5 * out, f + out, b + out},
                               scene_.background,
                               kLayerPockets,
                               -1,
                               Space::kWorld});
  }
  scene_.polylines.push_back({.points = ccw_workspace,
                              .width = metres(kWorkspaceEdge),
                              .color = palette::kInk,
                              .closed = true,
                              .layer = edge_layer});
}

void SceneBuilder::add_obstacles(const std::vector<std::vector<Vec2>>& ccw_obstacles,
                                 const std::vector<std::vector<int>>& triangles) {
  for (std::size_t i = 0; i < ccw_obstacles.size(); ++i) {
    const std::vector<Vec2>& o = ccw_obstacles[i];
    if (o.size() < 3) continue;
    const int ref = static_cast<int>(i);
    scene_.polygons.push_back({.points = o,
                               .color = palette::kObstacle,
                               .layer = kLayerObstacles,
                               .ref = ref,
                               .triangles = triangles[i]});
    // The outline stays a thin line on the narrowest shelf: at most a share of its box's
    // shorter side.
    const geometry::Box box = geometry::bounding_box(o);
    const double narrow = std::min(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
    scene_.polylines.push_back(
        {.points = o,
         .width = std::min(metres(kObstacleEdge), kObstacleEdgeShare * narrow),
         .color = palette::kObstacleEdge,
         .closed = true,
         .layer = kLayerObstacles,
         .ref = ref});
  }
}

void SceneBuilder::add_cells(const std::vector<std::vector<Vec2>>& cells,
                             const std::vector<Rgba>& colour) {
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].size() < 3) continue;
    const int ref = static_cast<int>(c);
    scene_.polygons.push_back(
        {cells[c], with_alpha(colour[c], palette::kCellTint), kLayerCells, ref});
    scene_.polylines.push_back({.points = cells[c],
                                .width = metres(kCellEdge),
                                .color = with_alpha(palette::kMutedInk, 0.6F),
                                .closed = true,
                                .layer = kLayerCellEdges,
                                .ref = ref});
  }
}

Vec2 SceneBuilder::node_position(int node) const {
  const int n = scenario_.packages();
  if (node == 0) return scenario_.depot;
  if (node <= n) return scenario_.goals[node - 1];
  return plan_.relays[node - n - 1];
}

void SceneBuilder::add_trunk() {
  int max_flow = 1;
  for (const TrunkEdge& e : plan_.trunk) max_flow = std::max(max_flow, e.flow);
  for (std::size_t k = 0; k < plan_.trunk.size(); ++k) {
    const TrunkEdge& e = plan_.trunk[k];
    // sqrt keeps low-flow edges visible while the widest stays a few pixels.
    const double f = std::sqrt(static_cast<double>(std::max(e.flow, 0)) / max_flow);
    scene_.polylines.push_back({.points = {node_position(e.from), node_position(e.to)},
                                .width = metres(kTrunkMin + (kTrunkMax - kTrunkMin) * f),
                                .color = palette::kTrunk,
                                .layer = kLayerTrunk,
                                .ref = static_cast<int>(k)});
  }
}

void SceneBuilder::add_goals(const std::vector<int>& delivered_by,
                             const std::vector<Rgba>& robot_colour) {
  for (int k = 0; k < scenario_.packages(); ++k) {
    const int by = delivered_by[k];
    // Pending goals are hollow; a delivered goal takes the colour of the robot that served it.
    scene_.discs.push_back({.center = scenario_.goals[k],
                            .radius = metres(kGoalRadius),
                            .fill = by >= 0 ? robot_colour[by] : kWhite,
                            .outline_width = metres(kOutline),
                            .outline = palette::kInk,
                            .layer = kLayerGoals,
                            .ref = k});
  }
}

void SceneBuilder::add_diamond(Vec2 c, double h, Rgba fill, int layer, int ref, Space space) {
  const std::vector<Vec2> pts = {{c.x + h, c.y}, {c.x, c.y + h}, {c.x - h, c.y}, {c.x, c.y - h}};
  const double edge = space == Space::kWorld ? metres(kOutline) : kOutline;
  scene_.polygons.push_back({pts, fill, layer, ref, space});
  scene_.polylines.push_back({.points = pts,
                              .width = edge,
                              .color = palette::kInk,
                              .closed = true,
                              .layer = layer,
                              .ref = ref,
                              .space = space});
}

void SceneBuilder::add_relays(const std::vector<int>& count, const std::vector<int>& throughput,
                              const std::vector<std::vector<WaitingPackage>>& waiting,
                              const std::vector<Rgba>& robot_colour) {
  const std::size_t n = plan_.relays.size();
  const int busiest =
      throughput.empty() ? 0 : *std::max_element(throughput.begin(), throughput.end());
  // Relays at one point (a Voronoi vertex) are distinct nodes but one marker: their counts add
  // up, and the lowest id names the marker.
  const std::vector<int> point = relay_points(plan_.relays);
  for (std::size_t r = 0; r < n; ++r) {
    if (point[r] != static_cast<int>(r)) continue;
    const Vec2 c = plan_.relays[r];
    int total = 0;
    std::vector<Rgba> stack;
    for (std::size_t q = r; q < n; ++q) {
      if (point[q] != static_cast<int>(r)) continue;
      total += count[q];
      if (waiting.empty()) continue;
      for (const WaitingPackage& w : waiting[q]) stack.push_back(robot_colour[w.robot]);
    }
    const int ref = static_cast<int>(r);
    const double half = relay_half(throughput.empty() ? 0 : throughput[r], busiest);
    const double h = metres(half);
    add_diamond(c, h, total > 0 ? palette::kRelayBusy : kWhite, kLayerRelays, ref, Space::kWorld);
    // The stack goes above the rings of the point's handoffs, which would otherwise cross it.
    if (!stack.empty())
      add_stack({c.x, c.y + h}, stack, 1.0, kLayerHandoffs + 1, ref, Space::kWorld);
    // The marker's box for the labels: the diamond and the stack's rows above it.
    const Vec2 f = fit_.to_frame(c);
    ScreenBox box{f.x - half, f.y - half, f.x + half, f.y + half};
    if (!stack.empty()) {
      const int rows = (std::min(static_cast<int>(stack.size()), kStackMax) + 1) / 2;
      const double w = 0.5 * kStackPitch + kStackHalf;
      box = merged(box, {f.x - w, f.y - half - 0.003 - rows * kStackPitch, f.x + w, f.y});
    }
    relay_marks_.push_back({box, total, ref});
  }
}

void SceneBuilder::add_square(Vec2 c, double h, Rgba fill, Rgba edge, int layer, Space space) {
  const std::vector<Vec2> pts = {
      {c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
  scene_.polygons.push_back({pts, fill, layer, -1, space});
  scene_.polylines.push_back({.points = pts,
                              .width = space == Space::kWorld ? metres(kOutline) : kOutline,
                              .color = edge,
                              .closed = true,
                              .layer = layer,
                              .space = space});
}

void SceneBuilder::add_depot() {
  add_square(scenario_.depot, metres(kDepotHalf), palette::kInk, kWhite, kLayerDepot,
             Space::kWorld);
}

void SceneBuilder::add_robots(const std::vector<Vec2>& pos, const std::vector<Rgba>& robot_colour,
                              const std::vector<double>& scale) {
  for (std::size_t m = 0; m < pos.size(); ++m) {
    const int ref = static_cast<int>(m);
    scene_.discs.push_back({.center = pos[m],
                            .radius = metres(kRobotRadius * (m < scale.size() ? scale[m] : 1.0)),
                            .fill = robot_colour[m],
                            .outline_width = metres(kOutline),
                            .outline = palette::kInk,
                            .layer = kLayerRobots,
                            .ref = ref});
  }
}

void SceneBuilder::add_text(std::string text, Vec2 pos, double size, Rgba colour, HAlign h,
                            VAlign v, bool bold, double room) {
  if (h == HAlign::kLeft) {
    if (!(room > 0.0)) room = scene_.aspect - kTextPad - pos.x;
    size = fit_text_size(text, size, bold, false, room);
  }
  scene_.texts.push_back({.text = std::move(text),
                          .pos = pos,
                          .size = size,
                          .color = colour,
                          .h_align = h,
                          .v_align = v,
                          .bold = bold});
}

void SceneBuilder::add_title(const std::string& title, const std::string& subtitle) {
  add_text(title, {kMargin, kMargin + 0.035}, kValueText, palette::kInk, HAlign::kLeft,
           VAlign::kBottom, true);
  if (!subtitle.empty()) {
    add_text(subtitle, {kMargin, kMargin + 0.075}, kSmallText, palette::kMutedInk);
  }
}

void SceneBuilder::add_hud_heading(const HudInfo& hud) {
  const double x = hud_x_;
  add_text(hud.heading, {x, 0.06}, kSmallText, palette::kMutedInk);
  // Long method names shrink to the panel (add_text).
  add_text(hud.method, {x, 0.115}, kMethodText, palette::kInk, HAlign::kLeft, VAlign::kBottom,
           true);
  add_text(hud.world, {x, 0.155}, kSmallText, palette::kMutedInk);
}

void SceneBuilder::add_progress_bar(double x, double y, double bar_w, double progress) {
  const double y0 = y - 0.03;
  const double y1 = y - 0.018;
  const double fill = bar_w * std::clamp(progress, 0.0, 1.0);
  scene_.polygons.push_back({{{x, y0}, {x + bar_w, y0}, {x + bar_w, y1}, {x, y1}},
                             palette::kTrack,
                             kLayerHud,
                             -1,
                             Space::kScreen});
  scene_.polygons.push_back({{{x, y0}, {x + fill, y0}, {x + fill, y1}, {x, y1}},
                             palette::kProgress,
                             kLayerHud + 1,
                             -1,
                             Space::kScreen});
}

void SceneBuilder::add_hud(const HudInfo& hud, bool with_cells) {
  add_hud_heading(hud);
  if (hud.compact) {
    add_compact_hud(hud, with_cells);
    return;
  }
  const double x = hud_x_;
  double y = 0.225;
  for (const HudRow& row : hud.rows) {
    add_text(row.label, {x, y}, kSmallText, palette::kMutedInk);
    add_text(row.value, {x, y + kValueDrop}, kValueText, row.colour, HAlign::kLeft, VAlign::kBottom,
             true);
    y += 0.078;
  }
  // Delivered-fraction bar under the last row.
  add_progress_bar(x, y, kPanelWidth - 0.06, hud.progress);
  if (!hud.footer.empty()) add_text(hud.footer, {x, y + 0.02}, kSmallText, palette::kMutedInk);
  add_legend_lines(add_legend_markers(y + 0.07, hud), hud, with_cells);
}

void SceneBuilder::add_legend_label(double* y, const std::string& text) {
  add_text(text, {hud_x_ + kLegendTextX, *y}, kSmallText, palette::kInk, HAlign::kLeft,
           VAlign::kMiddle);
  *y += kLegendStep;
}

double SceneBuilder::add_legend_markers(double y, const HudInfo& hud) {
  const double sx = hud_x_ + kSwatchX;
  add_square({sx, y}, kDepotHalf * 0.8, palette::kInk, kWhite, kLayerHud, Space::kScreen);
  add_legend_label(&y, "depot");
  Disc goal{.center = {sx, y},
            .radius = kGoalRadius * 1.3,
            .fill = kWhite,
            .outline_width = kOutline,
            .outline = palette::kInk,
            .layer = kLayerHud,
            .space = Space::kScreen};
  scene_.discs.push_back(goal);
  add_legend_label(&y, "goal, pending");
  goal.center.y = y;
  goal.fill = palette::kRobots[2];
  scene_.discs.push_back(goal);
  add_legend_label(&y, "goal, delivered (robot colour)");
  if (!plan_.relays.empty()) {
    add_diamond({sx, y}, kRelayHalf * 0.9, kWhite, kLayerHud, -1, Space::kScreen);
    add_legend_label(&y, "relay");
    const bool live = hud.handoffs && !hud.summary;  // a replay frame of a run with handoffs
    if (live) {
      add_stack_swatch({sx, y + 0.004}, kRelayHalf * 0.75);
    } else {
      add_diamond({sx, y}, kRelayHalf * 0.9, palette::kRelayBusy, kLayerHud, -1, Space::kScreen);
    }
    add_legend_label(&y, !hud.summary   ? "relay: packages waiting"
                         : hud.handoffs ? "relay, sized by packages relayed"
                                        : "relay: packages relayed");
    if (live) {
      add_pulse_swatch({sx, y}, kRelayHalf * 0.75);
      add_legend_label(&y, "handoff: deposit or pickup");
    }
  }
  scene_.discs.push_back({.center = {sx, y},
                          .radius = kRobotRadius,
                          .fill = palette::kRobots[0],
                          .outline_width = kOutline,
                          .outline = palette::kInk,
                          .layer = kLayerHud,
                          .space = Space::kScreen});
  add_text("2", {sx, y}, kLoadText, kWhite, HAlign::kCenter, VAlign::kMiddle, true);
  add_legend_label(&y, hud.summary ? "robot at its end: packages left" : "robot: packages carried");
  add_tag("7", {sx, y}, palette::kRobots[0], -1, Space::kScreen);
  add_legend_label(&y, "robot's id, in its colour");
  return y;
}

void SceneBuilder::add_legend_lines(double y, const HudInfo& hud, bool with_cells) {
  const double sx = hud_x_ + kSwatchX;
  if (!plan_.trunk.empty()) {
    for (const double dx : {-0.016, 0.002}) {
      scene_.polylines.push_back({.points = {{sx + dx, y + 0.009}, {sx + dx + 0.012, y - 0.009}},
                                  .width = dx < 0.0 ? kTrunkMin : kTrunkMax,
                                  .color = palette::kTrunk,
                                  .layer = kLayerHud,
                                  .space = Space::kScreen});
    }
    add_legend_label(&y, "trunk edge, width by flow");
  }
  scene_.polylines.push_back({.points = {{sx - 0.012, y}, {sx + 0.018, y}},
                              .width = kTrailWidth,
                              .color = palette::kRobots[0],
                              .alpha = {hud.summary ? 0.6F : 0.1F, 0.9F},
                              .layer = kLayerHud,
                              .space = Space::kScreen});
  add_triangle({sx - 0.012, y}, kStartHalf, palette::kRobots[0], kLayerHud + 1, -1, Space::kScreen);
  add_legend_label(&y, hud.summary ? "robot's start and path" : "robot's start; trail");
  if (with_cells) {
    const double h = 0.013;
    // Twice the map's tint: on the grey panel the map's own tint would hardly show.
    scene_.polygons.push_back({{{sx - h, y - h}, {sx + h, y - h}, {sx + h, y + h}, {sx - h, y + h}},
                               with_alpha(palette::kRobots[0], palette::kCellTint * 2.0F),
                               kLayerHud,
                               -1,
                               Space::kScreen});
    add_legend_label(&y, "Voronoi cell of a robot");
  }
}

}  // namespace relayfleet::render
