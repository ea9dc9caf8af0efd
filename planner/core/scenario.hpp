#pragma once
// One concrete problem instance (docs/design.md §1, scenario keys in §8).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet {

/// A convex area some robots are confined to (docs/design.md §9).
struct Zone {
  std::vector<Vec2> polygon;  // convex, counter-clockwise, m
  std::vector<int> robots;    // the robots confined to it, increasing
};

/// How the zones were given: none, the robots' Voronoi cells, or polygons.
enum class ZoneKind { kNone, kVoronoi, kPolygons };

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

struct Scenario {
  std::vector<Vec2> workspace;  // convex polygon, counter-clockwise, m
  Vec2 depot;                   // source S holding every package, m
  std::vector<Vec2> goals;      // goals[k] is package k's destination, m
  std::vector<Vec2> robots;     // robots[m] is robot m's start position, m
  int capacity = 1;             // packages a robot carries at once
  double speed = 1.0;           // m/s
  double service_time = 0.0;    // s, for every pickup, deposit and delivery
  std::uint64_t seed = 0;       // the seed the scenario was sampled with (0 if hand-written)
  std::string world;            // name of the world it came from ("" if hand-written)

  // Operating limits (docs/design.md §9); absent means unlimited.
  ZoneKind zone_kind = ZoneKind::kNone;
  std::vector<Zone> zones;      // resolved polygons (kVoronoi: one per distinct robot start)
  std::vector<double> range;    // m, most each robot may travel in the whole mission; empty = none
  double deadline = kUnlimited; // s, every package delivered by then

  int packages() const { return static_cast<int>(goals.size()); }
  int fleet_size() const { return static_cast<int>(robots.size()); }
  bool has_zones() const { return !zones.empty(); }
  bool has_limits() const { return has_zones() || !range.empty() || deadline < kUnlimited; }
  /// Robot m's range (m), kUnlimited when none is set.
  double range_of(int m) const { return range.empty() ? kUnlimited : range[m]; }
  /// The zone robot m is confined to, or -1 without zones.
  int zone_of_robot(int m) const;
};

/// One reason a scenario cannot be planned: `key` is the scenario key at fault
/// ("capacity", "goals[3]"), `message` says what was expected.
struct ScenarioProblem {
  std::string key;
  std::string message;
};

/// Every inconsistency of a scenario: capacity < 1, speed <= 0, negative service time,
/// a workspace that is not a convex polygon, no robots, a point outside the workspace,
/// repeated goals; a range list of the wrong length or a range or deadline <= 0; zones that are
/// not convex, overlap, leave the depot or a goal uncovered, or do not hold their robots'
/// starts (docs/design.md §9). Empty when the scenario is usable.
std::vector<ScenarioProblem> find_scenario_problems(const Scenario& scenario);

/// Why `workspace` cannot be one ("expected a convex polygon: it turns the other way at vertex 3
/// (5, 5) ..."), with what relayfleet supports instead, or "" when it is fine. Every reader of a
/// workspace (world YAML, scenario JSON, the sampler) refuses with this text.
std::string workspace_problem(const std::vector<Vec2>& workspace);

}  // namespace relayfleet
