#include "planner/geometry/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace relayfleet::geometry {
namespace {

// A point counts as strictly inside a grown piece when it lies this far (m) inside every edge;
// a path may run along an outline and through its corners.
constexpr double kInside = 1e-9;

// The Minkowski sum of a convex piece with a regular polygon of `sides` sides whose inscribed
// circle has radius `r`: the convex hull of every vertex plus every offset. One pair of the
// offsets' edges is axis-parallel, so a grown axis-aligned rectangle keeps its sides.
std::vector<Vec2> grow_piece(const std::vector<Vec2>& piece, double r, int sides) {
  std::vector<Vec2> offsets;
  const double circumradius = r / std::cos(M_PI / sides);
  for (int j = 0; j < sides; ++j) {
    const double angle = M_PI / sides + 2.0 * M_PI * j / sides;
    offsets.push_back({circumradius * std::cos(angle), circumradius * std::sin(angle)});
  }
  std::vector<Vec2> sums;
  sums.reserve(piece.size() * offsets.size());
  for (const Vec2& v : piece) {
    for (const Vec2& o : offsets) sums.push_back(v + o);
  }
  return convex_hull(std::move(sums));
}

// The parameter interval (lo, hi) of segment a + t (b - a), t in [0, 1], strictly inside the
// convex counter-clockwise polygon (kInside from every edge); lo >= hi when there is none.
std::pair<double, double> inside_interval(const GrownPiece& g, Vec2 a, Vec2 b) {
  double lo = 0.0;
  double hi = 1.0;
  const std::size_t n = g.normal.size();
  for (std::size_t i = 0; i < n && lo < hi; ++i) {
    // Signed distance inside the edge, linear in t: f(t) = fa + t (fb - fa); inside is f > kInside.
    const double fa = dot(g.normal[i], a) - g.offset[i] - kInside;
    const double fb = dot(g.normal[i], b) - g.offset[i] - kInside;
    if (fa <= 0.0 && fb <= 0.0) return {1.0, 0.0};
    if (fa > 0.0 && fb > 0.0) continue;
    const double t = fa / (fa - fb);
    if (fa <= 0.0) {
      lo = std::max(lo, t);
    } else {
      hi = std::min(hi, t);
    }
  }
  return {lo, hi};
}

bool strictly_inside(const GrownPiece& g, Vec2 p) {
  for (std::size_t i = 0; i < g.normal.size(); ++i) {
    if (dot(g.normal[i], p) - g.offset[i] <= kInside) return false;
  }
  return true;
}

bool box_holds(const Box& box, Vec2 p) {
  return p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y;
}

}  // namespace

FreeSpace::FreeSpace(std::vector<Vec2> workspace, std::vector<std::vector<Vec2>> obstacles,
                     double radius, int sides)
    : workspace_(counter_clockwise(std::move(workspace))), radius_(radius) {
  for (auto& o : obstacles) obstacles_.push_back(counter_clockwise(std::move(o)));
  hull_ = convex_hull(workspace_);
  pockets_ = hull_pockets(workspace_);

  const double grow = radius_ + kObstacleSkin;
  auto add = [&](const std::vector<Vec2>& polygon, int obstacle) {
    for (const auto& piece : convex_pieces(polygon)) {
      GrownPiece g;
      g.polygon = grow_piece(piece, grow, sides);
      g.obstacle = obstacle;
      g.box = bounding_box(g.polygon);
      for (std::size_t i = 0; i < g.polygon.size(); ++i) {
        const Vec2 e = g.polygon[(i + 1) % g.polygon.size()] - g.polygon[i];
        const Vec2 inward = (1.0 / norm(e)) * perpendicular(e);  // inward: counter-clockwise
        g.normal.push_back(inward);
        g.offset.push_back(dot(inward, g.polygon[i]));
      }
      pieces_.push_back(std::move(g));
    }
  };
  for (std::size_t i = 0; i < obstacles_.size(); ++i) add(obstacles_[i], static_cast<int>(i));
  for (const auto& pocket : pockets_) add(pocket, kOutside);
  index_pieces();

  // Corners: piece vertices inside the hull and inside no other piece.
  for (std::size_t p = 0; p < pieces_.size(); ++p) {
    const auto& poly = pieces_[p].polygon;
    for (std::size_t v = 0; v < poly.size(); ++v) {
      if (!convex_contains(hull_, poly[v], 1e-9)) continue;
      if (blocking(poly[v]) != -1) continue;
      corners_.push_back(poly[v]);
      corner_piece_.push_back(static_cast<int>(p));
      corner_vertex_.push_back(static_cast<int>(v));
    }
  }
}

void FreeSpace::index_pieces() {
  grid_box_ = bounding_box(hull_);
  for (const auto& g : pieces_) {
    grid_box_.lo = {std::min(grid_box_.lo.x, g.box.lo.x), std::min(grid_box_.lo.y, g.box.lo.y)};
    grid_box_.hi = {std::max(grid_box_.hi.x, g.box.hi.x), std::max(grid_box_.hi.y, g.box.hi.y)};
  }
  const double w = std::max(grid_box_.hi.x - grid_box_.lo.x, 1e-9);
  const double h = std::max(grid_box_.hi.y - grid_box_.lo.y, 1e-9);
  // About one piece per cell, at most 1024 cells a side.
  cell_ =
      std::max({std::sqrt(w * h / static_cast<double>(std::max<std::size_t>(pieces_.size(), 1))),
                w / 1024.0, h / 1024.0});
  cols_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  auto col_of = [&](double x) {
    return std::clamp(static_cast<int>((x - grid_box_.lo.x) / cell_), 0, cols_ - 1);
  };
  auto row_of = [&](double y) {
    return std::clamp(static_cast<int>((y - grid_box_.lo.y) / cell_), 0, rows_ - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(cols_) * rows_);
  for (std::size_t p = 0; p < pieces_.size(); ++p) {
    const Box& b = pieces_[p].box;
    for (int r = row_of(b.lo.y); r <= row_of(b.hi.y); ++r) {
      for (int c = col_of(b.lo.x); c <= col_of(b.hi.x); ++c) {
        cells[static_cast<std::size_t>(r) * cols_ + c].push_back(static_cast<int>(p));
      }
    }
  }
  cell_start_.assign(1, 0);
  for (const auto& cell : cells) {
    cell_pieces_.insert(cell_pieces_.end(), cell.begin(), cell.end());
    cell_start_.push_back(cell_pieces_.size());
  }
}

int FreeSpace::blocking(Vec2 p) const {
  if (!polygon_contains(workspace_, p, 1e-9)) return kOutside;
  if (pieces_.empty()) return -1;
  const int c = std::clamp(static_cast<int>((p.x - grid_box_.lo.x) / cell_), 0, cols_ - 1);
  const int r = std::clamp(static_cast<int>((p.y - grid_box_.lo.y) / cell_), 0, rows_ - 1);
  const std::size_t cell = static_cast<std::size_t>(r) * cols_ + c;
  for (std::size_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const GrownPiece& g = pieces_[cell_pieces_[k]];
    if (box_holds(g.box, p) && strictly_inside(g, p)) return g.obstacle;
  }
  return -1;
}

// Calls f(cell index, t_exit) for every grid cell segment a-b passes, in order from a, where
// t_exit is the segment parameter at which it leaves the cell; stops when f returns true.
template <class F>
void FreeSpace::visit_cells(Vec2 a, Vec2 b, F&& f) const {
  const double fx = (a.x - grid_box_.lo.x) / cell_;
  const double fy = (a.y - grid_box_.lo.y) / cell_;
  int c = std::clamp(static_cast<int>(std::floor(fx)), 0, cols_ - 1);
  int r = std::clamp(static_cast<int>(std::floor(fy)), 0, rows_ - 1);
  const double dx = (b.x - a.x) / cell_;
  const double dy = (b.y - a.y) / cell_;
  const int step_c = dx > 0 ? 1 : -1;
  const int step_r = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_c = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double delta_r = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  double next_c = dx > 0 ? (c + 1 - fx) / dx : dx < 0 ? (fx - c) / -dx : kInf;
  double next_r = dy > 0 ? (r + 1 - fy) / dy : dy < 0 ? (fy - r) / -dy : kInf;
  while (true) {
    const double exit = std::min({next_c, next_r, 1.0});
    if (f(static_cast<std::size_t>(r) * cols_ + c, exit) || exit >= 1.0) return;
    if (next_c < next_r) {
      c += step_c;
      next_c += delta_c;
    } else {
      r += step_r;
      next_r += delta_r;
    }
    if (c < 0 || c >= cols_ || r < 0 || r >= rows_) return;
  }
}

std::optional<Crossing> FreeSpace::crossing(Vec2 a, Vec2 b, bool nearest) const {
  std::optional<Crossing> best;
  double best_t = 2.0;
  if (pieces_.empty() || a == b) return best;
  const double x_lo = std::min(a.x, b.x);
  const double x_hi = std::max(a.x, b.x);
  const double y_lo = std::min(a.y, b.y);
  const double y_hi = std::max(a.y, b.y);
  visit_cells(a, b, [&](std::size_t cell, double exit) {
    for (std::size_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const GrownPiece& g = pieces_[cell_pieces_[k]];
      if (g.box.hi.x < x_lo || g.box.lo.x > x_hi || g.box.hi.y < y_lo || g.box.lo.y > y_hi) {
        continue;
      }
      const auto [lo, hi] = inside_interval(g, a, b);
      if (lo < hi && lo < best_t) {
        best_t = lo;
        best = Crossing{g.obstacle, lerp(a, b, 0.5 * (lo + hi))};
        if (!nearest) return true;
      }
    }
    return best_t <= exit;  // nothing later along the segment can enter sooner
  });
  return best;
}

bool FreeSpace::tangent(Vec2 p, int corner) const {
  const auto& poly = pieces_[corner_piece_[corner]].polygon;
  const std::size_t n = poly.size();
  const std::size_t v = corner_vertex_[corner];
  const Vec2 c = poly[v];
  if (p == c) return true;
  const double before = cross(p, c, poly[(v + n - 1) % n]);
  const double after = cross(p, c, poly[(v + 1) % n]);
  return !((before > 0.0 && after < 0.0) || (before < 0.0 && after > 0.0));
}

}  // namespace relayfleet::geometry
