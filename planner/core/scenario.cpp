#include "planner/core/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "planner/core/point_text.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"
#include "planner/world/free_points.hpp"

namespace relayfleet {
namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

std::string indexed(const char* key, std::size_t i) {
  return std::string(key) + "[" + std::to_string(i) + "]";
}

// A per-package or per-robot list is empty or has one entry each.
template <typename T, typename Add>
bool check_length(const std::vector<T>& list, std::size_t want, const char* key, const char* each,
                  const Add& add) {
  if (list.empty() || list.size() == want) return true;
  add(key, "expected one entry per " + std::string(each) + " (" + std::to_string(want) +
               "), got a list of " + std::to_string(list.size()));
  return false;
}

// The general form's keys (docs/design.md §1): lengths, sizes, capacities, speeds and places.
template <typename CheckPoint, typename Add>
void add_general_problems(const Scenario& s, const CheckPoint& check_point, const Add& add) {
  const std::size_t n = s.goals.size(), fleet = s.robots.size();
  if (check_length(s.origins, n, "origins", "package", add)) {
    for (std::size_t k = 0; k < s.origins.size(); ++k)
      check_point(indexed("origins", k), s.origins[k]);
  }
  if (!s.has_depot && s.origins.empty()) {
    add("depot", "expected a depot: without one, every package needs an origin ('origins')");
  }
  const bool capacities_ok = check_length(s.capacities, fleet, "capacity", "robot", add);
  int largest = s.capacities.empty() ? s.capacity : 0;
  for (std::size_t m = 0; capacities_ok && m < s.capacities.size(); ++m) {
    largest = std::max(largest, s.capacities[m]);
    if (s.capacities[m] < 1) {
      add(indexed("capacity", m),
          "expected an integer >= 1, got " + std::to_string(s.capacities[m]));
    }
  }
  if (check_length(s.sizes, n, "sizes", "package", add)) {
    for (std::size_t k = 0; k < s.sizes.size(); ++k) {
      if (s.sizes[k] < 1) {
        add(indexed("sizes", k), "expected an integer >= 1, got " + std::to_string(s.sizes[k]));
      } else if (capacities_ok && largest >= 1 && s.sizes[k] > largest) {
        add(indexed("sizes", k),
            "package " + std::to_string(k) + " has size " + std::to_string(s.sizes[k]) +
                ", more than any robot carries (at most " + std::to_string(largest) + ")");
      }
    }
  }
  if (check_length(s.speeds, fleet, "speed", "robot", add)) {
    for (std::size_t m = 0; m < s.speeds.size(); ++m) {
      if (!(s.speeds[m] > 0.0) || !std::isfinite(s.speeds[m])) {
        add(indexed("speed", m), "expected a finite number > 0 (m/s)");
      }
    }
  }
  if (check_length(s.ends, fleet, "ends", "robot", add)) {
    for (std::size_t m = 0; m < s.ends.size(); ++m) {
      if (s.ends[m]) check_point(indexed("ends", m), *s.ends[m]);
    }
  }
  for (std::size_t i = 0; i < s.transfer_points.size(); ++i) {
    check_point(indexed("transfer_points", i), s.transfer_points[i]);
  }
}

// Walls and shelves (docs/design.md §12): simple polygons of finite coordinates and a radius
// >= 0, the preconditions of free space. True when free space can be built from them.
template <typename Add>
bool check_obstacles(const Scenario& s, const Add& add) {
  bool ok = true;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::vector<Vec2>& o = s.obstacles[i];
    if (!std::all_of(o.begin(), o.end(), finite)) {
      add(indexed("obstacles", i), "expected finite coordinates");
      ok = false;
    } else if (const std::string problem = geometry::simplicity_problem(o); !problem.empty()) {
      add(indexed("obstacles", i), "expected a simple polygon, but " + problem);
      ok = false;
    }
  }
  if (!(s.robot_radius >= 0.0) || !std::isfinite(s.robot_radius)) {
    add("robot_radius", "expected a finite number >= 0 (m)");
    ok = false;
  }
  if (!(s.map_cell >= 0.0) || !std::isfinite(s.map_cell)) {
    add("map_cell", "expected a finite number >= 0 (m)");
  }
  return ok;
}

}  // namespace

int Scenario::zone_of_robot(int m) const {
  for (std::size_t z = 0; z < zones.size(); ++z) {
    if (std::find(zones[z].robots.begin(), zones[z].robots.end(), m) != zones[z].robots.end()) {
      return static_cast<int>(z);
    }
  }
  return -1;
}

std::vector<ScenarioProblem> find_scenario_problems(const Scenario& s) {
  std::vector<ScenarioProblem> problems;
  auto add = [&](std::string key, std::string message) {
    problems.push_back({std::move(key), std::move(message)});
  };
  if (s.capacity < 1)
    add("capacity", "expected an integer >= 1, got " + std::to_string(s.capacity));
  if (!(s.speed > 0.0) || !std::isfinite(s.speed))
    add("speed", "expected a finite number > 0 (m/s)");
  if (!(s.service_time >= 0.0) || !std::isfinite(s.service_time)) {
    add("service_time", "expected a finite number >= 0 (s)");
  }
  if (s.robots.empty()) add("robots", "expected at least one robot");

  bool workspace_ok = std::all_of(s.workspace.begin(), s.workspace.end(), finite);
  if (!workspace_ok) {
    add("workspace", "expected finite coordinates");
  } else if (const std::string problem = workspace_problem(s.workspace); !problem.empty()) {
    add("workspace", problem);
    workspace_ok = false;
  }
  const auto ccw = workspace_ok ? geometry::counter_clockwise(s.workspace) : std::vector<Vec2>{};
  const bool obstacles_ok = check_obstacles(s, add);
  // With obstacles or a workspace that is not convex, points must lie in free space.
  const auto space = workspace_ok && obstacles_ok
                         ? world::free_space_of(ccw, s.obstacles, s.robot_radius)
                         : nullptr;
  // Points may sit on the boundary; allow a relative rounding tolerance.
  double scale = 1.0;
  if (workspace_ok) {
    const auto box = geometry::bounding_box(ccw);
    scale = std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  }
  auto check_point = [&](const std::string& key, Vec2 p) {
    if (!finite(p)) {
      add(key, "expected finite coordinates");
    } else if (space) {
      if (std::string problem = world::free_point_problem(*space, p, 1e-9 * scale);
          !problem.empty()) {
        add(key, std::move(problem));
      }
    } else if (workspace_ok && !geometry::convex_contains(ccw, p, 1e-9 * scale)) {
      add(key, "point " + point_text(p) + " lies outside the workspace");
    }
  };
  if (s.has_depot) check_point("depot", s.depot);
  for (std::size_t i = 0; i < s.goals.size(); ++i) check_point(indexed("goals", i), s.goals[i]);
  for (std::size_t i = 0; i < s.robots.size(); ++i) check_point(indexed("robots", i), s.robots[i]);
  add_general_problems(s, check_point, add);

  // Operating limits (docs/design.md §9).
  if (!s.range.empty() && s.range.size() != s.robots.size()) {
    add("range", "expected one number for the fleet or one per robot (" +
                     std::to_string(s.robots.size()) + "), got a list of " +
                     std::to_string(s.range.size()));
  } else {
    for (std::size_t i = 0; i < s.range.size(); ++i) {
      if (!(s.range[i] > 0.0) || !std::isfinite(s.range[i])) {
        add(s.range.size() == 1 ? "range" : indexed("range", i),
            "expected a finite number > 0 (m)");
      }
    }
  }
  if (!(s.deadline > 0.0)) add("deadline", "expected a number > 0 (s)");
  // Voronoi cells are clipped to the workspace, which the clipping needs convex.
  if (workspace_ok && s.zone_kind == ZoneKind::kVoronoi && !geometry::is_convex(ccw)) {
    add("zones",
        "voronoi zones need a convex workspace (their cells are clipped to it); with this one "
        "give the zones as convex polygons");
  }
  if (workspace_ok && problems.empty()) {
    for (ScenarioProblem& p : limits::find_zone_problems(s)) problems.push_back(std::move(p));
  }
  return problems;
}

std::string workspace_problem(const std::vector<Vec2>& workspace) {
  const std::string problem = geometry::simplicity_problem(workspace);
  if (problem.empty()) return "";
  return "expected a simple polygon (edges that meet only at their shared vertices), but " +
         problem +
         ". A floor of any shape (an L, a U, rooms off a corridor) is one simple outline; walls "
         "and shelves inside it are 'obstacles' (docs/worlds.md, \"Obstacles and grid maps\")";
}

}  // namespace relayfleet
