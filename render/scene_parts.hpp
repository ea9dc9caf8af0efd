#pragma once
// Internal to scene.cpp: the layout of a frame and the drawing of its static parts (workspace,
// cells, trunk, markers, HUD, legend). scene.cpp decides what state to show; this file decides
// how it looks. Sizes are in frame units (see scene.hpp) and converted to metres here.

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

// Text sizes, frame units of capital height: 0.0165 is ~12 px at 720p, 18 px at 1080p.
constexpr double kSmallText = 0.0165;
constexpr double kValueText = 0.027;
constexpr double kMethodText = 0.036;
constexpr double kLabelText = 0.0155;
constexpr double kLoadText = 0.0125;

constexpr Rgba kWhite = rgb_hex(0xFFFFFF);

// Legend rows: a swatch at the left, its meaning beside it.
constexpr double kLegendStep = 0.041;   // frame units between rows
constexpr double kSwatchX = 0.016;      // swatch centre, from the HUD's left edge
constexpr double kLegendTextX = 0.045;  // text start, from the HUD's left edge

// Operating limits: zone outlines and the range ring round a robot.
constexpr double kZoneEdge = 0.0022;
constexpr double kRingGap = 0.001;  // between a robot's disc and its ring
constexpr double kRingWidth = 0.004;

inline bool is_light(Rgba c) { return 0.2126F * c.r + 0.7152F * c.g + 0.0722F * c.b > 0.55F; }

inline Rgba with_alpha(Rgba c, float a) {
  c.a = a;
  return c;
}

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
};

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
  bool summary = false;  // legend says "path" and "relayed" instead of "trail" and "waiting"
  // Scenarios with limits: rows two to a line, a bar chart of range use, a denser legend.
  bool compact = false;
  LimitLegend limits;
  std::vector<double> range_use;   // per robot: odometry / range (summary with ranges)
  std::vector<Rgba> robot_colour;  // per robot, for the range-use bars
};

class SceneBuilder {
 public:
  SceneBuilder(const Scenario& scenario, const Plan& plan, const SceneOptions& options);

  void add_workspace(const std::vector<Vec2>& ccw_workspace);
  void add_cells(const std::vector<std::vector<Vec2>>& cells, const std::vector<Rgba>& colour);
  void add_trunk();
  void add_goals(const std::vector<int>& delivered_by, const std::vector<Rgba>& robot_colour);
  /// Relays with count > 0 are highlighted and labelled with the count.
  void add_relays(const std::vector<int>& count);
  void add_depot();
  void add_robots(const std::vector<Vec2>& pos, const std::vector<int>& load,
                  const std::vector<Rgba>& robot_colour);
  // Operating limits (scene_limits.cpp).
  void add_zones(const std::vector<Rgba>& zone_colour);
  /// Rings on late goals, crosses on goals never delivered (either list may be empty).
  void add_goal_marks(const std::vector<bool>& late, const std::vector<bool>& undelivered);
  /// A ring per robot whose blue arc is the share of range left; a cross on robots out of it.
  void add_range_rings(const std::vector<Vec2>& pos, const std::vector<double>& left,
                       const std::vector<bool>& exhausted);
  void add_hud(const HudInfo& hud, bool with_cells);
  void add_title(const std::string& title, const std::string& subtitle);
  Scene take() { return std::move(scene_); }

 private:
  // Frame units to metres at this scene's scale.
  double metres(double frame_units) const { return frame_units / fit_.scale; }
  Vec2 node_position(int node) const;
  void add_diamond(Vec2 centre, double half, Rgba fill, int layer, int ref, Space space);
  void add_square(Vec2 centre, double half, Rgba fill, Rgba edge, int layer, Space space);
  void add_text(std::string text, Vec2 pos, double size, Rgba colour, HAlign h = HAlign::kLeft,
                VAlign v = VAlign::kBottom, bool bold = false);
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
  void add_compact_robots(double* y, const LimitLegend& limits);
  void add_compact_lines(double y, const HudInfo& hud, bool with_cells);
  void add_compact_label(double* y, const std::string& text);
  void add_range_ring(Vec2 centre, double radius, double width, double left, Space space, int ref);
  void add_cross(Vec2 centre, double half, double width, int layer, Space space, int ref);

  const Scenario& scenario_;
  const Plan& plan_;
  Scene scene_;
  ViewFit fit_;
  double hud_x_ = 0.0;  // frame units, left edge of the HUD text
};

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
