#pragma once
// Stage one of rendering (docs/design.md §6): a GL-free draw list of what one frame shows, built
// from a Scenario, its Plan and a SimLog at sim time t. draw.hpp turns it into pixels; tests read
// it.
//
// Coordinates: world items are in metres; screen items are in "frame units" with the origin at
// the frame's top-left corner, y down, 1 unit = the frame height (so x runs to the aspect
// ratio). Sizing markers and text in frame units keeps a frame's look the same at 720p and 1080p.
//
// Colours are colour-blind safe:
// - robots and their Voronoi cells: Paul Tol's "muted" qualitative scheme (9 colours; Tol,
//   "Colour Schemes", SRON/EPS/TN/09-002), chosen so neighbouring cells differ (greedy colouring);
//   the robots of one zone take shades of its colour (its hue, their lightness spread apart), and
//   a robot's shade is used for everything of it: disc, id tag, start triangle, trail, goals;
// - accents from Okabe & Ito's palette: orange E69F00 for a relay holding packages, bluish green
//   009E73 for the delivered progress bar;
// - everything else is neutral grey/black, and no state is shown by colour alone: pending goals
//   are hollow, delivered ones filled; a busy relay also carries its count.
// - operating limits (docs/design.md §9, docs/renderer.md) add Okabe–Ito vermillion D55E00 for
//   what went wrong, always with a shape: a ring round a late goal, a cross on a goal never
//   delivered and on a robot out of range; the range left is a blue 0072B2 ring round a robot.
// - obstacles (walls, shelves; docs/renderer.md) are a dark neutral grey with a darker outline:
//   neutral, so no robot colour and no accent is confused with them, and darker than both the
//   workspace and the background, so they read as solid at any size.
// - handoffs (docs/renderer.md) use the robots' colours: a package waiting at a relay is a square
//   in the colour of the robot that left it there, a deposit or pickup rings the relay in the
//   robot's colour, and the still's highlighted chain draws each leg in its carrier's colour.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "render/handoffs.hpp"
#include "sim/log.hpp"

namespace relayfleet::render {

/// Straight (not premultiplied) RGBA, components in [0, 1].
struct Rgba {
  float r = 0.0F;
  float g = 0.0F;
  float b = 0.0F;
  float a = 1.0F;
};

/// 0xRRGGBB with alpha in [0, 1].
constexpr Rgba rgb_hex(unsigned hex, float alpha = 1.0F) {
  return {static_cast<float>((hex >> 16) & 0xFFU) / 255.0F,
          static_cast<float>((hex >> 8) & 0xFFU) / 255.0F, static_cast<float>(hex & 0xFFU) / 255.0F,
          alpha};
}

namespace palette {
// Paul Tol "muted": indigo, cyan, teal, green, olive, sand, rose, wine, purple.
inline constexpr std::array<Rgba, 9> kRobots = {
    rgb_hex(0x332288), rgb_hex(0x88CCEE), rgb_hex(0x44AA99), rgb_hex(0x117733), rgb_hex(0x999933),
    rgb_hex(0xDDCC77), rgb_hex(0xCC6677), rgb_hex(0x882255), rgb_hex(0xAA4499)};
inline constexpr Rgba kBackground = rgb_hex(0xE9EAEC);  // around the workspace and HUD panel
inline constexpr Rgba kWorkspace = rgb_hex(0xFFFFFF);
inline constexpr Rgba kInk = rgb_hex(0x222222);       // depot, outlines, HUD text
inline constexpr Rgba kMutedInk = rgb_hex(0x666666);  // secondary text, cell edges
inline constexpr Rgba kTrunk = rgb_hex(0x3A3F47, 0.45F);
inline constexpr Rgba kRelayBusy = rgb_hex(0xE69F00);  // Okabe–Ito orange
inline constexpr Rgba kProgress = rgb_hex(0x009E73);   // Okabe–Ito bluish green
inline constexpr float kCellTint = 0.16F;              // alpha of a cell's fill
// Operating limits: zones take the robots' colours (tinted like cells); marks of trouble.
inline constexpr float kZoneTint = 0.16F;              // alpha of a zone's fill
inline constexpr Rgba kAlarm = rgb_hex(0xD55E00);      // Okabe–Ito vermillion
inline constexpr Rgba kRangeLeft = rgb_hex(0x0072B2);  // Okabe–Ito blue: the range ring
inline constexpr Rgba kTrack = rgb_hex(0xC8CACE);      // empty part of rings and bars
inline constexpr Rgba kExhausted = rgb_hex(0xB4B4B4);  // fill of a robot out of range
// Walls and shelves.
inline constexpr Rgba kObstacle = rgb_hex(0x5C6169);      // fill
inline constexpr Rgba kObstacleEdge = rgb_hex(0x2E3238);  // outline
}  // namespace palette

/// Draw order: lower layers first; within a layer polygons, then polylines, then discs. Text is
/// always drawn last, on top of everything.
enum Layer : int {
  kLayerWorkspace = 10,
  kLayerCells = 20,
  kLayerZones = 22,  // zone tints (scenarios with zones)
  kLayerCellEdges = 25,
  kLayerZoneEdges = 27,
  kLayerPockets = 28,    // a workspace that is not convex: what its hull adds, and its outline
  kLayerObstacles = 29,  // walls and shelves, over cells and zones
  kLayerTrunk = 30,
  kLayerTransferPoints = 32,  // the scenario's fixed transfer points (general form)
  kLayerTrails = 40,
  kLayerOriginLinks = 42,  // a faint line from a package still at its origin to its goal
  kLayerChain = 45,        // the still's highlighted package chain and the ring at its end
  kLayerGoals = 50,
  kLayerOrigins = 51,       // packages still waiting at their origins
  kLayerStarts = 52,        // each robot's start marker, and its end's
  kLayerGoalMarks = 55,     // late rings and never-delivered crosses on goals
  kLayerHandoffLinks = 58,  // a handoff's link line from the robot to the point
  kLayerRelays = 60,
  kLayerHandoffs = 65,  // handoff ring pulses; the stacks of packages waiting go one above
  kLayerDepot = 70,
  kLayerRobots = 80,
  kLayerBattery = 85,  // range rings round robots and crosses on robots out of range
  kLayerLabels = 90,   // text attached to world things (relay counts, robot ids and loads)
  kLayerHud = 100,     // screen-space HUD, legend and titles
};

/// Layers below this one are the same in every frame of a replay (workspace, obstacles, cells,
/// zones, trunk): the map layer (MapLayer), built once per replay; the renderer draws them once
/// and reuses the result while their geometry does not change.
constexpr int kFirstDynamicLayer = kLayerTrails;

enum class Space { kWorld, kScreen };

/// A convex polygon, either orientation; or, with `triangles`, any simple polygon.
struct FilledPolygon {
  std::vector<Vec2> points;
  Rgba color;
  int layer = kLayerWorkspace;
  int ref = -1;  // id of what it draws within its layer (robot, goal, relay, cell), -1 = none
  Space space = Space::kWorld;
  // Empty: `points` is convex and its edges are anti-aliased. Else index triples into `points`
  // (triangulate) filled as they are, without anti-aliased edges: give it an outline.
  std::vector<int> triangles{};
};

/// A line of constant width with mitred joins; `alpha` (empty, or one per point) scales the
/// colour's alpha along the line, which is how trails fade.
struct Polyline {
  std::vector<Vec2> points{};  // {} so that designated initializers may leave it out
  double width = 1.0;          // m in world space, frame units in screen space
  Rgba color;
  std::vector<float> alpha{};
  bool closed = false;
  int layer = kLayerTrunk;
  int ref = -1;  // trunk edge index, robot id for trails and paths, -1 = none
  Space space = Space::kWorld;
};

/// A filled disc with an optional outline drawn inside its radius.
struct Disc {
  Vec2 center;
  double radius = 1.0;  // m (world) or frame units (screen)
  Rgba fill;
  double outline_width = 0.0;  // same unit as radius; 0 = no outline
  Rgba outline;
  int layer = kLayerRobots;
  int ref = -1;  // robot id or goal id
  Space space = Space::kWorld;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBottom };

/// ASCII text (the Hershey fonts have no other glyphs) anchored at `pos`.
struct TextItem {
  std::string text;
  Vec2 pos;            // m (world) or frame units (screen)
  double size = 0.02;  // frame units: height of a capital letter
  Rgba color;
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kBottom;
  bool halo = false;  // a light outline so text stays legible over the map
  bool bold = false;
  int layer = kLayerHud;
  int ref = -1;
  Space space = Space::kScreen;
};

/// An axis-aligned rectangle in frame units (x right, y down).
struct ScreenBox {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 1.0;
  double y1 = 1.0;
};

/// The map layer (docs/renderer.md, "Layers"): what a replay's frames share — workspace,
/// obstacles, cells, zones, trunk, transfer points — laid out for one frame layout. Built once
/// per replay (prepare_scene) and shared by every Scene drawn with that layout; the drawer
/// tessellates it once.
struct MapLayer {
  geometry::Box world_view;  // m, the layout it was built for (Scene's fields of the same names)
  ScreenBox map_area;
  double aspect = 16.0 / 9.0;
  bool cells = false;  // it draws the Voronoi cells
  std::vector<FilledPolygon> polygons;
  std::vector<Polyline> polylines;
  std::vector<Disc> discs;
};

struct Scene {
  geometry::Box world_view;    // m, the world box the map shows (workspace plus a margin)
  ScreenBox map_area;          // frame units, where world_view is fitted (aspect preserved)
  double aspect = 16.0 / 9.0;  // frame width / height the scene was laid out for
  Rgba background = palette::kBackground;
  // The static map, drawn below everything else (its layers are below kFirstDynamicLayer);
  // null for a scene without one. The lists below hold the rest: what changes with time.
  std::shared_ptr<const MapLayer> map;
  std::vector<FilledPolygon> polygons;
  std::vector<Polyline> polylines;
  std::vector<Disc> discs;
  std::vector<TextItem> texts;
  // Where text went (frame units), for tests and for whoever places more: every map label
  // placed (relay counts, robot ids and loads) and the scale bar's label; no two overlap.
  std::vector<ScreenBox> labels;
  ScreenBox panel{0.0, 0.0, 0.0, 0.0};  // the HUD panel's text area; empty (x1 = x0) without HUD
};

/// The world-to-frame-units map: frame = offset + scale * (x, -y) (frame y points down).
struct ViewFit {
  double scale = 1.0;  // frame units per metre
  double offset_x = 0.0;
  double offset_y = 0.0;
  Vec2 to_frame(Vec2 world) const {
    return {offset_x + scale * world.x, offset_y - scale * world.y};
  }
};

/// Fits `world` into `area`, centred, preserving aspect. draw.cpp and the scene builder share it.
ViewFit fit_view(const geometry::Box& world, const ScreenBox& area);

enum class CellMode { kAuto, kAlways, kNever };

struct SceneOptions {
  double aspect = 16.0 / 9.0;        // frame width / height
  double trail_seconds = 60.0;       // s of sim time of trail behind each robot, 0 = none
  double handoff_seconds = 20.0;     // s of sim time a handoff's ring and link line last, 0 = none
  CellMode cells = CellMode::kAuto;  // kAuto: only for relay methods (plan has generators)
                                     // and scenarios without zones (zones replace the cells)
  bool hud = true;                   // HUD and legend in a panel right of the map
  std::string title;                 // drawn above the map when not empty (comparison panels)
  std::string subtitle;              // a smaller second title line, e.g. the run's figures
  std::string footer;                // one extra HUD line (e.g. the playback speed)
};

/// What every frame of one run shares, computed once: the map layer, cells, colours, odometry.
struct SceneCache {
  std::vector<Vec2> workspace;  // ccw
  // Walls and shelves (docs/renderer.md, "Obstacles"), and a workspace that is not convex.
  std::vector<std::vector<Vec2>> obstacles;          // ccw, m
  std::vector<std::vector<int>> obstacle_triangles;  // per obstacle: empty when convex
  std::vector<int> workspace_triangles;              // empty when the workspace is convex
  std::vector<std::vector<Vec2>> pockets;            // hull minus workspace, ccw, m
  std::vector<std::vector<int>> pocket_triangles;    // per pocket
  // The map layer for the layout prepare_scene was given; build_scene builds its own for
  // another layout.
  std::shared_ptr<const MapLayer> map;
  std::vector<std::vector<Vec2>> cells;  // Voronoi cell polygons of the generators
  std::vector<Rgba> cell_color;          // per cell
  std::vector<Rgba> robot_color;         // per robot: its cell's colour, or a shade of its zone's
  std::vector<Vec2> starts;              // m, per robot: where it starts (first pose sample)
  std::vector<double> fleet_odometry;    // m, fleet distance at each pose sample
  bool relay_method = false;             // the plan has generators (relays, cells)
  double end_time = 0.0;                 // s, last pose or event
  // Operating limits (docs/design.md §9); empty or false for a scenario without them.
  std::vector<Rgba> zone_color;                     // per scenario zone; its robots take it
  std::vector<std::vector<double>> robot_odometry;  // m, per pose sample and robot (ranges only)
  std::vector<double> odometry_scale;  // per robot: logged / pose odometry (1 without a log)
  std::vector<double> exhausted_at;    // s, per robot: its battery_exhausted event, or kUnlimited
  bool any_late = false;               // some package is delivered after the deadline
  bool any_undelivered = false;        // some package never reaches its goal
  // Handoffs (docs/renderer.md); empty for a run that hands nothing over.
  std::vector<HandoffEvent> handoffs;  // deposits and pickups at relays, by time on the map
  std::vector<int> relay_throughput;   // per relay: packages deposited at its point in the run
  // The general form (docs/design.md §1); a mixed fleet has more than one kind.
  std::vector<RobotKind> kinds;     // robot_kinds(scenario)
  std::vector<double> kind_scale;   // per kind: disc radius / the standard robot's
  std::vector<double> robot_scale;  // per robot: its kind's scale (all 1 for one kind)
};

/// Precomputes a SceneCache, its map layer laid out for `options` (aspect, HUD, title, cells).
/// Precondition: check_log_matches(scenario, plan, log) passed.
SceneCache prepare_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                         const SceneOptions& options = {});

/// The frame at sim time `t` (s): robots interpolated between pose samples, goals delivered by
/// their deliver events, relay counts from deposits minus pickups, trails of the last
/// options.trail_seconds, HUD (time, fleet distance so far from the poses, delivered/total,
/// method) and legend. With limits (docs/renderer.md): zones, each robot's range left as a ring
/// (from the distance its pose samples cover up to t), robots out of range from their
/// battery_exhausted event on, late goals, goals never delivered (from the end of the run on),
/// and the deadline with the time left. The scene shares cache.map when it was laid out for
/// `options`. With handoffs: packages waiting at a point as a stack in
/// the colours of the robots that left them, and for options.handoff_seconds after each deposit
/// or pickup a fading ring at the point and a link line between it and the robot.
Scene build_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                  const SceneCache& cache, double t, const SceneOptions& options);

/// Convenience form that prepares its own cache (slower when called per frame).
Scene build_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log, double t,
                  const SceneOptions& options);

/// The final state with every robot's whole path, relays labelled with the packages they
/// relayed in total, and a HUD with the summary (fleet distance, makespan, violations); with
/// ranges, a bar per robot of the share of its range it used. With handoffs, the chain of the
/// package with the most legs (pick_chain) as a polyline depot -> points -> goal, each leg in
/// its carrier's colour, with its chain_caption in the HUD.
Scene build_summary_scene(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                          const SceneOptions& options);

}  // namespace relayfleet::render
