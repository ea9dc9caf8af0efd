// The marks of the general form (docs/design.md §1, docs/renderer.md): the legend row of walls
// and shelves, packages waiting at their origins, robots' ends, fixed transfer points, and robots
// of different kinds drawn at sizes by their capacity, with the legend rows that explain them.

#include <algorithm>
#include <cmath>
#include <string>

#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

constexpr double kOriginHalf = 0.0055;      // half side of a waiting package's square
constexpr double kOriginLink = 0.0011;      // width of its line to the goal
constexpr float kOriginLinkAlpha = 0.28F;   // faint: many of them may cross the map
constexpr double kEndHalf = 0.0095;         // half side of a robot end's square
constexpr double kEndEdge = 0.0028;         // its outline, thick enough to show the colour
constexpr double kTransferRadius = 0.0075;  // a fixed transfer point's ring
constexpr double kMaxScale = 1.6;           // the largest kind's disc against the smallest's

// "2 m/s", "0.8 m/s".
std::string speed_text(double v) {
  const double r = std::round(v * 10.0) / 10.0;
  std::string s = std::to_string(r);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s + " m/s";
}

}  // namespace

std::vector<double> kind_scales(const std::vector<RobotKind>& kinds, int robots,
                                std::vector<double>* robot_scale) {
  // Area grows with capacity, on a log scale between the smallest and the largest kind.
  const double lo = kinds.empty() ? 1.0 : kinds.front().capacity;
  const double hi = kinds.empty() ? 1.0 : kinds.back().capacity;
  std::vector<double> scale;
  for (const RobotKind& k : kinds) {
    scale.push_back(
        hi > lo ? 1.0 + (kMaxScale - 1.0) * std::log(k.capacity / lo) / std::log(hi / lo) : 1.0);
  }
  if (robot_scale != nullptr) {
    robot_scale->assign(robots, 1.0);
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      for (const int m : kinds[i].robots) (*robot_scale)[m] = scale[i];
    }
  }
  return scale;
}

void set_general_hud(const Scenario& scenario, const SceneCache& cache, HudInfo* hud) {
  hud->no_depot = !scenario.has_depot;
  hud->origins = !scenario.origins.empty();
  hud->transfer_points = !scenario.transfer_points.empty();
  hud->obstacles = !scenario.obstacles.empty();
  hud->ends = false;
  for (int m = 0; m < scenario.fleet_size(); ++m) hud->ends |= scenario.end_of(m).has_value();
  hud->kinds = cache.kinds;
  hud->kind_scale = cache.kind_scale;
  if (hud->obstacles || hud->origins || hud->transfer_points || hud->ends ||
      hud->kinds.size() > 1) {
    hud->compact = true;  // the extra legend rows need the compact layout's room
  }
}

void SceneBuilder::add_transfer_points() {
  for (const Vec2 p : scenario_.transfer_points) {
    scene_.discs.push_back({.center = p,
                            .radius = metres(kTransferRadius),
                            .fill = with_alpha(kWhite, 0.0F),
                            .outline_width = metres(1.2 * kOutline),
                            .outline = palette::kMutedInk,
                            .layer = kLayerTransferPoints});
  }
}

void SceneBuilder::add_origins(const std::vector<bool>& at_origin) {
  for (int k = 0; k < static_cast<int>(at_origin.size()); ++k) {
    if (!at_origin[k]) continue;
    const Vec2 o = scenario_.origin_of(k);
    scene_.polylines.push_back({.points = {o, scenario_.goals[k]},
                                .width = metres(kOriginLink),
                                .color = with_alpha(palette::kMutedInk, kOriginLinkAlpha),
                                .layer = kLayerOriginLinks,
                                .ref = k});
    add_square(o, metres(kOriginHalf), palette::kMutedInk, kWhite, kLayerOrigins, Space::kWorld);
  }
}

void SceneBuilder::add_ends(const std::vector<Rgba>& robot_colour) {
  const double h = metres(kEndHalf);
  for (int m = 0; m < scenario_.fleet_size(); ++m) {
    const std::optional<Vec2> end = scenario_.end_of(m);
    if (!end) continue;
    const Vec2 c = *end;
    scene_.polylines.push_back(
        {.points = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}},
         .width = metres(kEndEdge),
         .color = robot_colour[m],
         .closed = true,
         .layer = kLayerStarts,
         .ref = m});
  }
}

void SceneBuilder::add_general_legend(double* y, const HudInfo& hud, double a) {
  if (hud.obstacles) {
    const double w = 0.014;
    const double h = 0.006;
    const std::vector<Vec2> shelf = {
        {a - w, *y - h}, {a + w, *y - h}, {a + w, *y + h}, {a - w, *y + h}};
    scene_.polygons.push_back({shelf, palette::kObstacle, kLayerHud, -1, Space::kScreen});
    scene_.polylines.push_back({.points = shelf,
                                .width = kObstacleEdge,
                                .color = palette::kObstacleEdge,
                                .closed = true,
                                .layer = kLayerHud,
                                .space = Space::kScreen});
    add_compact_label(y, "wall or shelf");
  }
  if (hud.origins) {
    scene_.polylines.push_back({.points = {{a, *y}, {a + 0.03, *y - 0.006}},
                                .width = kOriginLink,
                                .color = with_alpha(palette::kMutedInk, 2.0F * kOriginLinkAlpha),
                                .layer = kLayerHud,
                                .space = Space::kScreen});
    add_square({a, *y}, kOriginHalf, palette::kMutedInk, kWhite, kLayerHud + 1, Space::kScreen);
    add_compact_label(y, "package at its origin; line to goal");
  }
  if (hud.transfer_points) {
    scene_.discs.push_back({.center = {a, *y},
                            .radius = kTransferRadius,
                            .fill = with_alpha(kWhite, 0.0F),
                            .outline_width = 1.2 * kOutline,
                            .outline = palette::kMutedInk,
                            .layer = kLayerHud,
                            .space = Space::kScreen});
    add_compact_label(y, "transfer point: the only handoff places");
  }
  if (hud.ends) {
    const double h = 0.8 * kEndHalf;
    scene_.polylines.push_back(
        {.points = {{a - h, *y - h}, {a + h, *y - h}, {a + h, *y + h}, {a - h, *y + h}},
         .width = 0.8 * kEndEdge,
         .color = palette::kRobots[0],
         .closed = true,
         .layer = kLayerHud,
         .space = Space::kScreen});
    add_compact_label(y, "robot's end, in its colour");
  }
  if (hud.kinds.size() <= 1) return;
  for (std::size_t i = 0; i < hud.kinds.size(); ++i) {
    const RobotKind& k = hud.kinds[i];
    const int n = static_cast<int>(k.robots.size());
    scene_.discs.push_back({.center = {a, *y},
                            .radius = 0.8 * kRobotRadius * hud.kind_scale[i],
                            .fill = palette::kMutedInk,
                            .outline_width = kOutline,
                            .outline = palette::kInk,
                            .layer = kLayerHud,
                            .space = Space::kScreen});
    add_compact_label(y, std::to_string(n) + (n == 1 ? " robot" : " robots") + ": capacity " +
                             std::to_string(k.capacity) + ", " + speed_text(k.speed));
    if (hud.kind_scale[i] > 1.3) *y += 0.3 * kCompactStep;  // room for the big disc
  }
}

}  // namespace relayfleet::render
