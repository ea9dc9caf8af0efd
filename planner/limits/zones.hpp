#pragma once
// Zones (docs/design.md §9): convex areas robots are confined to. Construction from the robots'
// Voronoi cells or a grid, the default robot assignment, membership, shared edges, the input
// checks and the certificate that no method can serve a scenario whose zones are disconnected.

#include <string>
#include <vector>

#include "planner/core/scenario.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::limits {

/// How far outside a zone (m) a point still counts as in it: 1e-9 of the workspace size, the
/// tolerance the scenario check uses for points on the workspace boundary.
double zone_tolerance(const Scenario& scenario);

/// The robots' Voronoi cells clipped to the workspace, one zone per distinct start; robots that
/// start on the same spot share its cell. Zone order follows the lowest robot of each.
std::vector<Zone> voronoi_zones(const std::vector<Vec2>& robots, const std::vector<Vec2>& workspace);

/// The workspace cut by a cols x rows grid over its bounding box, row by row from the bottom
/// left; cells that miss the workspace are dropped. Robots are not assigned.
std::vector<Zone> grid_zones(const std::vector<Vec2>& workspace, int cols, int rows);

/// The zones a spec gives for these robot starts: their Voronoi cells, the grid cells or the
/// polygons, robots assigned by start where none are listed (docs/worlds.md).
std::vector<Zone> resolve_zones(const world::ZoneSpec& spec, const std::vector<Vec2>& robots,
                                const std::vector<Vec2>& workspace);

/// Gives each zone the robots whose start lies in it (on a shared edge: the lowest-numbered
/// zone). Robots that start in no zone are left out (find_scenario_problems reports them).
void assign_robots_by_start(std::vector<Zone>* zones, const std::vector<Vec2>& robots, double tol);

/// True when p lies in the closed zone (within tol metres).
bool zone_contains(const Zone& zone, Vec2 p, double tol);

/// How far p lies outside the zone (m): its largest distance beyond an edge's line, 0 inside.
/// For a convex zone this is at most the distance to the polygon and equals it beside an edge.
double zone_excess(const Zone& zone, Vec2 p);

/// The zones holding p, increasing.
std::vector<int> zones_containing(const Scenario& scenario, Vec2 p);

/// True when robot m may be at p: anywhere without zones, else inside its zone.
bool robot_may_be_at(const Scenario& scenario, int robot, Vec2 p);

/// A boundary segment of positive length that zones a < b share.
struct SharedEdge {
  int a = -1;
  int b = -1;
  Vec2 p;  // m, segment end
  Vec2 q;  // m, segment end
};

/// Every shared edge longer than `min_length` (m), sorted by (a, b).
std::vector<SharedEdge> shared_edges(const std::vector<Zone>& zones, double min_length);

/// Input problems of the zones, in the form of find_scenario_problems: a zone that is not
/// convex or has no area, two zones whose interiors overlap, a depot or goal in no zone, a robot
/// in no zone or in two, a robot whose start lies outside its zone.
std::vector<ScenarioProblem> find_zone_problems(const Scenario& scenario);

/// A zone whose goals no robot can bring there from the depot.
struct StrandedZone {
  int zone = -1;            // the first zone holding these goals
  std::vector<int> goals;   // packages whose goals lie only in unreachable zones, increasing
  bool has_robots = false;  // false: the zone holds no robot; true: it is cut off from the depot
};

/// The zones, in order, whose goals no method can deliver: goals only in zones that hold no
/// robot, or in zones not connected to the depot's zone through zones with robots sharing edges
/// of positive length (docs/design.md §9). Empty when the zones allow every delivery.
std::vector<StrandedZone> stranded_zones(const Scenario& scenario);

/// Why one stranded zone makes the scenario infeasible, without the zone's name:
/// "holds goals 3, 5 but no robot".
std::string stranded_reason(const StrandedZone& stranded);

/// stranded_zones as text, each reason led by the zone's key ("zones[2] holds goals 3, 5 but
/// no robot"); empty when the zones allow it.
std::vector<std::string> zone_infeasibility(const Scenario& scenario);

}  // namespace relayfleet::limits
