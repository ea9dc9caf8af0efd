#pragma once
// Walls and shelves as the simulator sees them (docs/simulator.md "Obstacles"): the solids a
// robot's disc must not touch, the body radius, and a uniform grid over the solids' edges that
// tells whether a straight leg comes within reach of any of them.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "sim/config.hpp"

namespace relayfleet::sim {

/// m: the disc of point robots (Scenario::robot_radius 0) among obstacles. The planner keeps
/// them geometry::kObstacleSkin (0.02 m) off every obstacle; a 5 mm disc touches a Box2D wall
/// at 5 mm + kContactSkin, so an honest plan never touches.
inline constexpr double kPointRobotRadius = 0.005;

/// m: Box2D keeps chain edges this thick (b2_polygonRadius), so a disc of radius r touches a
/// wall whose edge is nearer than r + kContactSkin to its centre (sim/physics.cpp checks this).
inline constexpr double kContactSkin = 0.01;

/// The radius of every robot's body (m): the scenario's robot_radius when > 0; else, with
/// obstacles or a workspace that is not convex, kPointRobotRadius; else config.robot_radius
/// (docs/simulator.md "Obstacles": the planner planned for the scenario's discs).
double body_radius(const Scenario& scenario, const SimConfig& config);

/// `config` with robot_radius set to body_radius(scenario, config): the settings a run uses
/// and its log records.
SimConfig run_config(const Scenario& scenario, const SimConfig& config);

/// The solid parts of a scenario, each a simple counter-clockwise polygon the robots drive
/// around: the obstacles as given (not grown), then the pockets of a workspace that is not
/// convex (the regions between its convex hull and its outline).
struct Walls {
  std::vector<Vec2> boundary;             // convex, counter-clockwise: the workspace or its hull
  std::vector<std::vector<Vec2>> solids;  // m
  std::vector<int> ids;                   // per solid: obstacle index, or geometry::kOutside
  bool empty() const { return solids.empty(); }
};

/// The walls of `scenario`. Throws std::invalid_argument for an obstacle with fewer than three
/// vertices or clockwise (find_scenario_problems refuses both).
Walls walls_of(const Scenario& scenario);

/// "obstacle 12", or "the workspace's outline" for geometry::kOutside.
std::string solid_name(int id);

/// The message of a "wall-contact" violation: robot `robot` touched solid `id` (an obstacle
/// index or geometry::kOutside) at `point` (m) at time t (s), during action `action`
/// (`current`, nullptr when none), carrying `load`.
std::string wall_contact_message(int robot, int id, Vec2 point, double t, int action,
                                 const Action* current, const std::vector<int>& load);

/// A uniform grid over the edges of a set of solids: which cells an edge's bounding box
/// overlaps, each cell listing those edges. Immutable once built; queries are thread-safe.
class WallGrid {
 public:
  /// `reach` (m, >= 0): the distance below which a segment counts as touching an edge.
  WallGrid(const std::vector<std::vector<Vec2>>& solids, double reach);

  /// A solid whose outline passes nearer than `reach` to the segment a-b (the one of the
  /// nearest such edge), or nothing. Work: the cells within reach of the segment and their edges.
  std::optional<int> touched(Vec2 a, Vec2 b) const;

  double reach() const { return reach_; }
  std::size_t edges() const { return from_.size(); }

 private:
  int column(double x) const;
  int row(double y) const;

  double reach_;
  std::vector<Vec2> from_;  // per edge, m
  std::vector<Vec2> to_;    // per edge, m
  std::vector<int> solid_;  // per edge
  geometry::Box box_;       // of every edge, m
  double cell_ = 1.0;       // m
  int cols_ = 0;
  int rows_ = 0;
  std::vector<std::size_t> cell_start_;  // CSR offsets, cols_ * rows_ + 1
  std::vector<int> cell_edges_;
};

/// True when no leg of `plan`, followed from each robot's start through its travels' `to` as
/// the event-to-event loop drives it (a travel within `arrival_tolerance` m of the robot moves
/// nothing), comes nearer than grid.reach() to a solid.
bool legs_clear_of_walls(const Scenario& scenario, const Plan& plan, const WallGrid& grid,
                         double arrival_tolerance);

/// Squared distance between the segments a-b and c-d, m^2 (0 when they cross or touch).
double segment_distance2(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

}  // namespace relayfleet::sim
