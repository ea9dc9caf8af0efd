#include "sim/walls.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/geometry/free_space.hpp"
#include "sim/text.hpp"

namespace relayfleet::sim {
namespace {

// At most this many grid cells per edge: the grid's memory stays linear in the edges.
constexpr double kCellsPerEdge = 4.0;

/// The convex hull of `points`, counter-clockwise, without collinear vertices (monotone chain).
std::vector<Vec2> hull_of(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

/// Sets the hull of a workspace that is not convex as the boundary and appends its pockets:
/// between two consecutive hull vertices that are not neighbours on the outline, the outline's
/// stretch from one to the other closed by the hull's edge (the same regions as
/// geometry::FreeSpace::pockets()).
void add_pockets(const Scenario& scenario, Walls* walls) {
  const std::vector<Vec2> outline = geometry::counter_clockwise(scenario.workspace);
  walls->boundary = hull_of(outline);
  const std::size_t n = outline.size();
  std::vector<std::size_t> at;  // per hull vertex, its index on the outline (in outline order)
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(walls->boundary.begin(), walls->boundary.end(), outline[i]) !=
        walls->boundary.end()) {
      at.push_back(i);
    }
  }
  for (std::size_t h = 0; h < at.size(); ++h) {
    const std::size_t i = at[h];
    const std::size_t j = at[(h + 1) % at.size()];
    if ((i + 1) % n == j) continue;
    std::vector<Vec2> pocket;
    for (std::size_t v = i;; v = (v + 1) % n) {
      pocket.push_back(outline[v]);
      if (v == j) break;
    }
    // The workspace lies left of the outline, so the pocket right of it: clockwise as walked.
    std::reverse(pocket.begin(), pocket.end());
    if (geometry::signed_area2(pocket) <= 1e-12) continue;  // collinear with the hull's edge
    walls->solids.push_back(std::move(pocket));
    walls->ids.push_back(geometry::kOutside);
  }
}

double point_segment_distance2(Vec2 p, Vec2 a, Vec2 b) {
  return squared_distance(p, closest_on_segment(p, a, b));
}

// -1, 0 or 1: the side of the line o-a that b lies on.
int orientation(Vec2 o, Vec2 a, Vec2 b) {
  const double c = cross(o, a, b);
  return c > 0.0 ? 1 : c < 0.0 ? -1 : 0;
}

bool on_segment(Vec2 p, Vec2 a, Vec2 b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(c, a, b)) || (o2 == 0 && on_segment(d, a, b)) ||
         (o3 == 0 && on_segment(a, c, d)) || (o4 == 0 && on_segment(b, c, d));
}

}  // namespace

double body_radius(const Scenario& scenario, const SimConfig& config) {
  if (scenario.robot_radius > 0.0) return scenario.robot_radius;
  if (!scenario.obstacles.empty() || !geometry::is_convex(scenario.workspace)) {
    return kPointRobotRadius;
  }
  return config.robot_radius;
}

SimConfig run_config(const Scenario& scenario, const SimConfig& config) {
  SimConfig out = config;
  out.robot_radius = body_radius(scenario, config);
  return out;
}

Walls walls_of(const Scenario& scenario) {
  Walls walls;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const std::vector<Vec2>& poly = scenario.obstacles[i];
    if (poly.size() < 3 || geometry::signed_area2(poly) <= 0.0) {
      throw std::invalid_argument("obstacle " + std::to_string(i) +
                                  " is not a counter-clockwise polygon of at least 3 vertices");
    }
    walls.solids.push_back(poly);
    walls.ids.push_back(static_cast<int>(i));
  }
  if (geometry::is_convex(scenario.workspace)) {
    walls.boundary = geometry::counter_clockwise(scenario.workspace);
  } else {
    add_pockets(scenario, &walls);
  }
  return walls;
}

std::string solid_name(int id) {
  return id == geometry::kOutside ? "the workspace's outline" : "obstacle " + std::to_string(id);
}

std::string wall_contact_message(int robot, int id, Vec2 point, double t, int action,
                                 const Action* current, const std::vector<int>& load) {
  return "robot " + std::to_string(robot) + " touched " + solid_name(id) + " at " +
         point_text(point) + " at t = " + format_number(t) + " s" + action_text(action, current) +
         ", " + load_text(load);
}

double segment_distance2(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance2(a, c, d), point_segment_distance2(b, c, d),
                   point_segment_distance2(c, a, b), point_segment_distance2(d, a, b)});
}

WallGrid::WallGrid(const std::vector<std::vector<Vec2>>& solids, double reach) : reach_(reach) {
  for (std::size_t s = 0; s < solids.size(); ++s) {
    const std::vector<Vec2>& poly = solids[s];
    for (std::size_t i = 0; i < poly.size(); ++i) {
      from_.push_back(poly[i]);
      to_.push_back(poly[(i + 1) % poly.size()]);
      solid_.push_back(static_cast<int>(s));
    }
  }
  if (from_.empty()) return;
  box_ = geometry::bounding_box(from_);
  const double w = std::max(box_.hi.x - box_.lo.x, 1e-9);
  const double h = std::max(box_.hi.y - box_.lo.y, 1e-9);
  // Cells about the size of an edge (area / edges), and at least twice the reach.
  const double n = static_cast<double>(from_.size());
  cell_ = std::max({2.0 * reach_, std::sqrt(w * h / (kCellsPerEdge * n)), 1e-3});
  cols_ = static_cast<int>(std::floor(w / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(h / cell_)) + 1;
  // Counting sort of the edges into the cells their boxes overlap.
  std::vector<std::size_t> count(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  const auto for_cells = [this](std::size_t e, auto&& f) {
    const int c0 = column(std::min(from_[e].x, to_[e].x));
    const int c1 = column(std::max(from_[e].x, to_[e].x));
    const int r0 = row(std::min(from_[e].y, to_[e].y));
    const int r1 = row(std::max(from_[e].y, to_[e].y));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) f(static_cast<std::size_t>(r) * cols_ + c);
    }
  };
  for (std::size_t e = 0; e < from_.size(); ++e)
    for_cells(e, [&](std::size_t k) { ++count[k + 1]; });
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  cell_start_ = count;
  cell_edges_.resize(count.back());
  for (std::size_t e = 0; e < from_.size(); ++e) {
    for_cells(e, [&](std::size_t k) { cell_edges_[count[k]++] = static_cast<int>(e); });
  }
}

int WallGrid::column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - box_.lo.x) / cell_)), 0, cols_ - 1);
}

int WallGrid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - box_.lo.y) / cell_)), 0, rows_ - 1);
}

std::optional<int> WallGrid::touched(Vec2 a, Vec2 b) const {
  if (from_.empty()) return std::nullopt;
  const double r = reach_;
  // Nothing to find beyond the grid's box (widened by the reach).
  if (std::max(a.x, b.x) < box_.lo.x - r || std::min(a.x, b.x) > box_.hi.x + r ||
      std::max(a.y, b.y) < box_.lo.y - r || std::min(a.y, b.y) > box_.hi.y + r) {
    return std::nullopt;
  }
  const double r2 = r * r;
  double best = 0.0;
  int found = -1;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const int c0 = column(std::min(a.x, b.x) - r);
  const int c1 = column(std::max(a.x, b.x) + r);
  for (int c = c0; c <= c1; ++c) {
    // The rows the segment, widened by the reach, meets within this column.
    const double x0 = box_.lo.x + c * cell_ - r;
    const double x1 = x0 + cell_ + 2.0 * r;
    double y_lo = std::min(a.y, b.y);
    double y_hi = std::max(a.y, b.y);
    if (std::abs(dx) > 1e-12) {
      const double t0 = std::clamp((x0 - a.x) / dx, 0.0, 1.0);
      const double t1 = std::clamp((x1 - a.x) / dx, 0.0, 1.0);
      y_lo = std::min(a.y + t0 * dy, a.y + t1 * dy);
      y_hi = std::max(a.y + t0 * dy, a.y + t1 * dy);
    }
    const int r0 = row(y_lo - r);
    const int r1 = row(y_hi + r);
    for (int rr = r0; rr <= r1; ++rr) {
      const std::size_t k = static_cast<std::size_t>(rr) * cols_ + c;
      for (std::size_t i = cell_start_[k]; i < cell_start_[k + 1]; ++i) {
        const int e = cell_edges_[i];
        const double d2 = segment_distance2(a, b, from_[e], to_[e]);
        if (d2 >= r2) continue;
        if (found < 0 || d2 < best || (d2 == best && e < found)) {
          best = d2;
          found = e;
        }
      }
    }
  }
  if (found < 0) return std::nullopt;
  return solid_[found];
}

bool legs_clear_of_walls(const Scenario& scenario, const Plan& plan, const WallGrid& grid,
                         double arrival_tolerance) {
  for (const Timeline& tl : plan.timelines) {
    if (tl.robot < 0 || tl.robot >= scenario.fleet_size()) continue;
    Vec2 at = scenario.robots[tl.robot];
    for (const Action& a : tl.actions) {
      if (a.kind != ActionKind::kTravel || distance(at, a.to) <= arrival_tolerance) continue;
      if (grid.touched(at, a.to)) return false;
      at = a.to;
    }
  }
  return true;
}

}  // namespace relayfleet::sim
