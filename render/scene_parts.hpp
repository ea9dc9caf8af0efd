#pragma once
// Internal to render/: the state a frame shows (FrameState, frame_state.cpp), the layout of a
// frame and how each thing on it looks (SceneBuilder: workspace, obstacles, cells, trunk,
// markers, HUD, legend). scene_layers.cpp decides what goes in which layer and in what order;
// scene.cpp what the HUD says. Sizes are in frame units (see scene.hpp) and converted to metres
// here.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/scene.hpp"

namespace relayfleet::render {

// Width of a trail in frame units; whole paths in the summary are a little thinner.
constexpr double kTrailWidth = 0.0042;

// Layout, frame units (1 = frame height).
constexpr double kMargin = 0.025;     // around the map
constexpr double kPanelWidth = 0.47;  // HUD panel right of the map: ~340 px at 720p
constexpr double kTitleHeight = 0.1;  // strip above the map for a panel title and subtitle
constexpr double kScaleStrip = 0.03;  // strip below the map for the scale bar
constexpr double kTextPad = 0.01;     // text keeps this far from the frame's right edge

// Marker sizes, frame units: a robot is ~19 px across at 720p, big enough for its load digit.
constexpr double kRobotRadius = 0.0135;
constexpr double kGoalRadius = 0.0055;
constexpr double kOutline = 0.0017;
constexpr double kDepotHalf = 0.015;
constexpr double kRelayHalf = 0.012;
constexpr double kTrunkMin = 0.0022;  // width of a flow-1 edge (max flow gets kTrunkMax)
constexpr double kTrunkMax = 0.0095;
constexpr double kCellEdge = 0.0012;
constexpr double kWorkspaceEdge = 0.0025;
// An obstacle's outline: thin, since a warehouse's shelves may be a few pixels across; never
// more than this share of the obstacle's narrowest side.
constexpr double kObstacleEdge = 0.0011;
constexpr double kObstacleEdgeShare = 0.2;

// Text sizes, frame units of capital height: 0.0165 is ~12 px at 720p, 18 px at 1080p.
constexpr double kSmallText = 0.0165;
constexpr double kValueText = 0.027;
constexpr double kMethodText = 0.036;
constexpr double kLabelText = 0.0155;
constexpr double kLoadText = 0.0125;
// A HUD value's baseline below its label's: clear of the label's descenders and the value's
// tallest glyphs (/ in "3 / 18").
constexpr double kValueDrop = 0.045;

constexpr Rgba kWhite = rgb_hex(0xFFFFFF);

// Legend rows: a swatch at the left, its meaning beside it.
constexpr double kLegendStep = 0.041;   // frame units between rows
constexpr double kSwatchX = 0.016;      // swatch centre, from the HUD's left edge
constexpr double kLegendTextX = 0.045;  // text start, from the HUD's left edge
constexpr double kCompactStep = 0.031;  // between rows of the compact HUD's legend

// Operating limits: zone outlines and the range ring round a robot.
constexpr double kZoneEdge = 0.0022;
constexpr double kRingGap = 0.001;  // between a robot's disc and its ring
constexpr double kRingWidth = 0.004;

// Handoffs (docs/renderer.md): a point's diamond grows with the packages through it; packages
// waiting there are small squares stacked two wide above it; a handoff rings the point.
constexpr double kRelayGrowth = 0.8;    // the busiest point's diamond is (1 + this) x kRelayHalf
constexpr double kStackHalf = 0.0045;   // half side of a waiting package's square
constexpr double kStackPitch = 0.0104;  // between squares of a stack
constexpr int kStackMax = 8;            // squares drawn at most; the count label gives the number
constexpr double kPulseWidth = 0.0032;  // the ring of a handoff
constexpr double kLinkWidth = 0.004;    // the link line between a robot and the point
constexpr double kChainWidth = 0.008;   // a leg of the still's highlighted chain
constexpr double kChainCasing = 0.002;  // white edge on each side of a leg
constexpr double kChainEdge = 0.0012;   // and a dark one outside it

// Map labels (scene_labels.cpp): ids on tags in the robot's colour, start markers, scale bar.
constexpr double kIdText = 0.0125;     // capital height of a robot's id
constexpr double kTagPad = 0.0008;     // between an id's ink box and its tag's edge
constexpr double kLabelGap = 0.002;    // between a label and the marker it names
constexpr double kStartHalf = 0.0085;  // circumradius of a robot's start triangle

inline bool is_light(Rgba c) { return 0.2126F * c.r + 0.7152F * c.g + 0.0722F * c.b > 0.55F; }

inline Rgba with_alpha(Rgba c, float a) {
  c.a = a;
  return c;
}

/// The colour with its red, green and blue scaled by 1 - by (lines in light robot colours).
inline Rgba darker(Rgba c, float by) {
  for (float* v : {&c.r, &c.g, &c.b}) *v *= 1.0F - by;
  return c;
}

/// A shade of `base` for robot i of k sharing it (the robots of one zone): the same hue and
/// saturation, the lightness spread evenly round the base's; k = 1 gives `base`.
Rgba shade(Rgba base, int i, int k);

/// Half diagonal of a relay's diamond, frame units: kRelayHalf where nothing passed, growing
/// with the square root of the point's share of the busiest point's packages.
double relay_half(int throughput, int busiest);

/// A package waiting at a relay and the robot that left it there.
struct WaitingPackage {
  int package = -1;
  int robot = -1;
};

/// A handoff whose highlight shows in this frame.
struct HandoffPulse {
  int handoff = -1;       // index into SceneCache::handoffs
  double strength = 0.0;  // 1 when the packages change hands, fading to 0
};

/// Everything about a run that changes with time, at one instant.
struct FrameState {
  std::vector<Vec2> pos;          // m, per robot
  std::vector<int> load;          // packages carried, per robot
  std::vector<int> delivered_by;  // per goal: the robot that delivered it, -1 = pending
  std::vector<int> relay_count;   // per relay: packages shown in its label
  double fleet_distance = 0.0;    // m, odometry up to now
  int delivered = 0;
  // Operating limits (docs/design.md §9); empty without them.
  std::vector<double> range_left;  // per robot: share of its range left, in [0, 1] (ranges only)
  std::vector<bool> exhausted;     // per robot: out of range at or before now (ranges only)
  std::vector<bool> late;          // per goal: delivered after the deadline (deadline only)
  std::vector<bool> undelivered;   // per goal: never delivered, marked once the run is over
  // Handoffs (docs/renderer.md); empty without them.
  std::vector<std::vector<WaitingPackage>> relay_waiting;  // per relay, in deposit order
  std::vector<HandoffPulse> pulses;
  // The general form (docs/design.md §1); empty when every package starts at the depot.
  std::vector<bool> at_origin;  // per package: still waiting at its origin
};

/// The highlighted handoffs at time t (s): from the moment the packages change hands for
/// `seconds`, fading (frame_state.cpp).
std::vector<HandoffPulse> pulses_at(const SceneCache& cache, double t, double seconds);

/// Robot `robot`'s position at time t (s), interpolated between pose samples (log.poses not
/// empty).
Vec2 robot_position(const sim::SimLog& log, int robot, double t);

/// Everything about the run that changes with time, at time t (s); no pulses (pulses_at).
FrameState state_at(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                    const SceneCache& cache, double t);

/// One HUD value under its label; `wide` rows take a whole line in the compact layout.
struct HudRow {
  std::string label;
  std::string value;
  Rgba colour = palette::kInk;
  bool wide = false;
  bool progress = false;  // compact layout: the delivered-fraction bar goes under this row
};

/// The limit marks the legend explains: only those that the run shows.
struct LimitLegend {
  bool zones = false;
  bool voronoi_zones = false;  // zones are the robots' Voronoi cells
  bool range = false;
  bool exhausted = false;
  bool late = false;
  bool undelivered = false;
};

/// What the HUD panel says.
struct HudInfo {
  std::string heading;  // "relayfleet replay" or "relayfleet summary"
  std::string method;
  std::string world;
  std::vector<HudRow> rows;
  double progress = 0.0;  // delivered fraction shown as a bar under the last row
  std::string footer;
  bool summary = false;   // legend says "path" and "relayed" instead of "trail" and "waiting"
  bool handoffs = false;  // the run hands packages over: the legend explains the handoff marks
  std::vector<std::string> chain_caption;  // summary: the highlighted chain's lines, or none
  std::vector<Rgba> chain_colours;         // its legs' colours, for the caption's swatch
  // Scenarios with limits: rows two to a line, a bar chart of range use, a denser legend.
  bool compact = false;
  LimitLegend limits;
  std::vector<double> range_use;   // per robot: odometry / range (summary with ranges)
  std::vector<Rgba> robot_colour;  // per robot, for the range-use bars
  // The general form (docs/design.md §1): the marks the legend explains; set_general_hud.
  bool no_depot = false;
  bool origins = false;
  bool ends = false;
  bool transfer_points = false;
  bool obstacles = false;          // the map has walls or shelves
  std::vector<RobotKind> kinds;    // more than one only for a mixed fleet
  std::vector<double> kind_scale;  // per kind: its discs' scale
};

/// A relay point's marker in one frame (its diamond and stack, frame units) and its count.
struct RelayMark {
  ScreenBox box;
  int count = 0;
  int ref = -1;  // the relay naming the point
};

class LabelPlacer;

class SceneBuilder {
 public:
  SceneBuilder(const Scenario& scenario, const Plan& plan, const SceneOptions& options);

  /// True when `map` was laid out for this builder's layout (and so may be shared).
  bool fits(const MapLayer& map) const;
  void set_map(std::shared_ptr<const MapLayer> map) { scene_.map = std::move(map); }
  /// This builder's shapes as a map layer, drawing cells or not (the builder is left empty).
  MapLayer take_map(bool cells);
  // Frame units to metres at this scene's scale.
  double metres(double frame_units) const { return frame_units / fit_.scale; }
  void add_polyline(Polyline line) { scene_.polylines.push_back(std::move(line)); }

  /// The workspace's fill and outline. One that is not convex (`triangles` not empty) is filled
  /// by its triangles and its hull's `pockets` are covered in the background's colour over
  /// cells and zones, its outline drawn over them (kLayerPockets).
  void add_workspace(const std::vector<Vec2>& ccw_workspace, const std::vector<int>& triangles = {},
                     const std::vector<std::vector<Vec2>>& pockets = {},
                     const std::vector<std::vector<int>>& pocket_triangles = {});
  /// Walls and shelves filled in kObstacle with a thin outline, over the cells and zones;
  /// `triangles[i]` empty: obstacle i is convex.
  void add_obstacles(const std::vector<std::vector<Vec2>>& ccw_obstacles,
                     const std::vector<std::vector<int>>& triangles);
  void add_cells(const std::vector<std::vector<Vec2>>& cells, const std::vector<Rgba>& colour);
  void add_trunk();
  void add_goals(const std::vector<int>& delivered_by, const std::vector<Rgba>& robot_colour);
  /// Relays with count > 0 are highlighted and labelled with the count. Optional, per relay:
  /// the packages through its point (the marker grows with them) and the packages waiting
  /// there (a stack of squares in the colours of the robots that left them).
  void add_relays(const std::vector<int>& count, const std::vector<int>& throughput = {},
                  const std::vector<std::vector<WaitingPackage>>& waiting = {},
                  const std::vector<Rgba>& robot_colour = {});
  void add_depot();
  /// A disc per robot, its radius the standard one times `scale` (per robot; empty = 1).
  void add_robots(const std::vector<Vec2>& pos, const std::vector<Rgba>& robot_colour,
                  const std::vector<double>& scale = {});
  // The general form (scene_general.cpp).
  /// Each fixed transfer point as a small hollow diamond.
  void add_transfer_points();
  /// A package still at its origin: a small grey square there and a faint line to its goal.
  void add_origins(const std::vector<bool>& at_origin);
  /// A hollow square in its robot's colour at each robot's end.
  void add_ends(const std::vector<Rgba>& robot_colour);
  // Map labels and markers (scene_labels.cpp).
  /// A triangle at each robot's start in its colour.
  void add_starts(const std::vector<Vec2>& starts, const std::vector<Rgba>& robot_colour);
  /// A bar of a round length in metres under the map's lower left corner, with its label.
  void add_scale_bar();
  /// Every map label, placed so that none overlaps another (LabelPlacer): robots' loads on
  /// their discs, relay counts (relays whose markers touch share one label with their sum)
  /// and robots' ids on tags in their colours. Call after add_relays and add_robots.
  /// `fill` is each disc's colour (grey when out of range), `colour` its tag's (the robot's).
  void add_map_labels(const std::vector<Vec2>& pos, const std::vector<int>& load,
                      const std::vector<Rgba>& fill, const std::vector<Rgba>& colour);
  // Operating limits (scene_limits.cpp).
  void add_zones(const std::vector<Rgba>& zone_colour);
  /// Rings on late goals, crosses on goals never delivered (either list may be empty).
  void add_goal_marks(const std::vector<bool>& late, const std::vector<bool>& undelivered);
  /// A ring per robot whose blue arc is the share of range left; a cross on robots out of it.
  void add_range_rings(const std::vector<Vec2>& pos, const std::vector<double>& left,
                       const std::vector<bool>& exhausted);
  // Handoffs (scene_handoffs.cpp).
  /// A ring round the point (half: its diamond's, frame units) that widens and fades as
  /// strength falls from 1 to 0, and a link line from the point to the robot, in its colour.
  void add_handoff_pulse(Vec2 point, double half, Vec2 robot, Rgba colour, double strength,
                         int ref);
  /// The chain's legs in their carriers' colours over a white casing and a ring round its end.
  void add_chain(const PackageChain& chain, const std::vector<Rgba>& robot_colour);
  void add_hud(const HudInfo& hud, bool with_cells);
  void add_title(const std::string& title, const std::string& subtitle);
  Scene take() { return std::move(scene_); }

 private:
  Vec2 node_position(int node) const;
  void add_diamond(Vec2 centre, double half, Rgba fill, int layer, int ref, Space space);
  /// Up to kStackMax squares, two wide, upwards from `base` (frame units in `space`).
  void add_stack(Vec2 base, const std::vector<Rgba>& colours, double scale, int layer, int ref,
                 Space space);
  /// Legend swatches: a busy relay with a stack of two, and a handoff's ring and link line.
  void add_stack_swatch(Vec2 centre, double half);
  void add_pulse_swatch(Vec2 centre, double half);
  void add_square(Vec2 centre, double half, Rgba fill, Rgba edge, int layer, Space space);
  /// Screen text; left-aligned text is shrunk to end within `room` (frame units) of `pos`,
  /// by default before the frame's right edge (less kTextPad).
  void add_text(std::string text, Vec2 pos, double size, Rgba colour, HAlign h = HAlign::kLeft,
                VAlign v = VAlign::kBottom, bool bold = false, double room = 0.0);
  /// An id tag (text on a rectangle in `colour`) centred on `centre` (frame units, `space`).
  void add_tag(const std::string& text, Vec2 centre, Rgba colour, int ref, Space space);
  /// The box (frame units) of an id tag, centred on the origin.
  ScreenBox tag_box(const std::string& text) const;
  /// A start triangle (circumradius `half`, metres or frame units as `space`).
  void add_triangle(Vec2 centre, double half, Rgba fill, int layer, int ref, Space space);
  Vec2 to_world(Vec2 frame) const;
  // The three kinds of map label, in the order add_map_labels places them.
  void place_loads(const std::vector<Vec2>& pos, const std::vector<int>& load,
                   const std::vector<Rgba>& fill, LabelPlacer* placer);
  void place_relay_counts(LabelPlacer* placer);
  void place_ids(const std::vector<ScreenBox>& markers, const std::vector<Rgba>& colour,
                 LabelPlacer* placer);
  // Legend rows from frame-unit height y down; each returns where the next row goes.
  void add_legend_label(double* y, const std::string& text);
  double add_legend_markers(double y, const HudInfo& hud);
  void add_legend_lines(double y, const HudInfo& hud, bool with_cells);
  void add_hud_heading(const HudInfo& hud);
  /// The delivered-fraction bar, bar_w wide from x, just above frame-unit height y.
  void add_progress_bar(double x, double y, double bar_w, double progress);
  // The compact HUD of scenarios with limits (hud_compact.cpp).
  void add_compact_hud(const HudInfo& hud, bool with_cells);
  double add_compact_rows(const HudInfo& hud);
  double add_range_chart(double y, const HudInfo& hud);
  void add_compact_legend(double y, const HudInfo& hud, bool with_cells);
  double add_compact_markers(double y, const HudInfo& hud);
  void add_compact_goals(double* y, const LimitLegend& limits);
  void add_compact_robots(double* y, const HudInfo& hud);
  double add_compact_lines(double y, const HudInfo& hud, bool with_cells);
  void add_compact_label(double* y, const std::string& text);
  /// The compact legend's rows for obstacles, origins, transfer points, ends and robot kinds, at
  /// swatch centre x `a` (scene_general.cpp).
  void add_general_legend(double* y, const HudInfo& hud, double a);
  /// The box (frame units) a robot's disc covers, with its range ring when there is one.
  ScreenBox robot_box(Vec2 pos, double scale) const;
  /// The highlighted chain's swatch and caption lines from y; returns where the next row goes.
  double add_chain_caption(double y, const HudInfo& hud);
  void add_range_ring(Vec2 centre, double radius, double width, double left, Space space, int ref);
  void add_cross(Vec2 centre, double half, double width, int layer, Space space, int ref);

  const Scenario& scenario_;
  const Plan& plan_;
  std::vector<RelayMark> relay_marks_;         // filled by add_relays, labelled by add_map_labels
  ScreenBox scale_label_{0.0, 0.0, 0.0, 0.0};  // the scale bar's label, once drawn
  Scene scene_;
  ViewFit fit_;
  double hud_x_ = 0.0;  // frame units, left edge of the HUD text
};

// ---- The general form (scene_general.cpp) -----------------------------------------------------

/// The disc scale of each of the fleet's kinds (robot_kinds): the largest capacity's is kMaxScale
/// times the smallest's, on a log scale of capacity; `robot_scale`, when given, gets each
/// robot's kind's scale.
std::vector<double> kind_scales(const std::vector<RobotKind>& kinds, int robots,
                                std::vector<double>* robot_scale);

/// The legend marks of the general form the scenario uses; the compact HUD when there are any.
void set_general_hud(const Scenario& scenario, const SceneCache& cache, HudInfo* hud);

/// Width of a trail in metres for this scene's scale.
double trail_width(const Scene& scene);

// ---- Operating limits at one instant (scene_limits.cpp) ----------------------------------------

/// A greedy colouring of a graph (vertices in order; `skip`ped ones get -1): each vertex takes a
/// colour no coloured neighbour has, the least used among those, or the least used of all when
/// every colour is taken, so neighbours differ where `colours` allows and colours stay balanced.
std::vector<int> greedy_colouring(const std::vector<std::vector<int>>& neighbours, int colours,
                                  const std::vector<bool>& skip = {});

/// Per-zone colours: a greedy colouring of the zones' shared edges in the robot palette; a zone
/// without robots is grey.
std::vector<Rgba> colour_zones(const Scenario& scenario);

/// Fills the limits part of `cache` (zones' colours, robots' colours from their zones, per-robot
/// odometry, battery_exhausted times, whether any package is late or never delivered).
void prepare_limits(const Scenario& scenario, const sim::SimLog& log, SceneCache* cache);

/// Fills the limits part of `state` at time t (s); `pose` and `f` bracket t in the pose samples.
void limits_state_at(const Scenario& scenario, const sim::SimLog& log, const SceneCache& cache,
                     double t, int pose, double f, FrameState* state);

/// Range used per robot at the end (odometry / range): the summary's, else its odometry over the
/// ranges, else the pose samples'. Empty without ranges.
std::vector<double> final_range_use(const Scenario& scenario, const sim::SimLog& log,
                                    const SceneCache& cache);

/// True for a violation event with this name ("battery_exhausted" also matches
/// "battery-exhausted", the simulator's other spelling of names).
bool is_violation(const sim::SimEvent& e, const std::string& name);

}  // namespace relayfleet::render
