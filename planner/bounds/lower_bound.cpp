#include "planner/bounds/lower_bound.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "planner/geometry/paths.hpp"

namespace relayfleet::bounds {
namespace {

// The `radial` argument about a centre c with sign +1 (packages carried away from c) or -1
// (towards c): f(x) = sign * min(|x - c|, R), D >= 2 L_f - sum_m slack_m (docs/bounds.md). `cap`
// is R; the special case is c = S, sign +1, R = max_k |S - g_k|.
double radial_about(const Scenario& s, const paths::Metric* metric, Vec2 c, double sign, double cap,
                    int largest_capacity) {
  const auto f = [&](Vec2 x) { return sign * std::min(paths::travel_distance(metric, x, c), cap); };
  double rise = 0.0;
  for (int k = 0; k < s.packages(); ++k) {
    rise += s.size_of(k) * std::max(0.0, f(s.goals[k]) - f(s.origin_of(k)));
  }
  const double highest = sign > 0 ? cap : 0.0;  // the most f reaches
  // How far the robots may end higher than they start.
  double slack = 0.0;
  for (int m = 0; m < s.fleet_size(); ++m) {
    const std::optional<Vec2> end = s.end_of(m);
    slack += (end ? f(*end) : highest) - f(s.robots[m]);
  }
  return 2.0 * (rise / largest_capacity) - slack;
}

// The best `radial` over the centres tried: the depot, and with few packages every origin and
// goal, each with both signs.
double best_radial(const Scenario& s, int largest_capacity) {
  const paths::Metric* metric = paths::metric_of(s);
  std::vector<Vec2> centres;
  if (s.has_depot) centres.push_back(s.depot);
  if (s.packages() <= kRadialCentreLimit) {
    for (int k = 0; k < s.packages(); ++k) {
      centres.push_back(s.origin_of(k));
      centres.push_back(s.goals[k]);
    }
  }
  double best = 0.0;
  for (const Vec2 c : centres) {
    double away = 0.0, towards = 0.0;  // R for each sign: the farthest goal, the farthest origin
    for (int k = 0; k < s.packages(); ++k) {
      away = std::max(away, paths::travel_distance(metric, s.goals[k], c));
      towards = std::max(towards, paths::travel_distance(metric, s.origin_of(k), c));
    }
    best = std::max({best, radial_about(s, metric, c, 1.0, away, largest_capacity),
                     radial_about(s, metric, c, -1.0, towards, largest_capacity)});
  }
  return best;
}

// The one point every package starts at, if there is one.
std::optional<Vec2> common_origin(const Scenario& s) {
  if (s.packages() == 0) return s.has_depot ? std::optional(s.depot) : std::nullopt;
  for (int k = 1; k < s.packages(); ++k) {
    if (!(s.origin_of(k) == s.origin_of(0))) return std::nullopt;
  }
  return s.origin_of(0);
}

// max_k of: the nearest start of a robot that can carry k to o_k, |o_k - g_k|, and g_k to the
// nearest end of such a robot (0 when one has no end).
double worst_package(const Scenario& s) {
  const paths::Metric* metric = paths::metric_of(s);
  double worst = 0.0;
  for (int k = 0; k < s.packages(); ++k) {
    double to_origin = std::numeric_limits<double>::infinity(), to_end = to_origin;
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (s.capacity_of(m) < s.size_of(k)) continue;
      to_origin = std::min(to_origin, paths::travel_distance(metric, s.robots[m], s.origin_of(k)));
      const std::optional<Vec2> end = s.end_of(m);
      to_end = std::min(to_end, end ? paths::travel_distance(metric, s.goals[k], *end) : 0.0);
    }
    worst = std::max(
        worst, to_origin + paths::travel_distance(metric, s.origin_of(k), s.goals[k]) + to_end);
  }
  return worst;
}

// The length of an MST of `points` and one more node that stands for every start together: an
// edge from it to a point is as long as the nearest start. Prim from that node.
double mst_with_starts(const std::vector<Vec2>& points, const std::vector<Vec2>& starts,
                       const paths::Metric* metric) {
  const std::size_t n = points.size();
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    for (const Vec2 p : starts)
      best[i] = std::min(best[i], paths::travel_distance(metric, p, points[i]));
  }
  std::vector<char> in_tree(n, 0);
  double total = 0.0;
  for (std::size_t added = 0; added < n; ++added) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!in_tree[i] && (next == n || best[i] < best[next])) next = i;
    }
    in_tree[next] = 1;
    total += best[next];
    for (std::size_t i = 0; i < n; ++i) {
      if (!in_tree[i]) {
        best[i] = std::min(best[i], paths::travel_distance(metric, points[next], points[i]));
      }
    }
  }
  return total;
}

// `stops`: with fixed transfer points every stop of every robot is at a start, an origin, a goal,
// an end or a transfer point, so the robots' segments form a connected graph once the starts are
// one node; it holds every origin, goal and end and some of the transfer points, so it is no
// shorter than the least MST over the subsets of transfer points it could use.
double stops_tree(const Scenario& s) {
  const int points = static_cast<int>(s.transfer_points.size());
  if (points == 0 || points > kStopsTransferPointLimit) return 0.0;
  std::vector<Vec2> required;
  for (int k = 0; k < s.packages(); ++k) {
    required.push_back(s.origin_of(k));
    required.push_back(s.goals[k]);
  }
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (const std::optional<Vec2> end = s.end_of(m)) required.push_back(*end);
  }
  double least = std::numeric_limits<double>::infinity();
  for (unsigned subset = 0; subset < (1u << points); ++subset) {
    std::vector<Vec2> nodes = required;
    for (int t = 0; t < points; ++t) {
      if (subset >> t & 1) nodes.push_back(s.transfer_points[t]);
    }
    least = std::min(least, mst_with_starts(nodes, s.robots, paths::metric_of(s)));
  }
  return least;
}

}  // namespace

double euclidean_mst_length(const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  if (n < 2) return 0.0;
  // Prim on the complete graph: best[i] is the shortest edge from the tree to point i.
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<char> in_tree(n, 0);
  std::size_t current = 0;
  in_tree[0] = 1;
  double total = 0.0;
  for (std::size_t added = 1; added < n; ++added) {
    std::size_t next = n;
    double next_d = std::numeric_limits<double>::infinity();
    const Vec2 c = points[current];
    for (std::size_t i = 0; i < n; ++i) {
      if (in_tree[i]) continue;
      const double d = distance(c, points[i]);
      if (d < best[i]) best[i] = d;
      if (best[i] < next_d) {
        next_d = best[i];
        next = i;
      }
    }
    in_tree[next] = 1;
    total += next_d;
    current = next;
  }
  return total;
}

LowerBounds compute_lower_bounds(const Scenario& s) {
  const paths::Metric* metric = paths::metric_of(s);
  LowerBounds b;
  b.general = !find_features(s).empty();
  // steiner: with one common origin, the Steiner tree of it and the goals; otherwise of every
  // origin, goal, start and end, less the MST of the starts that joins the robots' paths.
  const std::optional<Vec2> origin = common_origin(s);
  std::vector<Vec2> terminals;
  if (origin) terminals.push_back(*origin);
  if (!origin) {
    for (int k = 0; k < s.packages(); ++k) terminals.push_back(s.origin_of(k));
  }
  terminals.insert(terminals.end(), s.goals.begin(), s.goals.end());
  double joining = 0.0;
  if (!origin) {
    terminals.insert(terminals.end(), s.robots.begin(), s.robots.end());
    for (int m = 0; m < s.fleet_size(); ++m) {
      if (const std::optional<Vec2> end = s.end_of(m)) terminals.push_back(*end);
    }
    joining = euclidean_mst_length(s.robots);
  }
  b.emst = euclidean_mst_length(terminals);
  b.steiner = b.emst / kSteinerRatioDivisor - joining;

  const int largest_capacity = s.capacities.empty()
                                   ? s.capacity
                                   : *std::max_element(s.capacities.begin(), s.capacities.end());
  double carried = 0.0;  // sum_k s_k |o_k - g_k|
  for (int k = 0; k < s.packages(); ++k) {
    carried += s.size_of(k) * paths::travel_distance(metric, s.origin_of(k), s.goals[k]);
  }
  b.capacity = carried / largest_capacity;
  if (!b.general) {
    // The special case: the centre S alone (the value the tests pin).
    double farthest = 0.0;
    for (const Vec2& g : s.goals)
      farthest = std::max(farthest, paths::travel_distance(metric, s.depot, g));
    b.radial = radial_about(s, metric, s.depot, 1.0, farthest, largest_capacity);
    b.lower_bound = std::max({b.steiner, b.capacity, b.radial, 0.0});
    return b;
  }
  b.radial = best_radial(s, largest_capacity);
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (const std::optional<Vec2> end = s.end_of(m))
      b.drives += paths::travel_distance(metric, s.robots[m], *end);
  }
  b.package = worst_package(s);
  b.stops = stops_tree(s);
  b.lower_bound = std::max({b.steiner, b.capacity, b.radial, b.drives, b.package, b.stops, 0.0});
  return b;
}

}  // namespace relayfleet::bounds
