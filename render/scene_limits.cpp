// The operating limits in a frame (docs/design.md §9, docs/renderer.md): what they are at one
// instant (zones' colours, range left, robots out of range, late and undelivered goals) and how
// they look on the map (zone tints, range rings, crosses). The HUD's part is hud_compact.cpp.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner/limits/zones.hpp"
#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

// Zones and range rings, frame units.
constexpr double kLowRange = 0.2;  // share of range left below which the arc turns vermillion
constexpr int kRingSegments = 64;  // per full turn

}  // namespace

bool is_violation(const sim::SimEvent& e, const std::string& name) {
  if (e.kind != "violation") return false;
  std::string v = e.violation;
  std::replace(v.begin(), v.end(), '-', '_');
  std::string n = name;
  std::replace(n.begin(), n.end(), '-', '_');
  return v == n;
}

std::vector<Rgba> colour_zones(const Scenario& scenario) {
  const int n = static_cast<int>(scenario.zones.size());
  const int colours = static_cast<int>(palette::kRobots.size());
  std::vector<std::vector<int>> next(n);
  for (const limits::SharedEdge& e :
       limits::shared_edges(scenario.zones, 1e3 * limits::zone_tolerance(scenario))) {
    next[e.a].push_back(e.b);
    next[e.b].push_back(e.a);
  }
  // As for the cells; a zone without robots stays muted.
  std::vector<bool> skip(n);
  for (int z = 0; z < n; ++z) skip[z] = scenario.zones[z].robots.empty();
  const std::vector<int> colour = greedy_colouring(next, colours, skip);
  std::vector<Rgba> out(n, palette::kMutedInk);
  for (int z = 0; z < n; ++z) {
    if (colour[z] >= 0) out[z] = palette::kRobots[colour[z]];
  }
  return out;
}

std::vector<int> greedy_colouring(const std::vector<std::vector<int>>& neighbours, int colours,
                                  const std::vector<bool>& skip) {
  const int n = static_cast<int>(neighbours.size());
  std::vector<int> colour(n, -1);
  std::vector<int> used(colours, 0);
  for (int v = 0; v < n; ++v) {
    if (!skip.empty() && skip[v]) continue;
    std::vector<bool> taken(colours, false);
    for (int w : neighbours[v]) {
      if (colour[w] >= 0) taken[colour[w]] = true;
    }
    int best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      for (int k = 0; k < colours; ++k) {
        if (pass == 0 && taken[k]) continue;
        if (best < 0 || used[k] < used[best]) best = k;
      }
    }
    colour[v] = best;
    ++used[best];
  }
  return colour;
}

void prepare_limits(const Scenario& scenario, const sim::SimLog& log, SceneCache* cache) {
  const int robots = scenario.fleet_size();
  if (scenario.has_zones()) {
    cache->zone_color = colour_zones(scenario);
    // Its robots take shades of the zone's colour, in the order of their ids.
    std::vector<std::vector<int>> members(scenario.zones.size());
    for (int m = 0; m < robots; ++m) {
      const int z = scenario.zone_of_robot(m);
      if (z >= 0) members[z].push_back(m);
    }
    for (std::size_t z = 0; z < members.size(); ++z) {
      const int k = static_cast<int>(members[z].size());
      for (int i = 0; i < k; ++i) {
        cache->robot_color[members[z][i]] = shade(cache->zone_color[z], i, k);
      }
    }
  }
  if (!scenario.range.empty()) {
    std::vector<double> odometry(robots, 0.0);
    for (std::size_t i = 0; i < log.poses.size(); ++i) {
      for (int m = 0; i > 0 && m < robots; ++m) {
        odometry[m] += distance(log.poses[i - 1].pos[m], log.poses[i].pos[m]);
      }
      cache->robot_odometry.push_back(odometry);
    }
    // Pose samples cut corners a little; scale them to the simulator's own odometry.
    cache->odometry_scale.assign(robots, 1.0);
    const std::vector<double>& logged = log.summary.robot_distance;
    for (int m = 0; m < robots && static_cast<int>(logged.size()) == robots; ++m) {
      if (logged[m] > 0.0 && odometry[m] > 0.0) cache->odometry_scale[m] = logged[m] / odometry[m];
    }
    cache->exhausted_at.assign(robots, kUnlimited);
    for (const sim::SimEvent& e : log.events) {
      if (e.robot >= 0 && is_violation(e, "battery_exhausted")) {
        cache->exhausted_at[e.robot] = std::min(cache->exhausted_at[e.robot], e.t);
      }
    }
  }
  std::vector<bool> delivered(scenario.packages(), false);
  for (const sim::SimEvent& e : log.events) {
    if (e.kind == "deliver") {
      for (int p : e.packages) delivered[p] = true;
      if (e.t > scenario.deadline) cache->any_late = true;
    }
    if (scenario.deadline < kUnlimited && is_violation(e, "late")) cache->any_late = true;
  }
  cache->any_undelivered = std::find(delivered.begin(), delivered.end(), false) != delivered.end();
}

void limits_state_at(const Scenario& scenario, const sim::SimLog& log, const SceneCache& cache,
                     double t, int pose, double f, FrameState* state) {
  const int robots = scenario.fleet_size();
  if (!scenario.range.empty()) {
    state->range_left.assign(robots, 1.0);
    state->exhausted.assign(robots, false);
    for (int m = 0; m < robots; ++m) {
      double used = 0.0;
      if (pose >= 0 && !cache.robot_odometry.empty()) {
        const auto& odo = cache.robot_odometry;
        const double next =
            pose + 1 < static_cast<int>(odo.size()) ? odo[pose + 1][m] : odo[pose][m];
        used = cache.odometry_scale[m] * lerp(odo[pose][m], next, f);
      }
      state->exhausted[m] = cache.exhausted_at[m] <= t;
      const double left = state->exhausted[m] ? 0.0 : 1.0 - used / scenario.range[m];
      state->range_left[m] = std::clamp(left, 0.0, 1.0);
    }
  }
  if (scenario.deadline < kUnlimited) {
    state->late.assign(scenario.packages(), false);
    for (const sim::SimEvent& e : log.events) {
      const bool late_delivery = e.kind == "deliver" && e.t > scenario.deadline;
      if (e.t > t || !(late_delivery || is_violation(e, "late"))) continue;
      for (int p : e.packages) state->late[p] = true;
    }
  }
  // Goals never delivered are known once the run is over.
  if (t >= cache.end_time && cache.any_undelivered) {
    state->undelivered.assign(scenario.packages(), false);
    for (int k = 0; k < scenario.packages(); ++k)
      state->undelivered[k] = state->delivered_by[k] < 0;
  }
}

std::vector<double> final_range_use(const Scenario& scenario, const sim::SimLog& log,
                                    const SceneCache& cache) {
  const int robots = scenario.fleet_size();
  if (scenario.range.empty()) return {};
  if (static_cast<int>(log.summary.range_use.size()) == robots) return log.summary.range_use;
  std::vector<double> use(robots, 0.0);
  const std::vector<double>& logged = log.summary.robot_distance;
  for (int m = 0; m < robots; ++m) {
    double d = 0.0;
    if (static_cast<int>(logged.size()) == robots) {
      d = logged[m];
    } else if (!cache.robot_odometry.empty()) {
      d = cache.robot_odometry.back()[m];
    }
    use[m] = d / scenario.range[m];
  }
  return use;
}

// ---- drawing on the map ------------------------------------------------------------------------

void SceneBuilder::add_zones(const std::vector<Rgba>& zone_colour) {
  for (std::size_t z = 0; z < scenario_.zones.size(); ++z) {
    const std::vector<Vec2>& polygon = scenario_.zones[z].polygon;
    const int ref = static_cast<int>(z);
    scene_.polygons.push_back(
        {polygon, with_alpha(zone_colour[z], palette::kZoneTint), kLayerZones, ref});
    // One neutral edge colour: a boundary two zones share is drawn twice and must look the same.
    scene_.polylines.push_back({.points = polygon,
                                .width = metres(kZoneEdge),
                                .color = with_alpha(palette::kInk, 0.7F),
                                .closed = true,
                                .layer = kLayerZoneEdges,
                                .ref = ref});
  }
}

void SceneBuilder::add_cross(Vec2 c, double half, double width, int layer, Space space, int ref) {
  for (const double s : {1.0, -1.0}) {
    scene_.polylines.push_back(
        {.points = {{c.x - half, c.y - s * half}, {c.x + half, c.y + s * half}},
         .width = width,
         .color = palette::kAlarm,
         .layer = layer,
         .ref = ref,
         .space = space});
  }
}

void SceneBuilder::add_goal_marks(const std::vector<bool>& late,
                                  const std::vector<bool>& undelivered) {
  const double r = metres(kGoalRadius);
  for (std::size_t k = 0; k < late.size(); ++k) {
    if (!late[k]) continue;
    // A vermillion ring just outside the goal's disc.
    scene_.discs.push_back({.center = scenario_.goals[k],
                            .radius = 2.0 * r,
                            .fill = with_alpha(kWhite, 0.0F),
                            .outline_width = 0.7 * r,
                            .outline = palette::kAlarm,
                            .layer = kLayerGoalMarks,
                            .ref = static_cast<int>(k)});
  }
  for (std::size_t k = 0; k < undelivered.size(); ++k) {
    if (undelivered[k]) {
      add_cross(scenario_.goals[k], 1.6 * r, metres(1.3 * kOutline), kLayerGoalMarks, Space::kWorld,
                static_cast<int>(k));
    }
  }
}

void SceneBuilder::add_range_ring(Vec2 c, double radius, double width, double left, Space space,
                                  int ref) {
  const int layer = space == Space::kWorld ? kLayerBattery : kLayerHud;
  // Screen y points down: flip so that the arc turns clockwise on screen as on the map.
  const double flip = space == Space::kWorld ? 1.0 : -1.0;
  auto at = [&](double a) {
    return Vec2{c.x + radius * std::cos(a), c.y + flip * radius * std::sin(a)};
  };
  Polyline track{.width = width,
                 .color = palette::kTrack,
                 .closed = true,
                 .layer = layer,
                 .ref = ref,
                 .space = space};
  for (int k = 0; k < kRingSegments; ++k)
    track.points.push_back(at(2.0 * std::numbers::pi * k / kRingSegments));
  scene_.polylines.push_back(std::move(track));
  if (left <= 0.0) return;
  // The range left, from twelve o'clock clockwise: it empties back towards the top.
  Polyline arc{.width = width,
               .color = left < kLowRange ? palette::kAlarm : palette::kRangeLeft,
               .layer = layer,
               .ref = ref,
               .space = space};
  const int n = std::max(2, static_cast<int>(std::ceil(kRingSegments * left)));
  for (int k = 0; k <= n; ++k) {
    arc.points.push_back(at(0.5 * std::numbers::pi - 2.0 * std::numbers::pi * left * k / n));
  }
  scene_.polylines.push_back(std::move(arc));
}

void SceneBuilder::add_range_rings(const std::vector<Vec2>& pos, const std::vector<double>& left,
                                   const std::vector<bool>& exhausted) {
  const double radius = metres(kRobotRadius + kRingGap + 0.5 * kRingWidth);
  for (std::size_t m = 0; m < pos.size(); ++m) {
    const int ref = static_cast<int>(m);
    add_range_ring(pos[m], radius, metres(kRingWidth), left[m], Space::kWorld, ref);
    if (exhausted[m]) {
      add_cross(pos[m], metres(0.72 * kRobotRadius), metres(1.8 * kOutline), kLayerBattery,
                Space::kWorld, ref);
    }
  }
}

}  // namespace relayfleet::render
