#include "planner/limits/zones.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <queue>

#include "planner/core/point_text.hpp"
#include "planner/geometry/clip.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/geometry/voronoi.hpp"

namespace relayfleet::limits {
namespace {

std::string ids_text(const std::vector<int>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 8; ++i) out += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > 8) out += ", ... (" + std::to_string(ids.size()) + " in all)";
  return out;
}

std::string zone_key(std::size_t z) { return "zones[" + std::to_string(z) + "]"; }

}  // namespace

double zone_tolerance(const Scenario& s) {
  if (s.workspace.size() < 3) return 1e-9;
  const auto box = geometry::bounding_box(s.workspace);
  return 1e-9 * std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
}

std::vector<Zone> voronoi_zones(const std::vector<Vec2>& robots, const std::vector<Vec2>& workspace) {
  const geometry::VoronoiDiagram diagram = geometry::compute_voronoi(robots, workspace);
  std::vector<Zone> zones;
  std::vector<int> zone_of(robots.size(), -1);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (!diagram.cells[r].polygon.empty()) {
      zone_of[r] = static_cast<int>(zones.size());
      zones.push_back({diagram.cells[r].polygon, {static_cast<int>(r)}});
      continue;
    }
    // A start that coincides with a lower robot's shares that robot's cell.
    for (std::size_t o = 0; o < r; ++o) {
      if (robots[o] == robots[r] && zone_of[o] >= 0) {
        zone_of[r] = zone_of[o];
        zones[zone_of[o]].robots.push_back(static_cast<int>(r));
        break;
      }
    }
  }
  return zones;
}

std::vector<Zone> grid_zones(const std::vector<Vec2>& workspace, int cols, int rows) {
  const auto ccw = geometry::counter_clockwise(workspace);
  const auto box = geometry::bounding_box(ccw);
  const double w = (box.hi.x - box.lo.x) / cols, h = (box.hi.y - box.lo.y) / rows;
  std::vector<Zone> zones;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x0 = box.lo.x + c * w, y0 = box.lo.y + r * h;
      const double x1 = c + 1 == cols ? box.hi.x : x0 + w, y1 = r + 1 == rows ? box.hi.y : y0 + h;
      std::vector<Vec2> cell = geometry::clip_convex({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, ccw);
      if (cell.size() >= 3 && geometry::signed_area2(cell) > 1e-12 * w * h) zones.push_back({cell, {}});
    }
  }
  return zones;
}

std::vector<Zone> resolve_zones(const world::ZoneSpec& spec, const std::vector<Vec2>& robots,
                                const std::vector<Vec2>& workspace) {
  Scenario probe;
  probe.workspace = workspace;
  const double tol = zone_tolerance(probe);
  std::vector<Zone> zones;
  switch (spec.mode) {
    case world::ZoneMode::kNone:
      return zones;
    case world::ZoneMode::kVoronoi:
      return voronoi_zones(robots, geometry::counter_clockwise(workspace));
    case world::ZoneMode::kGrid:
      zones = grid_zones(workspace, spec.cols, spec.rows);
      break;
    case world::ZoneMode::kPolygons:
      zones = spec.polygons;
      if (spec.robots_listed) return zones;
      break;
  }
  assign_robots_by_start(&zones, robots, tol);
  return zones;
}

bool zone_contains(const Zone& zone, Vec2 p, double tol) {
  return geometry::convex_contains(zone.polygon, p, tol);
}

double zone_excess(const Zone& zone, Vec2 p) {
  const std::vector<Vec2>& poly = zone.polygon;
  double worst = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.size()];
    const double len = distance(a, b);
    if (len <= 0.0) continue;
    // Counter-clockwise: the inside is to the left of every edge.
    worst = std::max(worst, -cross(a, b, p) / len);
  }
  return worst;
}

void assign_robots_by_start(std::vector<Zone>* zones, const std::vector<Vec2>& robots, double tol) {
  for (Zone& z : *zones) z.robots.clear();
  for (std::size_t r = 0; r < robots.size(); ++r) {
    for (Zone& z : *zones) {
      if (zone_contains(z, robots[r], tol)) {
        z.robots.push_back(static_cast<int>(r));
        break;
      }
    }
  }
}

std::vector<int> zones_containing(const Scenario& s, Vec2 p) {
  std::vector<int> out;
  const double tol = zone_tolerance(s);
  for (std::size_t z = 0; z < s.zones.size(); ++z) {
    if (zone_contains(s.zones[z], p, tol)) out.push_back(static_cast<int>(z));
  }
  return out;
}

bool robot_may_be_at(const Scenario& s, int robot, Vec2 p) {
  if (!s.has_zones()) return true;
  const int z = s.zone_of_robot(robot);
  return z >= 0 && zone_contains(s.zones[z], p, zone_tolerance(s));
}

std::vector<SharedEdge> shared_edges(const std::vector<Zone>& zones, double min_length) {
  std::vector<SharedEdge> out;
  for (std::size_t a = 0; a < zones.size(); ++a) {
    const auto& pa = zones[a].polygon;
    for (std::size_t b = a + 1; b < zones.size(); ++b) {
      const auto& pb = zones[b].polygon;
      double best = 0.0;
      SharedEdge found{static_cast<int>(a), static_cast<int>(b), {}, {}};
      for (std::size_t i = 0; i < pa.size(); ++i) {
        const Vec2 u = pa[i], v = pa[(i + 1) % pa.size()];
        const double len = distance(v, u);
        if (len <= 0.0) continue;
        const Vec2 d{(v.x - u.x) / len, (v.y - u.y) / len};
        const double tol = 1e-9 * std::max(1.0, len);
        for (std::size_t j = 0; j < pb.size(); ++j) {
          const Vec2 s0 = pb[j], s1 = pb[(j + 1) % pb.size()];
          // Collinear: both ends of b's edge on a's edge line.
          if (std::abs(cross(u, v, s0)) / len > tol || std::abs(cross(u, v, s1)) / len > tol) continue;
          const double t0 = dot(s0 - u, d);
          const double t1 = dot(s1 - u, d);
          const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(len, std::max(t0, t1));
          if (hi - lo > std::max(min_length, best)) {
            best = hi - lo;
            found.p = u + lo * d;
            found.q = u + hi * d;
          }
        }
      }
      if (best > min_length) out.push_back(found);
    }
  }
  return out;
}

std::vector<ScenarioProblem> find_zone_problems(const Scenario& s) {
  std::vector<ScenarioProblem> problems;
  if (!s.has_zones()) return problems;
  const double tol = zone_tolerance(s);
  const auto polygon_key = [](std::size_t z) { return zone_key(z) + ".polygon"; };
  for (std::size_t z = 0; z < s.zones.size(); ++z) {
    if (!geometry::is_convex(s.zones[z].polygon)) {
      problems.push_back({polygon_key(z),
                          "expected a convex polygon: at least 3 distinct vertices, positive area, "
                          "every turn the same way"});
    }
  }
  if (!problems.empty()) return problems;
  // Zones may share edges, never area: the later of two overlapping polygons is at fault.
  for (std::size_t b = 1; b < s.zones.size(); ++b) {
    for (std::size_t a = 0; a < b; ++a) {
      // Zone overlaps and grid cells take the clipper's default tie rule, OnLine::kBoundary, which
      // never repeats a vertex, as a zone must not (geometry::is_convex).
      const auto overlap = geometry::clip_convex(s.zones[a].polygon, s.zones[b].polygon);
      const double area = overlap.size() >= 3 ? 0.5 * geometry::signed_area2(overlap) : 0.0;
      const double smaller = 0.5 * std::min(geometry::signed_area2(s.zones[a].polygon),
                                            geometry::signed_area2(s.zones[b].polygon));
      if (area > 1e-9 * smaller) {
        char amount[48];
        std::snprintf(amount, sizeof amount, "%.6g", area);
        problems.push_back({polygon_key(b), "overlaps " + zone_key(a) + " (" + amount +
                                                " m^2 in common); zones may share edges, not area"});
      }
    }
  }
  if (s.has_depot && zones_containing(s, s.depot).empty()) {
    problems.push_back(
        {"depot", "point " + point_text(s.depot) + " lies in no zone; zones must cover the depot"});
  }
  for (std::size_t k = 0; k < s.origins.size(); ++k) {
    if (zones_containing(s, s.origins[k]).empty()) {
      problems.push_back({"origins[" + std::to_string(k) + "]",
                          "point " + point_text(s.origins[k]) +
                              " lies in no zone; zones must cover every origin"});
    }
  }
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    if (zones_containing(s, s.goals[g]).empty()) {
      problems.push_back({"goals[" + std::to_string(g) + "]",
                          "point " + point_text(s.goals[g]) +
                              " lies in no zone; zones must cover every goal"});
    }
  }
  std::vector<int> count(s.robots.size(), 0);
  for (std::size_t z = 0; z < s.zones.size(); ++z) {
    for (std::size_t i = 0; i < s.zones[z].robots.size(); ++i) {
      const int r = s.zones[z].robots[i];
      const std::string key = zone_key(z) + ".robots[" + std::to_string(i) + "]";
      if (r < 0 || r >= s.fleet_size()) {
        problems.push_back({key, "names robot " + std::to_string(r) + ", but the scenario has " +
                                     std::to_string(s.fleet_size())});
        continue;
      }
      ++count[r];
      if (!zone_contains(s.zones[z], s.robots[r], tol)) {
        problems.push_back({key, "robot " + std::to_string(r) + " starts at " +
                                     point_text(s.robots[r]) +
                                     ", outside the zone it is confined to"});
      }
    }
  }
  for (std::size_t r = 0; r < count.size(); ++r) {
    const std::string key = "robots[" + std::to_string(r) + "]";
    const std::string start = "starts at " + point_text(s.robots[r]) + " and ";
    if (count[r] == 0) problems.push_back({key, start + "is confined to no zone"});
    if (count[r] > 1) problems.push_back({key, start + "is confined to more than one zone"});
  }
  return problems;
}

std::vector<StrandedZone> stranded_zones(const Scenario& s) {
  std::vector<StrandedZone> out;
  if (!s.has_zones()) return out;
  // Packages leave from the depot's zone only in today's special case; with origins (or no
  // depot) this proof is not made yet, and claiming nothing is never false.
  for (const FeatureUse& use : find_features(s)) {
    if (use.feature == Feature::kOrigins || use.feature == Feature::kNoDepot) return out;
  }
  const std::size_t n = s.zones.size();
  // Packages move only through zones that have robots, across edges of positive length.
  std::vector<std::vector<int>> next(n);
  for (const SharedEdge& e : shared_edges(s.zones, 1e3 * zone_tolerance(s))) {  // 1e-6 of the size
    if (s.zones[e.a].robots.empty() || s.zones[e.b].robots.empty()) continue;
    next[e.a].push_back(e.b);
    next[e.b].push_back(e.a);
  }
  std::vector<bool> reached(n, false);
  std::queue<int> todo;
  for (int z : zones_containing(s, s.depot)) {
    if (!s.zones[z].robots.empty()) {
      reached[z] = true;
      todo.push(z);
    }
  }
  while (!todo.empty()) {
    const int z = todo.front();
    todo.pop();
    for (int w : next[z]) {
      if (!reached[w]) {
        reached[w] = true;
        todo.push(w);
      }
    }
  }
  // Per zone, the goals that no reached zone holds.
  std::vector<std::vector<int>> stranded(n);
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    const auto in = zones_containing(s, s.goals[g]);
    if (std::any_of(in.begin(), in.end(), [&](int z) { return reached[z]; })) continue;
    if (!in.empty()) stranded[in.front()].push_back(static_cast<int>(g));
  }
  for (std::size_t z = 0; z < n; ++z) {
    if (!stranded[z].empty()) out.push_back({static_cast<int>(z), stranded[z], !s.zones[z].robots.empty()});
  }
  return out;
}

std::string stranded_reason(const StrandedZone& z) {
  const std::string what = "holds goals " + ids_text(z.goals);
  if (!z.has_robots) return what + " but no robot";
  return what + " but is not connected to the depot's zone through zones with robots sharing edges "
                "of positive length";
}

std::vector<std::string> zone_infeasibility(const Scenario& s) {
  std::vector<std::string> reasons;
  for (const StrandedZone& z : stranded_zones(s)) {
    reasons.push_back(zone_key(static_cast<std::size_t>(z.zone)) + " " + stranded_reason(z));
  }
  return reasons;
}

}  // namespace relayfleet::limits
