#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "planner/geometry/polygon.hpp"
#include "planner/geometry/voronoi.hpp"
#include "render/scene_layers.hpp"
#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

// Walls and shelves, and a workspace that is not convex, cut into the triangles the drawer fills.
void prepare_obstacles(const Scenario& scenario, SceneCache* cache) {
  if (!geometry::is_convex(cache->workspace)) {
    cache->workspace_triangles = geometry::triangulate(cache->workspace);
    cache->pockets = geometry::hull_pockets(cache->workspace);
    for (const std::vector<Vec2>& p : cache->pockets) {
      cache->pocket_triangles.push_back(geometry::triangulate(p));
    }
  }
  for (const std::vector<Vec2>& o : scenario.obstacles) {
    cache->obstacles.push_back(geometry::counter_clockwise(o));
    const std::vector<Vec2>& ccw = cache->obstacles.back();
    cache->obstacle_triangles.push_back(geometry::is_convex(ccw) ? std::vector<int>{}
                                                                 : geometry::triangulate(ccw));
  }
}

// Characters a line of the chain's caption holds in the HUD panel (Hershey simplex at the
// legend's size is ~0.8 cap heights a character).
constexpr std::size_t kCaptionChars = 26;

// The cells' colours: neighbouring cells differ where the palette allows (greedy_colouring).
std::vector<int> colour_cells(const geometry::VoronoiDiagram& diagram, int colours) {
  std::vector<std::vector<int>> neighbours(diagram.cells.size());
  for (std::size_t c = 0; c < diagram.cells.size(); ++c) {
    for (int nb : diagram.cells[c].edge_neighbor) {
      if (nb >= 0) neighbours[c].push_back(nb);
    }
  }
  return greedy_colouring(neighbours, colours);
}

std::string format_distance(double metres) {
  char buf[48];
  if (metres < 1000.0) {
    std::snprintf(buf, sizeof buf, "%.0f m", metres);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f km", metres / 1000.0);
  }
  return buf;
}

std::string format_seconds(double s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

std::string world_line(const Scenario& scenario) {
  std::string line = scenario.world.empty() ? "hand-written" : scenario.world;
  if (scenario.seed != 0) line += ", seed " + std::to_string(scenario.seed);
  return line;
}

int count(const std::vector<bool>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

// The HUD of a scenario with limits: the compact layout and the marks the run shows.
void set_limits_hud(const Scenario& scenario, const SceneCache& cache, HudInfo* hud) {
  hud->compact = true;
  hud->limits.zones = scenario.has_zones();
  hud->limits.voronoi_zones = scenario.zone_kind == ZoneKind::kVoronoi;
  hud->limits.range = !scenario.range.empty();
  hud->limits.exhausted = std::any_of(cache.exhausted_at.begin(), cache.exhausted_at.end(),
                                      [](double t) { return t < kUnlimited; });
  hud->limits.late = cache.any_late;
  hud->limits.undelivered = cache.any_undelivered;
}

// "deadline 300.0 s" with the time left, or how long ago it passed in vermillion.
HudRow deadline_row(double deadline, double t) {
  HudRow row{"deadline " + format_seconds(deadline), "", palette::kInk, true};
  if (t <= deadline) {
    row.value = format_seconds(deadline - t) + " left";
  } else {
    row.value = format_seconds(t - deadline) + " over";
    row.colour = palette::kAlarm;
  }
  return row;
}

}  // namespace

SceneCache prepare_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                         const SceneOptions& options) {
  SceneCache cache;
  cache.workspace = geometry::counter_clockwise(scenario.workspace);
  prepare_obstacles(scenario, &cache);
  cache.relay_method = !plan.generators.empty();
  const std::vector<Vec2>& generators = cache.relay_method ? plan.generators : scenario.robots;
  // The cells of a workspace that is not convex are cut from its hull; the map covers the rest.
  const geometry::VoronoiDiagram diagram = geometry::compute_voronoi(
      generators,
      cache.workspace_triangles.empty() ? cache.workspace : geometry::convex_hull(cache.workspace));
  const std::vector<int> colour = colour_cells(diagram, static_cast<int>(palette::kRobots.size()));
  const int robots = scenario.fleet_size();
  for (int m = 0; m < robots; ++m) {
    cache.robot_color.push_back(palette::kRobots[m % palette::kRobots.size()]);
  }
  for (std::size_t c = 0; c < diagram.cells.size(); ++c) {
    cache.cells.push_back(diagram.cells[c].polygon);
    cache.cell_color.push_back(palette::kRobots[colour[c]]);
    const int robot = c < plan.cell_robot.size() ? plan.cell_robot[c]
                      : cache.relay_method       ? -1
                                                 : static_cast<int>(c);
    if (robot >= 0 && robot < robots && !diagram.cells[c].polygon.empty()) {
      cache.robot_color[robot] = cache.cell_color[c];
    }
  }
  cache.starts = log.poses.empty() ? scenario.robots : log.poses.front().pos;
  double fleet = 0.0;
  for (std::size_t i = 0; i < log.poses.size(); ++i) {
    for (int m = 0; i > 0 && m < robots; ++m) {
      fleet += distance(log.poses[i - 1].pos[m], log.poses[i].pos[m]);
    }
    cache.fleet_odometry.push_back(fleet);
  }
  if (!log.poses.empty()) cache.end_time = log.poses.back().t;
  for (const sim::SimEvent& e : log.events) cache.end_time = std::max(cache.end_time, e.t);
  if (scenario.has_limits()) prepare_limits(scenario, log, &cache);
  cache.kinds = robot_kinds(scenario);
  cache.kind_scale = kind_scales(cache.kinds, robots, &cache.robot_scale);
  cache.handoffs = extract_handoffs(plan, log);
  if (!cache.handoffs.empty()) cache.relay_throughput = relay_throughput(plan, cache.handoffs);
  cache.map = build_map_layer(scenario, plan, cache, options);
  return cache;
}

Scene build_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                  const SceneCache& cache, double t, const SceneOptions& options) {
  FrameState state = state_at(scenario, plan, log, cache, t);
  state.pulses = pulses_at(cache, t, options.handoff_seconds);
  HudInfo hud;
  hud.heading = "relayfleet replay";
  hud.method = plan.method;
  hud.world = world_line(scenario);
  hud.rows = {
      {"time", format_seconds(t)},
      {"fleet distance", format_distance(state.fleet_distance)},
      {"delivered", std::to_string(state.delivered) + " / " + std::to_string(scenario.packages())}};
  hud.progress = scenario.packages() > 0 ? static_cast<double>(state.delivered) /
                                               static_cast<double>(scenario.packages())
                                         : 1.0;
  hud.footer = options.footer;
  hud.handoffs = !cache.handoffs.empty();
  if (scenario.has_limits()) {
    set_limits_hud(scenario, cache, &hud);
    // time | fleet distance, the deadline on a line of its own, delivered | late, out of range.
    hud.rows[2].progress = true;
    if (scenario.deadline < kUnlimited) {
      hud.rows.insert(hud.rows.begin() + 2, deadline_row(scenario.deadline, t));
      hud.rows.push_back({"late", std::to_string(count(state.late))});
    }
    if (!scenario.range.empty()) {
      hud.rows.push_back({"out of range", std::to_string(count(state.exhausted)) + " / " +
                                              std::to_string(scenario.fleet_size()) + " robots"});
    }
  }
  set_general_hud(scenario, cache, &hud);
  if (hud.compact && !scenario.has_limits()) hud.rows[2].progress = true;
  return compose_scene({scenario, plan, log, cache, state, options, hud, t});
}

Scene build_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log, double t,
                  const SceneOptions& options) {
  return build_scene(scenario, plan, log, prepare_scene(scenario, plan, log, options), t, options);
}

Scene build_summary_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                          const SceneOptions& options) {
  const SceneCache cache = prepare_scene(scenario, plan, log, options);
  FrameState state = state_at(scenario, plan, log, cache, cache.end_time);
  // A summary labels each relay with everything that passed through it, not what is left.
  std::fill(state.relay_count.begin(), state.relay_count.end(), 0);
  for (const sim::SimEvent& e : log.events) {
    if (e.kind == "deposit" && e.relay >= 0) {
      state.relay_count[e.relay] += static_cast<int>(e.packages.size());
    }
  }
  const double distance =
      log.summary.fleet_distance > 0.0 ? log.summary.fleet_distance : state.fleet_distance;
  HudInfo hud;
  hud.heading = "relayfleet summary";
  hud.method = plan.method;
  hud.world = world_line(scenario);
  hud.rows = {
      {"fleet distance", format_distance(distance)},
      {"predicted", format_distance(plan.predicted.fleet_distance)},
      {"makespan", format_seconds(log.summary.makespan)},
      {"delivered", std::to_string(state.delivered) + " / " + std::to_string(scenario.packages())}};
  hud.progress = scenario.packages() > 0 ? static_cast<double>(state.delivered) /
                                               static_cast<double>(scenario.packages())
                                         : 1.0;
  hud.footer = std::to_string(log.summary.violations) + " violations";
  hud.summary = true;
  hud.handoffs = !cache.handoffs.empty();
  if (scenario.has_limits()) {
    set_limits_hud(scenario, cache, &hud);
    // fleet distance | predicted, makespan | deadline, delivered | late; then range use.
    hud.rows[3].progress = true;
    if (scenario.deadline < kUnlimited) {
      const int late = count(state.late);
      hud.rows.insert(hud.rows.begin() + 3, {"deadline", format_seconds(scenario.deadline),
                                             late > 0 ? palette::kAlarm : palette::kInk});
      hud.rows.push_back(
          {"late", std::to_string(late), late > 0 ? palette::kAlarm : palette::kInk});
    }
    hud.range_use = final_range_use(scenario, log, cache);
    hud.robot_colour = cache.robot_color;
  }
  set_general_hud(scenario, cache, &hud);
  if (hud.compact && !scenario.has_limits()) hud.rows[3].progress = true;
  const std::vector<PackageChain> chains =
      hud.handoffs ? extract_chains(scenario, plan, log) : std::vector<PackageChain>{};
  const int chosen = pick_chain(chains);
  if (chosen >= 0) {
    // The chain's caption needs the compact HUD's room (a run with limits has it already).
    if (!hud.compact) {
      set_limits_hud(scenario, cache, &hud);
      hud.rows[3].progress = true;
    }
    hud.chain_caption = chain_caption(chains[chosen], kCaptionChars);
    for (const ChainLeg& leg : chains[chosen].legs) {
      hud.chain_colours.push_back(cache.robot_color[leg.robot]);
    }
  }
  return compose_scene({scenario, plan, log, cache, state, options, hud, cache.end_time, true,
                        chosen >= 0 ? &chains[chosen] : nullptr});
}

}  // namespace relayfleet::render
