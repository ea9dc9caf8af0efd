// Points in free space (planner/world/free_points.hpp).

#include "planner/world/free_points.hpp"

#include <cstdio>

#include "planner/core/point_text.hpp"
#include "planner/geometry/polygon.hpp"

namespace relayfleet::world {
namespace {

std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g m", v);
  return buffer;
}

}  // namespace

std::shared_ptr<const geometry::FreeSpace> free_space_of(
    const std::vector<Vec2>& workspace, const std::vector<std::vector<Vec2>>& obstacles,
    double radius) {
  if (obstacles.empty() && geometry::is_convex(workspace)) return nullptr;
  return std::make_shared<const geometry::FreeSpace>(workspace, obstacles, radius);
}

std::string free_point_problem(const geometry::FreeSpace& space, Vec2 p, double tolerance) {
  const int blocking = space.blocking(p);
  if (blocking == -1) return "";
  const std::string point = "point " + point_text(p);
  if (blocking != geometry::kOutside) {
    std::string text = point + " lies inside obstacle " + std::to_string(blocking);
    if (space.radius() > 0.0) text += " (grown by the robot radius " + metres(space.radius()) + ")";
    return text;
  }
  if (!geometry::polygon_contains(space.workspace(), p, tolerance)) {
    return point + " lies outside the workspace";
  }
  // On the outline within the tolerance, but not in the hull: the outer boundary itself.
  if (!geometry::convex_contains(space.hull(), p, 0.0)) return "";
  // Inside the outline but in a pocket grown by the radius.
  if (space.radius() <= 0.0) return point + " lies too close to the workspace's outline";
  return point + " lies within the robot radius " + metres(space.radius()) +
         " of the workspace's outline";
}

}  // namespace relayfleet::world
