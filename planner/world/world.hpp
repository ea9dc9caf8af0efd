#pragma once
// A world: the distributions a scenario is drawn from (docs/design.md §1, §2: world
// --sample(seed)--> Scenario). The YAML form and the exact sampling procedure are in
// docs/worlds.md.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::world {

/// How a set of points (or the depot) is placed.
enum class Placement {
  kUniform,     // uniform in the workspace
  kClustered,   // equal-weight Gaussian mixture truncated to the workspace
  kExplicit,    // given positions, used as they are
  kShelfFaces,  // distinct points drawn from those beside the obstacles' edges (shelf_faces)
};

/// "uniform", "clustered", "explicit", "shelf_faces".
const char* to_string(Placement placement);

/// Robots' start positions or goals.
struct PointSpec {
  Placement placement = Placement::kUniform;
  int count = 0;                // points to draw (uniform, clustered); explicit uses positions
  int clusters = 1;             // clustered: mixture components (when centres is empty)
  double spread = 1.0;          // m, clustered: standard deviation of each axis
  std::vector<Vec2> centres;    // m, clustered: fixed centres; empty = draw `clusters` centres
  std::vector<Vec2> positions;  // m, explicit: the points themselves
  // shelf_faces (planner/world/shelf_faces.hpp): candidates beside every obstacle edge.
  double face_offset = 0.0;     // m, from the edge outwards (> 0)
  double face_spacing = 0.0;    // m, between candidates along an edge (> 0)
  bool faces_of_walls = false;  // also beside obstacles touching the workspace's outline
};

/// The depot: a fixed position (kExplicit) or drawn uniformly in the workspace (kUniform).
struct DepotSpec {
  Placement placement = Placement::kExplicit;
  Vec2 position;  // m, kExplicit only
};

/// How a world confines its robots (docs/worlds.md, "Operating limits").
enum class ZoneMode {
  kNone,
  kVoronoi,   // each robot to the Voronoi cell of its start among all starts
  kGrid,      // a cols x rows grid over the workspace; robots by where they start
  kPolygons,  // given convex polygons; robots listed, or by where they start
};

struct ZoneSpec {
  ZoneMode mode = ZoneMode::kNone;
  int cols = 0;                // kGrid
  int rows = 0;                // kGrid
  std::vector<Zone> polygons;  // kPolygons; a zone with no robots listed takes them by start
  bool robots_listed = false;  // kPolygons: the robots were given explicitly
};

/// Battery range per robot: a fixed value (min == max) or drawn uniformly in [min, max] per
/// robot; kUnlimited = no range limit.
struct RangeSpec {
  double min = kUnlimited;  // m
  double max = kUnlimited;  // m
};

// The general form (docs/design.md §1, docs/worlds.md "Packages, fleets and transfer points").
// Every field below defaults to today's special case, which samples exactly as before.

/// Where packages wait from time 0.
enum class OriginMode {
  kDepot,   // every package at the depot (today)
  kPoints,  // one point per package: `points` uniform, clustered or explicit
  kSites,   // each package at one of `sites`, drawn uniformly per package
};

struct OriginSpec {
  OriginMode mode = OriginMode::kDepot;
  PointSpec points;         // kPoints; count is the number of packages
  std::vector<Vec2> sites;  // m, kSites: the pickup sites (shelf slots, stores)
};

/// Package sizes in capacity units: a constant (min == max), an integer drawn uniformly in
/// [min, max] per package, or one value per package (`values`).
struct SizeSpec {
  int min = 1;
  int max = 1;
  std::vector<int> values;  // non-empty: package k has values[k]
};

/// Where a robot must finish.
enum class EndMode {
  kNone,   // anywhere (today)
  kStart,  // back at its own start
  kDepot,  // at the depot
  kPoint,  // at `point`
};

struct RobotEnd {
  EndMode mode = EndMode::kNone;
  Vec2 point;  // m, kPoint only
};

/// A group of robots of one kind (`fleet:` in YAML).
struct FleetGroup {
  std::string label;   // for people and messages ("carts"); "" when not given
  PointSpec starts;    // placement and count of the group's starts, as `robots`
  int capacity = 1;    // size units each robot carries at once
  double speed = 1.5;  // m/s
  RangeSpec range;     // kUnlimited: the world's `range`
  RobotEnd end;
};

struct World {
  std::string name;             // world name, copied into Scenario::world
  std::string description;      // free text, for people
  std::string source;           // file it was loaded from ("" if built in code), for errors
  std::vector<Vec2> workspace;  // simple polygon, counter-clockwise, m
  DepotSpec depot;
  PointSpec robots;           // start positions
  PointSpec goals;            // package destinations, pairwise distinct
  int capacity = 1;           // packages a robot carries at once
  double speed = 1.5;         // m/s
  double service_time = 0.0;  // s, every pickup, relay deposit/pickup and delivery
  // Operating limits (docs/design.md §9); absent = unlimited.
  ZoneSpec zones;
  RangeSpec range;               // every robot's, unless its fleet group has its own
  double deadline = kUnlimited;  // s
  // The general form; the defaults are today's special case.
  bool has_depot = true;              // false only when every package has an origin
  std::vector<FleetGroup> fleet;      // non-empty: replaces robots, capacity and speed
  OriginSpec origins;                 // where packages wait
  SizeSpec sizes;                     // package sizes
  std::vector<Vec2> transfer_points;  // m, the only places of handoffs; empty = anywhere
  // Walls and shelves (docs/worlds.md, "Obstacles and grid maps"); empty = an open floor.
  std::vector<std::vector<Vec2>> obstacles;  // simple, counter-clockwise, m: listed, then map's
  double robot_radius = 0.0;                 // m, the robots' disc obstacles are grown by
  std::string map_file;   // the grid map as the world names it ("" = none), for people
  double map_cell = 0.0;  // m, the map's cell side
};

/// True when the world's robots cannot drive in straight lines: it has obstacles or a workspace
/// that is not convex (then points are drawn in free space, docs/worlds.md §3).
bool has_obstacles(const World& world);

/// The robots a world samples: robots.count, or the sum of its fleet groups' counts.
int robot_count(const World& world);

/// Draws one concrete scenario from `world`, deterministically and portably: the same world
/// and seed give bitwise the same scenario on every platform (docs/worlds.md, "Sampling").
/// Sampled coordinates are rounded to 0.001 m; goals are pairwise distinct, robots too.
/// The result passes find_scenario_problems. Throws InputError when the world is unusable
/// (a workspace or obstacle that is not simple, count < 0, spread <= 0, ...) or when a
/// distribution cannot place its points inside the workspace (in free space, with obstacles)
/// within a bounded number of draws.
Scenario sample_scenario(const World& world, std::uint64_t seed);

/// Uniform double in [0, 1) from the top 53 bits of one engine output: (x >> 11) * 2^-53.
double uniform01(std::mt19937_64& rng);

/// Two independent standard normal deviates by Marsaglia's polar method (docs/worlds.md).
Vec2 standard_normal2(std::mt19937_64& rng);

/// Rounds each coordinate to the nearest millimetre (halfway cases away from zero).
Vec2 round_to_mm(Vec2 p);

}  // namespace relayfleet::world
