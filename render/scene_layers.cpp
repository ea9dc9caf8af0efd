#include "render/scene_layers.hpp"

#include <algorithm>
#include <utility>

namespace relayfleet::render {

namespace {

// Trails fade from kTrailTail (oldest) to kTrailAlpha at the robot, in the robot's colour
// darkened by kTrailDarken so that light colours (sand, cyan) still show on their cell's tint.
constexpr float kTrailAlpha = 0.9F;
constexpr float kTrailTail = 0.1F;
constexpr float kTrailDarken = 0.25F;
// Whole paths in the summary image: opaque enough to follow, light enough to see overlaps.
constexpr float kPathAlpha = 0.55F;

// Fading trail of one robot over [t - seconds, t]; points where it stood still are merged.
Polyline make_trail(const sim::SimLog& log, int robot, double t, double seconds, Rgba colour,
                    double width) {
  for (float* c : {&colour.r, &colour.g, &colour.b}) *c *= 1.0F - kTrailDarken;
  Polyline line{.width = width, .color = colour, .layer = kLayerTrails, .ref = robot};
  const double t0 = std::max(t - seconds, log.poses.front().t);
  auto add = [&](Vec2 p, double tp) {
    const float age = static_cast<float>((t - tp) / seconds);  // 0 now, 1 at the tail
    const float alpha = kTrailAlpha + (kTrailTail - kTrailAlpha) * age;
    if (!line.points.empty() && line.points.back() == p) {
      line.alpha.back() = alpha;
      return;
    }
    line.points.push_back(p);
    line.alpha.push_back(alpha);
  };
  add(robot_position(log, robot, t0), t0);
  for (const sim::PoseSample& s : log.poses) {
    if (s.t > t0 && s.t < t) add(s.pos[robot], s.t);
  }
  add(robot_position(log, robot, t), t);
  return line;
}

Polyline make_path(const sim::SimLog& log, int robot, Rgba colour, double width) {
  colour.a = kPathAlpha;
  Polyline line{.width = width, .color = colour, .layer = kLayerTrails, .ref = robot};
  for (const sim::PoseSample& s : log.poses) {
    if (line.points.empty() || !(line.points.back() == s.pos[robot])) {
      line.points.push_back(s.pos[robot]);
    }
  }
  return line;
}

// A robot's planned path: from its start through the end of every travel of its timeline, so a
// path round obstacles (a chain of travels) follows the aisles. Empty when it plans no travel.
Polyline make_planned_path(const Plan& plan, int robot, Vec2 start, Rgba colour, double width) {
  colour.a = kPathAlpha;
  Polyline line{.width = width, .color = colour, .layer = kLayerTrails, .ref = robot};
  for (const Timeline& timeline : plan.timelines) {
    if (timeline.robot != robot) continue;
    for (const Action& a : timeline.actions) {
      if (a.kind != ActionKind::kTravel) continue;
      if (line.points.empty()) line.points.push_back(start);
      if (!(line.points.back() == a.to)) line.points.push_back(a.to);
    }
  }
  return line;
}

// Robots out of range are grey (and crossed, see add_range_rings).
std::vector<Rgba> robot_fill(const SceneCache& cache, const FrameState& state) {
  std::vector<Rgba> fill = cache.robot_color;
  for (std::size_t m = 0; m < state.exhausted.size(); ++m) {
    if (state.exhausted[m]) fill[m] = palette::kExhausted;
  }
  return fill;
}

// Trails behind the robots (replay) or their whole paths (still): planned ones round
// obstacles, where the pose samples would cut the shelves' corners, else the logged ones.
void add_paths(const FrameInputs& in, SceneBuilder* b) {
  const int robots = in.scenario.fleet_size();
  if (!in.summary) {
    if (!(in.options.trail_seconds > 0.0) || in.log.poses.empty()) return;
    const double width = b->metres(kTrailWidth);
    for (int m = 0; m < robots; ++m) {
      Polyline trail =
          make_trail(in.log, m, in.t, in.options.trail_seconds, in.cache.robot_color[m], width);
      if (trail.points.size() >= 2) b->add_polyline(std::move(trail));
    }
    return;
  }
  const double width = b->metres(kTrailWidth) * 0.8;
  const bool planned = !in.scenario.obstacles.empty();
  for (int m = 0; m < robots; ++m) {
    Polyline path;
    if (planned) {
      path = make_planned_path(in.plan, m, in.cache.starts[m], in.cache.robot_color[m], width);
    }
    if (path.points.size() < 2 && !in.log.poses.empty()) {
      path = make_path(in.log, m, in.cache.robot_color[m], width);
    }
    if (path.points.size() >= 2) b->add_polyline(std::move(path));
  }
}

}  // namespace

bool draws_cells(const SceneCache& cache, const SceneOptions& options) {
  if (options.cells == CellMode::kAlways) return true;
  return options.cells == CellMode::kAuto && cache.relay_method && cache.zone_color.empty();
}

std::shared_ptr<const MapLayer> build_map_layer(const Scenario& scenario, const Plan& plan,
                                                const SceneCache& cache,
                                                const SceneOptions& options) {
  SceneBuilder b(scenario, plan, options);
  b.add_workspace(cache.workspace, cache.workspace_triangles, cache.pockets,
                  cache.pocket_triangles);
  const bool cells = draws_cells(cache, options);
  if (cells) b.add_cells(cache.cells, cache.cell_color);
  if (!cache.zone_color.empty()) b.add_zones(cache.zone_color);
  b.add_obstacles(cache.obstacles, cache.obstacle_triangles);
  b.add_trunk();
  if (!scenario.transfer_points.empty()) b.add_transfer_points();
  return std::make_shared<const MapLayer>(b.take_map(cells));
}

void add_agent_layer(const FrameInputs& in, SceneBuilder* b) {
  const SceneCache& cache = in.cache;
  const FrameState& state = in.state;
  if (!state.at_origin.empty()) b->add_origins(state.at_origin);
  b->add_goals(state.delivered_by, cache.robot_color);
  b->add_starts(cache.starts, cache.robot_color);
  b->add_ends(cache.robot_color);
  if (in.chain != nullptr) b->add_chain(*in.chain, cache.robot_color);
  b->add_relays(state.relay_count, cache.relay_throughput, state.relay_waiting, cache.robot_color);
  if (in.scenario.has_depot) b->add_depot();
  b->add_robots(state.pos, robot_fill(cache, state), cache.robot_scale);
  add_paths(in, b);
}

void add_overlay_layer(const FrameInputs& in, SceneBuilder* b) {
  const SceneCache& cache = in.cache;
  const FrameState& state = in.state;
  b->add_goal_marks(state.late, state.undelivered);
  // The ring and link line of every handoff highlighted in this frame.
  const auto& through = cache.relay_throughput;
  const int busiest = through.empty() ? 0 : *std::max_element(through.begin(), through.end());
  for (const HandoffPulse& p : state.pulses) {
    const HandoffEvent& h = cache.handoffs[p.handoff];
    b->add_handoff_pulse(in.plan.relays[h.relay], relay_half(through[h.relay], busiest),
                         state.pos[h.robot], cache.robot_color[h.robot], p.strength, h.event);
  }
  if (!state.range_left.empty()) b->add_range_rings(state.pos, state.range_left, state.exhausted);
  b->add_scale_bar();
  b->add_map_labels(state.pos, state.load, robot_fill(cache, state), cache.robot_color);
}

void add_hud_layer(const FrameInputs& in, SceneBuilder* b) {
  if (in.options.hud) b->add_hud(in.hud, draws_cells(in.cache, in.options));
  if (!in.options.title.empty()) b->add_title(in.options.title, in.options.subtitle);
}

Scene compose_scene(const FrameInputs& in) {
  SceneBuilder b(in.scenario, in.plan, in.options);
  const std::shared_ptr<const MapLayer>& cached = in.cache.map;
  const bool shared =
      cached != nullptr && b.fits(*cached) && cached->cells == draws_cells(in.cache, in.options);
  b.set_map(shared ? cached : build_map_layer(in.scenario, in.plan, in.cache, in.options));
  add_agent_layer(in, &b);
  add_overlay_layer(in, &b);
  add_hud_layer(in, &b);
  return b.take();
}

}  // namespace relayfleet::render
