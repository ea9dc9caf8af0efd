#pragma once
// One concrete problem instance (docs/design.md §1, scenario keys in §8).

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet {

namespace paths {
class Metric;
}

/// A convex area some robots are confined to (docs/design.md §9).
struct Zone {
  std::vector<Vec2> polygon;  // convex, counter-clockwise, m
  std::vector<int> robots;    // the robots confined to it, increasing
};

/// How the zones were given: none, the robots' Voronoi cells, or polygons.
enum class ZoneKind { kNone, kVoronoi, kPolygons };

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

struct Scenario {
  std::vector<Vec2> workspace;  // simple polygon, counter-clockwise, m (convex without obstacles)
  Vec2 depot;                   // source S holding every package without an origin, m
  bool has_depot = true;        // false only when every package has its own origin
  std::vector<Vec2> goals;      // goals[k] is package k's destination, m
  std::vector<Vec2> robots;     // robots[m] is robot m's start position, m
  int capacity = 1;             // size units a robot carries at once (the fleet's, see capacities)
  double speed = 1.0;           // m/s (the fleet's, see speeds)
  double service_time = 0.0;    // s, for every pickup, deposit and delivery
  std::uint64_t seed = 0;       // the seed the scenario was sampled with (0 if hand-written)
  std::string world;            // name of the world it came from ("" if hand-written)

  // Operating limits (docs/design.md §9); absent means unlimited.
  ZoneKind zone_kind = ZoneKind::kNone;
  std::vector<Zone> zones;       // resolved polygons (kVoronoi: one per distinct robot start)
  std::vector<double> range;     // m, most each robot may travel in the whole mission; empty = none
  double deadline = kUnlimited;  // s, every package delivered by then

  // The general form (docs/design.md §1, scenario version 3); empty means today's special case.
  // Read them through origin_of, size_of, end_of, capacity_of and speed_of, never directly.
  std::vector<Vec2> origins;  // origins[k]: where package k waits from time 0, m; empty = depot
  std::vector<int> sizes;     // sizes[k]: package k's size in capacity units; empty = all 1
  std::vector<std::optional<Vec2>> ends;  // ends[m]: where robot m must finish, m; empty = none
  std::vector<int> capacities;  // capacities[m]: robot m's capacity; empty = `capacity` for all
  std::vector<double> speeds;   // speeds[m]: robot m's speed, m/s; empty = `speed` for all
  std::vector<Vec2> transfer_points;  // the only places of handoffs, m; empty = anywhere

  // Walls and shelves (docs/design.md §12); empty means an open plane. Robots drive around the
  // obstacles grown by robot_radius; read distances through paths::travel_distance.
  std::vector<std::vector<Vec2>> obstacles;  // simple polygons, counter-clockwise, m
  double robot_radius = 0.0;                 // m, the robots' disc (0: points)
  std::string map_file;   // the grid map the obstacles came from ("" = none), for people
  double map_cell = 0.0;  // m, its cell side
  // The shortest-path service of these obstacles, built on first use (paths::metric_of).
  mutable std::shared_ptr<const paths::Metric> metric_cache;

  int packages() const { return static_cast<int>(goals.size()); }
  int fleet_size() const { return static_cast<int>(robots.size()); }
  bool has_zones() const { return !zones.empty(); }
  bool has_limits() const { return has_zones() || !range.empty() || deadline < kUnlimited; }
  /// Robot m's range (m), kUnlimited when none is set.
  double range_of(int m) const { return range.empty() ? kUnlimited : range[m]; }
  /// The zone robot m is confined to, or -1 without zones.
  int zone_of_robot(int m) const;

  /// Where package k waits from time 0 (m): its origin, else the depot.
  Vec2 origin_of(int k) const { return origins.empty() ? depot : origins[k]; }
  /// Package k's size in capacity units (1 unless sizes are given).
  int size_of(int k) const { return sizes.empty() ? 1 : sizes[k]; }
  /// Where robot m must finish (m), or nothing when it may stop anywhere.
  std::optional<Vec2> end_of(int m) const { return ends.empty() ? std::nullopt : ends[m]; }
  /// Robot m's capacity in size units.
  int capacity_of(int m) const { return capacities.empty() ? capacity : capacities[m]; }
  /// Robot m's speed (m/s).
  double speed_of(int m) const { return speeds.empty() ? speed : speeds[m]; }
};

/// The features of the general form beyond today's special case (docs/design.md §1). A scenario
/// uses one when it changes some plan: an origin away from the depot (or no depot), a size other
/// than 1, a robot end, a robot capacity or speed other than the fleet's, transfer points.
enum class Feature {
  kOrigins,
  kNoDepot,
  kSizes,
  kEnds,
  kRobotCapacity,
  kRobotSpeed,
  kTransferPoints
};

/// One feature a scenario uses, with its first use: `what` names the package or robot
/// ("package 3 starts at (12, 40)", "robot 1 carries 4, the fleet 2").
struct FeatureUse {
  Feature feature = Feature::kOrigins;
  std::string what;
};

/// "origins", "no depot", "sizes", "ends", "robot capacity", "robot speed", "transfer points".
const char* to_string(Feature feature);

/// Every feature of the general form the scenario uses, in the order of Feature, each with its
/// first use. Empty for a scenario of today's special case. Precondition: the scenario is usable
/// (find_scenario_problems is empty).
std::vector<FeatureUse> find_features(const Scenario& scenario);

/// Robots alike in capacity and speed. A mixed fleet has more than one kind.
struct RobotKind {
  int capacity = 1;
  double speed = 1.0;       // m/s
  std::vector<int> robots;  // its robots, increasing
};

/// The fleet's kinds, by increasing capacity, then speed.
std::vector<RobotKind> robot_kinds(const Scenario& scenario);

/// One reason a scenario cannot be planned: `key` is the scenario key at fault
/// ("capacity", "goals[3]"), `message` says what was expected.
struct ScenarioProblem {
  std::string key;
  std::string message;
};

/// Every inconsistency of a scenario: capacity < 1, speed <= 0, negative service time,
/// a workspace that is not a simple polygon, no robots, a point outside free space (outside the
/// workspace or inside an obstacle grown by the robot radius, docs/design.md §12), an obstacle
/// that is not a simple polygon, a negative robot radius; a range
/// list of the wrong length or a range or deadline <= 0; zones that are
/// not convex, overlap, leave the depot or a goal uncovered, or do not hold their robots'
/// starts (docs/design.md §9). Of the general form: a per-package or per-robot list of the wrong
/// length, a size or robot capacity < 1, a package bigger than every robot's capacity, a robot
/// speed <= 0, an origin, end or transfer point outside the workspace, no depot while some
/// package has no origin. Empty when the scenario is usable. Coincident points are legal (two
/// goals at one point, an origin on a goal): packages are told apart by their ids.
std::vector<ScenarioProblem> find_scenario_problems(const Scenario& scenario);

/// Why `workspace` cannot be one ("expected a simple polygon, but edges 2 and 5 cross ..."), or
/// "" when it is fine. Every reader of a workspace (world YAML, scenario JSON, the sampler)
/// refuses with this text.
std::string workspace_problem(const std::vector<Vec2>& workspace);

}  // namespace relayfleet
