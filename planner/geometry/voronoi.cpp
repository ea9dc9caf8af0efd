#include "planner/geometry/voronoi.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <tuple>
#include <utility>

#include "planner/geometry/clip.hpp"
#include "planner/geometry/polygon.hpp"

namespace relayfleet::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Vertices closer than this fraction of the workspace size are one vertex, and a vertex this
// close to a clipping line counts as on it: below this the coordinates are rounding noise.
constexpr double kMergeTolerance = 1e-12;

// Uniform grid of point ids, stored CSR: ids of grid cell c are ids[cell_start[c]..[c + 1]).
// GeneratorIndex keeps its own copy of the arrays, so the search code reads them through spans.
struct GridShape {
  Vec2 origin;             // m, corner of grid cell (0, 0)
  double cell_size = 1.0;  // m
  int nx = 1;
  int ny = 1;
};

struct GridRef : GridShape {
  std::span<const int> cell_start;
  std::span<const int> ids;
};

struct Grid : GridShape {
  std::vector<int> cell_start;
  std::vector<int> ids;

  GridRef ref() const { return {{*this}, cell_start, ids}; }
};

int cell_coordinate(double coord, double origin, double cell_size, int count) {
  const double c = std::floor((coord - origin) / cell_size);
  if (!(c > 0.0)) return 0;
  if (c >= static_cast<double>(count - 1)) return count - 1;
  return static_cast<int>(c);
}

int cell_of(const GridShape& g, Vec2 p) {
  return cell_coordinate(p.y, g.origin.y, g.cell_size, g.ny) * g.nx +
         cell_coordinate(p.x, g.origin.x, g.cell_size, g.nx);
}

// About one point per grid cell. The second term keeps collinear sets (zero-area box) from
// collapsing into one cell; with it there are at most 3 n + 1 grid cells.
Grid build_grid(const std::vector<Vec2>& points, const std::vector<int>& ids) {
  Grid g;
  if (ids.empty()) {
    g.cell_start = {0, 0};
    return g;
  }
  Vec2 lo = points[ids.front()];
  Vec2 hi = lo;
  for (int id : ids) {
    lo = {std::min(lo.x, points[id].x), std::min(lo.y, points[id].y)};
    hi = {std::max(hi.x, points[id].x), std::max(hi.y, points[id].y)};
  }
  const double w = hi.x - lo.x;
  const double h = hi.y - lo.y;
  const auto n = static_cast<double>(ids.size());
  g.cell_size = std::max(std::sqrt(w * h / n), std::max(w, h) / n);
  if (!(g.cell_size > 0.0)) g.cell_size = 1.0;  // all points coincide
  g.origin = lo;
  g.nx = static_cast<int>(std::floor(w / g.cell_size)) + 1;
  g.ny = static_cast<int>(std::floor(h / g.cell_size)) + 1;
  // Counting sort of the ids by grid cell.
  std::vector<int> cell(ids.size());
  g.cell_start.assign(static_cast<std::size_t>(g.nx) * g.ny + 1, 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    cell[k] = cell_of(g, points[ids[k]]);
    ++g.cell_start[cell[k] + 1];
  }
  std::partial_sum(g.cell_start.begin(), g.cell_start.end(), g.cell_start.begin());
  std::vector<int> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  g.ids.resize(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) g.ids[fill[cell[k]]++] = ids[k];
  return g;
}

// Calls visit(id) for every id in the grid cells at Chebyshev distance exactly r from cell
// (cx, cy).
template <class Visit>
void visit_ring(const GridRef& g, int cx, int cy, int r, Visit&& visit) {
  auto visit_row = [&](int y, int x0, int x1) {
    if (y < 0 || y >= g.ny) return;
    x0 = std::max(x0, 0);
    x1 = std::min(x1, g.nx - 1);
    if (x0 > x1) return;
    // The cells of one row are contiguous in CSR order.
    const int begin = g.cell_start[y * g.nx + x0];
    const int end = g.cell_start[y * g.nx + x1 + 1];
    for (int k = begin; k < end; ++k) visit(g.ids[k]);
  };
  if (r == 0) return visit_row(cy, cx, cx);
  visit_row(cy - r, cx - r, cx + r);
  visit_row(cy + r, cx - r, cx + r);
  for (int y = std::max(cy - r + 1, 0); y <= std::min(cy + r - 1, g.ny - 1); ++y) {
    visit_row(y, cx - r, cx - r);
    visit_row(y, cx + r, cx + r);
  }
}

// A lower bound on the distance from p to every point stored outside the block of grid cells
// within Chebyshev distance r of (cx, cy); infinity once that block covers the grid.
double unscanned_distance(const GridShape& g, Vec2 p, int cx, int cy, int r) {
  double d = kInf;
  if (cx - r > 0) d = std::min(d, p.x - (g.origin.x + (cx - r) * g.cell_size));
  if (cx + r < g.nx - 1) d = std::min(d, g.origin.x + (cx + r + 1) * g.cell_size - p.x);
  if (cy - r > 0) d = std::min(d, p.y - (g.origin.y + (cy - r) * g.cell_size));
  if (cy + r < g.ny - 1) d = std::min(d, g.origin.y + (cy + r + 1) * g.cell_size - p.y);
  if (d == kInf) return d;
  // Binning divides in floating point, so a point may sit a hair across its cell's edge.
  const double extent = std::abs(g.origin.x) + std::abs(g.origin.y) + (g.nx + g.ny) * g.cell_size;
  return std::max(0.0, d - 1e-9 * g.cell_size - 1e-12 * extent);
}

// Drops each vertex within `tol` of the previously kept one. The edge between them has zero
// length, so the kept vertex takes the dropped vertex's outgoing label.
void remove_duplicate_vertices(VoronoiCell& cell, double tol) {
  const double tol2 = tol * tol;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < cell.polygon.size(); ++k) {
    if (kept > 0 && squared_distance(cell.polygon[k], cell.polygon[kept - 1]) <= tol2) {
      cell.edge_neighbor[kept - 1] = cell.edge_neighbor[k];
      continue;
    }
    cell.polygon[kept] = cell.polygon[k];
    cell.edge_neighbor[kept] = cell.edge_neighbor[k];
    ++kept;
  }
  // Closing edge: the last vertex duplicates the first; its outgoing (zero-length) edge goes.
  while (kept > 1 && squared_distance(cell.polygon[kept - 1], cell.polygon[0]) <= tol2) --kept;
  cell.polygon.resize(kept);
  cell.edge_neighbor.resize(kept);
  // A cell thinner than the tolerance everywhere is noise, not area. The area is taken about
  // the first vertex: about the origin it cancels badly far from the origin.
  double perimeter = 0.0;
  double area2 = 0.0;
  for (std::size_t k = 0; k < kept; ++k) {
    const Vec2 u = cell.polygon[k];
    const Vec2 v = cell.polygon[(k + 1) % kept];
    perimeter += distance(u, v);
    area2 += cross(u - cell.polygon[0], v - cell.polygon[0]);
  }
  if (kept < 3 || area2 <= tol * perimeter) {
    cell.polygon.clear();
    cell.edge_neighbor.clear();
  }
}

// The part of `in` on p's side of the bisector of p and q, with the new edge labelled `label`,
// written to `out`. Returns false (and leaves `out` alone) when the bisector does not cut `in`,
// the common case, so the caller can skip a copy. A vertex within tol of the bisector counts as
// inside, and the repeats that makes are merged here with their labels.
bool clip_by_bisector(const VoronoiCell& in, Vec2 p, Vec2 q, int label, double tol,
                      VoronoiCell& out) {
  // The midpoint form a·(x - m) <= 0 is the half-plane a·x <= (|q|^2 - |p|^2) / 2 without the
  // cancellation that form suffers far from the origin.
  const HalfPlane nearer_p{q - p, 0.5 * (p + q)};
  if (!clip_half_plane(in.polygon, in.edge_neighbor, nearer_p, {tol, OnLine::kInside}, label,
                       out.polygon, out.edge_neighbor)) {
    return false;
  }
  remove_duplicate_vertices(out, tol);
  return true;
}

double max_squared_distance(const std::vector<Vec2>& polygon, Vec2 p) {
  double r2 = 0.0;
  for (Vec2 v : polygon) r2 = std::max(r2, squared_distance(v, p));
  return r2;
}

// Builds the cells of distinct generators one at a time, reusing its buffers.
class CellBuilder {
 public:
  CellBuilder(const std::vector<Vec2>& generators, GridRef grid, const VoronoiCell& workspace,
              double tol)
      : generators_(generators), grid_(grid), workspace_(workspace), tol_(tol) {}

  VoronoiCell build(int i);

 private:
  const std::vector<Vec2>& generators_;
  GridRef grid_;
  const VoronoiCell& workspace_;
  double tol_;
  std::vector<std::pair<double, int>> queue_;  // min-heap of (squared distance m^2, id)
  VoronoiCell scratch_;
};

// Generators come off the queue in increasing distance (ties by id): a queued one is popped
// only when no unscanned grid cell can hold a nearer one. A generator farther than twice the
// cell's reach R (max distance from p to its vertices) has its bisector beyond R, so it cannot
// cut the cell, and neither can any farther one: that ends the search.
VoronoiCell CellBuilder::build(int i) {
  const Vec2 p = generators_[i];
  VoronoiCell cell = workspace_;
  // Slack on the stopping test: a bisector at exactly 2R can only touch the cell.
  double stop2 = 4.0 * max_squared_distance(cell.polygon, p) * (1.0 + 1e-9);
  const int c = cell_of(grid_, p);
  const int cx = c % grid_.nx;
  const int cy = c / grid_.nx;
  queue_.clear();
  for (int r = 0; !cell.polygon.empty(); ++r) {
    visit_ring(grid_, cx, cy, r, [&](int j) {
      if (j == i) return;
      queue_.emplace_back(squared_distance(p, generators_[j]), j);
      std::push_heap(queue_.begin(), queue_.end(), std::greater<>());
    });
    const double bound = unscanned_distance(grid_, p, cx, cy, r);
    const double bound2 = bound * bound;
    while (!queue_.empty() && queue_.front().first <= bound2) {
      std::pop_heap(queue_.begin(), queue_.end(), std::greater<>());
      const auto [d2, j] = queue_.back();
      queue_.pop_back();
      if (d2 > stop2) return cell;
      if (clip_by_bisector(cell, p, generators_[j], j, tol_, scratch_)) {
        std::swap(cell, scratch_);
        stop2 = 4.0 * max_squared_distance(cell.polygon, p) * (1.0 + 1e-9);
        if (cell.polygon.empty()) break;
      }
    }
    if (bound == kInf || bound2 > stop2) break;
  }
  return cell;
}

// owner[i]: the lowest index whose coordinates equal generator i's exactly.
std::vector<int> find_owners(const std::vector<Vec2>& generators) {
  std::vector<int> order(generators.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::tie(generators[a].x, generators[a].y, a) <
           std::tie(generators[b].x, generators[b].y, b);
  });
  std::vector<int> owner(generators.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && generators[order[k]] == generators[order[k - 1]];
    owner[order[k]] = same ? owner[order[k - 1]] : order[k];
  }
  return owner;
}

struct Segment {
  Vec2 a;
  Vec2 b;
};

// The union of `cell`'s edges labelled `label`: one segment, or several collinear pieces when
// rounding split it, merged into the span of their end points.
std::optional<Segment> labelled_span(const VoronoiCell& cell, int label) {
  std::optional<Segment> span;
  const std::size_t n = cell.polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (cell.edge_neighbor[k] != label) continue;
    const Segment edge{cell.polygon[k], cell.polygon[(k + 1) % n]};
    if (!span) {
      span = edge;
      continue;
    }
    const Vec2 dir = span->b - span->a;
    for (Vec2 v : {edge.a, edge.b}) {
      if (dot(v - span->a, dir) < 0.0) span->a = v;
      if (dot(v - span->b, dir) > 0.0) span->b = v;
    }
  }
  return span;
}

// The part of `s` that `other` (the same boundary seen from the other cell) also covers. Its
// ends are actual vertices, each on the bisector, rather than projections.
std::optional<Segment> overlap(const Segment& s, const Segment& other) {
  const Vec2 dir = s.b - s.a;
  const Segment o = dot(other.b - other.a, dir) >= 0.0 ? other : Segment{other.b, other.a};
  const Vec2 a = dot(o.a - s.a, dir) > 0.0 ? o.a : s.a;
  const Vec2 b = dot(o.b - s.b, dir) < 0.0 ? o.b : s.b;
  if (!(dot(b - a, dir) > 0.0)) return std::nullopt;
  return Segment{a, b};
}

bool has_label(const VoronoiCell& cell, int label) {
  return std::find(cell.edge_neighbor.begin(), cell.edge_neighbor.end(), label) !=
         cell.edge_neighbor.end();
}

}  // namespace

VoronoiDiagram compute_voronoi(const std::vector<Vec2>& generators,
                               const std::vector<Vec2>& workspace) {
  VoronoiDiagram diagram;
  diagram.cells.resize(generators.size());
  if (generators.empty() || workspace.size() < 3) return diagram;
  const Box box = bounding_box(workspace);
  const double tol = kMergeTolerance * distance(box.lo, box.hi);
  VoronoiCell region{counter_clockwise(workspace), std::vector<int>(workspace.size(), -1)};
  remove_duplicate_vertices(region, tol);
  if (region.polygon.empty()) return diagram;

  const std::vector<int> owner = find_owners(generators);
  std::vector<int> distinct;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] == static_cast<int>(i)) distinct.push_back(owner[i]);
  }
  const Grid grid = build_grid(generators, distinct);
  CellBuilder builder(generators, grid.ref(), region, tol);
  for (int i : distinct) diagram.cells[i] = builder.build(i);
  return diagram;
}

std::vector<SharedBoundary> shared_boundaries(const VoronoiDiagram& diagram, double min_length) {
  const auto& cells = diagram.cells;
  const int n = static_cast<int>(cells.size());
  std::vector<SharedBoundary> out;
  auto add_pair = [&](int i, int j) {
    const std::optional<Segment> from_i = labelled_span(cells[i], j);
    const std::optional<Segment> from_j = labelled_span(cells[j], i);
    std::optional<Segment> s = from_i ? from_i : from_j;
    if (from_i && from_j) s = overlap(*from_i, *from_j);
    if (s && distance(s->a, s->b) > min_length) out.push_back({i, j, s->a, s->b});
  };
  for (int i = 0; i < n; ++i) {
    const std::vector<int>& labels = cells[i].edge_neighbor;
    for (auto it = labels.begin(); it != labels.end(); ++it) {
      const int j = *it;
      if (j < 0 || j >= n || j == i || cells[j].polygon.empty()) continue;
      if (std::find(labels.begin(), it, j) != it) continue;  // second piece of the same pair
      // A pair is taken from its lower cell, or from the higher when noise cost the lower
      // cell its edge.
      if (j > i) {
        add_pair(i, j);
      } else if (!has_label(cells[j], i)) {
        add_pair(j, i);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const SharedBoundary& x, const SharedBoundary& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  return out;
}

GeneratorIndex::GeneratorIndex(const std::vector<Vec2>& generators) : generators_(generators) {
  std::vector<int> all(generators_.size());
  std::iota(all.begin(), all.end(), 0);
  Grid g = build_grid(generators_, all);
  origin_ = g.origin;
  cell_size_ = g.cell_size;
  nx_ = g.nx;
  ny_ = g.ny;
  cell_start_ = std::move(g.cell_start);
  ids_ = std::move(g.ids);
}

int GeneratorIndex::nearest(Vec2 p) const {
  if (generators_.empty()) return -1;
  const GridRef g{{origin_, cell_size_, nx_, ny_}, cell_start_, ids_};
  const int c = cell_of(g, p);
  const int cx = c % nx_;
  const int cy = c / nx_;
  int best = -1;
  double best_d2 = kInf;
  for (int r = 0;; ++r) {
    visit_ring(g, cx, cy, r, [&](int id) {
      const double d2 = squared_distance(p, generators_[id]);
      if (d2 < best_d2 || (d2 == best_d2 && id < best)) {
        best = id;
        best_d2 = d2;
      }
    });
    // Strict: an unscanned generator at exactly the bound could still win a tie on index.
    const double bound = unscanned_distance(g, p, cx, cy, r);
    if (bound == kInf || (best >= 0 && best_d2 < bound * bound)) return best;
  }
}

}  // namespace relayfleet::geometry
