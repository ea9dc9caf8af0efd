#include "sim/stand_off.hpp"

#include <cmath>

#include "planner/geometry/clip.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::sim {
namespace {

// True when the segment a-b lies on an edge line of the workspace (both ends within tol of it):
// a zone edge along the wall, where no robot of another zone can come from.
bool on_workspace_boundary(Vec2 a, Vec2 b, const std::vector<Vec2>& workspace, double tol) {
  for (std::size_t i = 0; i < workspace.size(); ++i) {
    const Vec2 u = workspace[i];
    const Vec2 v = workspace[(i + 1) % workspace.size()];
    const double len = distance(u, v);
    if (len <= 0.0) continue;
    if (std::abs(cross(u, v, a)) / len <= tol && std::abs(cross(u, v, b)) / len <= tol) return true;
  }
  return false;
}

// The point of the convex counter-clockwise polygon nearest p.
Vec2 nearest_in(const std::vector<Vec2>& polygon, Vec2 p) {
  if (geometry::convex_contains(polygon, p, 0.0)) return p;
  Vec2 best = polygon.front();
  double best_d = squared_distance(best, p);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 q = closest_on_segment(p, polygon[i], polygon[(i + 1) % polygon.size()]);
    if (const double d = squared_distance(q, p); d < best_d) best = q, best_d = d;
  }
  return best;
}

}  // namespace

double stand_off_depth(const SimConfig& config) {
  return config.robot_radius + config.arrival_tolerance;
}

std::vector<Vec2> StandOff::inner_region(const std::vector<Vec2>& zone,
                                         const std::vector<Vec2>& workspace, double depth) {
  Scenario probe;
  probe.workspace = workspace;
  const double tol = limits::zone_tolerance(probe);
  std::vector<Vec2> inner = zone;
  for (std::size_t i = 0; i < zone.size() && inner.size() >= 3; ++i) {
    const Vec2 a = zone[i];
    const Vec2 b = zone[(i + 1) % zone.size()];
    const double len = distance(a, b);
    if (len <= 0.0 || on_workspace_boundary(a, b, workspace, tol)) continue;
    // Left of a -> b moved `depth` inwards: side(x) = n . (x - a) + depth <= 0, n the unit
    // outward normal.
    const geometry::HalfPlane h{{(b.y - a.y) / len, (a.x - b.x) / len}, a, -depth};
    inner = geometry::clip_half_plane(inner, h);
  }
  if (inner.size() < 3) inner.clear();
  return inner;
}

StandOff::StandOff(const Scenario& scenario, const SimConfig& config) : scenario_(scenario) {
  if (!config.collisions || !scenario.has_zones()) return;
  const double depth = stand_off_depth(config);
  tolerance_ = limits::zone_tolerance(scenario);
  reach_ = config.service_radius - config.arrival_tolerance;
  if (reach_ <= 0.0) return;  // no point but the place itself is close enough to serve from
  for (const Zone& z : scenario.zones) {
    inner_.push_back(inner_region(z.polygon, scenario.workspace, depth));
  }
}

Vec2 StandOff::point(int robot, Vec2 place) const {
  if (inner_.empty()) return place;
  const int zone = scenario_.zone_of_robot(robot);
  if (zone < 0 || inner_[zone].empty()) return place;
  // A place outside the zone is the plan's breach: the robot goes there, and the watch says so.
  if (!limits::zone_contains(scenario_.zones[zone], place, tolerance_)) return place;
  const Vec2 stand = nearest_in(inner_[zone], place);
  const double d = distance(stand, place);
  // Too far to serve from (a narrow corner): as far towards it as still serves.
  return d <= reach_ ? stand : lerp(place, stand, reach_ / d);
}

}  // namespace relayfleet::sim
