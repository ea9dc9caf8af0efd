#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "planner/geometry/voronoi.hpp"
#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

// Trails fade from kTrailTail (oldest) to kTrailAlpha at the robot, in the robot's colour
// darkened by kTrailDarken so that light colours (sand, cyan) still show on their cell's tint.
constexpr float kTrailAlpha = 0.9F;
constexpr float kTrailTail = 0.1F;
constexpr float kTrailDarken = 0.25F;
// Whole paths in the summary image: opaque enough to follow, light enough to see overlaps.
constexpr float kPathAlpha = 0.55F;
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

// Pose samples bracketing t: index of the last sample at or before t (clamped) and the
// interpolation fraction towards the next one.
std::pair<int, double> bracket(const std::vector<sim::PoseSample>& poses, double t) {
  const auto it = std::upper_bound(poses.begin(), poses.end(), t,
                                   [](double v, const sim::PoseSample& s) { return v < s.t; });
  const int i = std::max(0, static_cast<int>(it - poses.begin()) - 1);
  if (i + 1 >= static_cast<int>(poses.size()) || t <= poses[i].t) return {i, 0.0};
  const double span = poses[i + 1].t - poses[i].t;
  return {i, span > 0.0 ? (t - poses[i].t) / span : 0.0};
}

Vec2 robot_position(const sim::SimLog& log, int robot, double t) {
  const auto [i, f] = bracket(log.poses, t);
  if (f == 0.0) return log.poses[i].pos[robot];
  return lerp(log.poses[i].pos[robot], log.poses[i + 1].pos[robot], f);
}

// Per relay: the packages waiting there at t and the robots that left them, in deposit order.
std::vector<std::vector<WaitingPackage>> waiting_at(const Plan& plan, const SceneCache& cache,
                                                    double t) {
  std::vector<std::vector<WaitingPackage>> waiting(plan.relays.size());
  for (const HandoffEvent& h : cache.handoffs) {
    if (h.at() > t) break;  // ordered by at()
    std::vector<WaitingPackage>& here = waiting[h.relay];
    for (const int k : h.packages) {
      if (h.kind == HandoffKind::kDeposit) {
        here.push_back({k, h.robot});
      } else {
        std::erase_if(here, [k](const WaitingPackage& w) { return w.package == k; });
      }
    }
  }
  return waiting;
}

// The handoffs highlighted at t: from the moment the packages change hands for `seconds`.
std::vector<HandoffPulse> pulses_at(const SceneCache& cache, double t, double seconds) {
  std::vector<HandoffPulse> pulses;
  if (!(seconds > 0.0)) return pulses;
  for (std::size_t i = 0; i < cache.handoffs.size(); ++i) {
    const double age = t - cache.handoffs[i].at();
    if (age < 0.0) break;  // ordered by at()
    if (age <= seconds) pulses.push_back({static_cast<int>(i), 1.0 - age / seconds});
  }
  return pulses;
}

// Everything about the run that changes with time, at one instant.
FrameState state_at(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                    const SceneCache& cache, double t) {
  FrameState s;
  s.delivered_by.assign(scenario.packages(), -1);
  s.relay_count.assign(plan.relays.size(), 0);
  if (log.poses.empty()) {
    s.pos = scenario.robots;
    s.load.assign(scenario.robots.size(), 0);
  } else {
    const auto [i, f] = bracket(log.poses, t);
    s.load = log.poses[i].load;
    for (int m = 0; m < scenario.fleet_size(); ++m) s.pos.push_back(robot_position(log, m, t));
    const double next = i + 1 < static_cast<int>(cache.fleet_odometry.size())
                            ? cache.fleet_odometry[i + 1]
                            : cache.fleet_odometry[i];
    s.fleet_distance = lerp(cache.fleet_odometry[i], next, f);
  }
  for (const sim::SimEvent& e : log.events) {
    const int n = static_cast<int>(e.packages.size());
    // Deposited packages wait from the end of the deposit; a pickup takes them at its start.
    if (e.kind == "deposit" && e.relay >= 0 && e.t <= t) s.relay_count[e.relay] += n;
    if (e.kind == "pickup" && e.relay >= 0 && e.t_start <= t) s.relay_count[e.relay] -= n;
    if (e.kind == "deliver" && e.t <= t) {
      for (int p : e.packages) s.delivered_by[p] = e.robot;
    }
  }
  for (int& c : s.relay_count) c = std::max(c, 0);
  if (!scenario.origins.empty()) {
    // A package leaves its origin when a pickup away from any relay starts.
    s.at_origin.assign(scenario.packages(), true);
    for (const sim::SimEvent& e : log.events) {
      if (e.kind != "pickup" || e.relay >= 0 || e.t_start > t) continue;
      for (int p : e.packages) s.at_origin[p] = false;
    }
  }
  if (!cache.handoffs.empty()) s.relay_waiting = waiting_at(plan, cache, t);
  s.delivered = static_cast<int>(
      std::count_if(s.delivered_by.begin(), s.delivered_by.end(), [](int r) { return r >= 0; }));
  if (scenario.has_limits()) {
    const auto [i, f] = log.poses.empty() ? std::pair<int, double>{-1, 0.0} : bracket(log.poses, t);
    limits_state_at(scenario, log, cache, t, i, f, &s);
  }
  return s;
}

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

// Zones replace the cells: they are what confines the robots, and robots take their colours.
bool draw_cells(const SceneCache& cache, const SceneOptions& options) {
  if (options.cells == CellMode::kAlways) return true;
  return options.cells == CellMode::kAuto && cache.relay_method && cache.zone_color.empty();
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

// Robots out of range are grey (and crossed, see add_range_rings).
std::vector<Rgba> robot_fill(const SceneCache& cache, const FrameState& state) {
  std::vector<Rgba> fill = cache.robot_color;
  for (std::size_t m = 0; m < state.exhausted.size(); ++m) {
    if (state.exhausted[m]) fill[m] = palette::kExhausted;
  }
  return fill;
}

// The ring and link line of every handoff highlighted in this frame.
void add_pulses(const Plan& plan, const SceneCache& cache, const FrameState& state,
                SceneBuilder* b) {
  const auto& through = cache.relay_throughput;
  const int busiest = through.empty() ? 0 : *std::max_element(through.begin(), through.end());
  for (const HandoffPulse& p : state.pulses) {
    const HandoffEvent& h = cache.handoffs[p.handoff];
    b->add_handoff_pulse(plan.relays[h.relay], relay_half(through[h.relay], busiest),
                         state.pos[h.robot], cache.robot_color[h.robot], p.strength, h.event);
  }
}

// The parts every scene shares: layout, workspace, cells, trunk, markers and the HUD frame;
// `chain`, when given, is highlighted (the summary's).
Scene compose(const Scenario& scenario, const Plan& plan, const SceneCache& cache,
              const FrameState& state, const SceneOptions& options, const HudInfo& hud,
              const PackageChain* chain = nullptr) {
  SceneBuilder b(scenario, plan, options);
  b.add_workspace(cache.workspace);
  if (draw_cells(cache, options)) b.add_cells(cache.cells, cache.cell_color);
  if (!cache.zone_color.empty()) b.add_zones(cache.zone_color);
  b.add_trunk();
  if (!scenario.transfer_points.empty()) b.add_transfer_points();
  if (!state.at_origin.empty()) b.add_origins(state.at_origin);
  b.add_goals(state.delivered_by, cache.robot_color);
  b.add_goal_marks(state.late, state.undelivered);
  b.add_starts(cache.starts, cache.robot_color);
  b.add_ends(cache.robot_color);
  if (chain != nullptr) b.add_chain(*chain, cache.robot_color);
  b.add_relays(state.relay_count, cache.relay_throughput, state.relay_waiting, cache.robot_color);
  add_pulses(plan, cache, state, &b);
  if (scenario.has_depot) b.add_depot();
  const std::vector<Rgba> fill = robot_fill(cache, state);
  b.add_robots(state.pos, fill, cache.robot_scale);
  if (!state.range_left.empty()) b.add_range_rings(state.pos, state.range_left, state.exhausted);
  b.add_scale_bar();
  b.add_map_labels(state.pos, state.load, fill, cache.robot_color);
  if (options.hud) b.add_hud(hud, draw_cells(cache, options));
  if (!options.title.empty()) b.add_title(options.title, options.subtitle);
  return b.take();
}

}  // namespace

SceneCache prepare_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log) {
  SceneCache cache;
  cache.workspace = geometry::counter_clockwise(scenario.workspace);
  cache.relay_method = !plan.generators.empty();
  const std::vector<Vec2>& generators = cache.relay_method ? plan.generators : scenario.robots;
  const geometry::VoronoiDiagram diagram = geometry::compute_voronoi(generators, cache.workspace);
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
  Scene scene = compose(scenario, plan, cache, state, options, hud);
  if (options.trail_seconds > 0.0 && !log.poses.empty()) {
    const double width = trail_width(scene);
    for (int m = 0; m < scenario.fleet_size(); ++m) {
      Polyline trail = make_trail(log, m, t, options.trail_seconds, cache.robot_color[m], width);
      if (trail.points.size() >= 2) scene.polylines.push_back(std::move(trail));
    }
  }
  return scene;
}

Scene build_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log, double t,
                  const SceneOptions& options) {
  return build_scene(scenario, plan, log, prepare_scene(scenario, plan, log), t, options);
}

Scene build_summary_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                          const SceneOptions& options) {
  const SceneCache cache = prepare_scene(scenario, plan, log);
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
  Scene scene =
      compose(scenario, plan, cache, state, options, hud, chosen >= 0 ? &chains[chosen] : nullptr);
  const double width = trail_width(scene) * 0.8;
  for (int m = 0; m < scenario.fleet_size() && !log.poses.empty(); ++m) {
    Polyline path = make_path(log, m, cache.robot_color[m], width);
    if (path.points.size() >= 2) scene.polylines.push_back(std::move(path));
  }
  return scene;
}

}  // namespace relayfleet::render
