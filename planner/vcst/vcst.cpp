#include "planner/vcst/vcst.hpp"

#include <algorithm>
#include <random>

#include "planner/assign/lap.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/geometry/voronoi.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/vcst/gmm.hpp"
#include "planner/vcst/relay_graph.hpp"
#include "planner/vcst/stage2.hpp"

namespace relayfleet::vcst {
namespace {

// Cell c is served by the robot matched to generator c at least total distance (docs/design.md §3.3).
std::vector<int> match_robots(const std::vector<Vec2>& robots, const std::vector<Vec2>& gens) {
  assign::CostMatrix cm{static_cast<int>(gens.size()), static_cast<int>(robots.size()), {}};
  for (const Vec2& g : gens) {
    for (const Vec2& r : robots) cm.cost.push_back(distance(g, r));
  }
  return assign::solve_assignment(cm);
}

RelayGraph build_graph(const Scenario& s, const std::vector<Vec2>& generators,
                       const std::vector<geometry::SharedBoundary>& boundaries,
                       const std::vector<Vec2>& relay_points, const VcstParams& p) {
  RelayGraph g;
  g.terminals = s.packages() + 1;
  g.num_cells = static_cast<int>(generators.size());
  g.speed = s.speed;
  g.relay_penalty = p.lambda_svc * s.service_time / 2.0;
  const geometry::GeneratorIndex index(generators);
  g.position.push_back(s.depot);
  g.cells.push_back({index.nearest(s.depot), -1});
  for (const Vec2& goal : s.goals) {
    g.position.push_back(goal);
    g.cells.push_back({index.nearest(goal), -1});
  }
  for (std::size_t r = 0; r < boundaries.size(); ++r) {
    g.position.push_back(relay_points[r]);
    g.cells.push_back({boundaries[r].i, boundaries[r].j});
  }
  return g;
}

}  // namespace

Vec2 geometric_relay_point(const geometry::SharedBoundary& b, const std::vector<Vec2>& generators) {
  // argmin over the segment of max(|q - p_i|, |q - p_j|): on the bisector both distances are
  // equal and grow away from the midpoint of p_i p_j, whose projection (clamped) is the answer.
  const Vec2 mid = 0.5 * (generators[b.i] + generators[b.j]);
  return closest_on_segment(mid, b.a, b.b);
}

Structure build_structure(const Scenario& s, Variant variant, const VcstParams& p) {
  const auto workspace = geometry::counter_clockwise(s.workspace);
  const auto box = geometry::bounding_box(workspace);
  const double scale = std::max({1.0, box.hi.x - box.lo.x, box.hi.y - box.lo.y});
  Structure st;
  const bool needs_gmm = variant != Variant::kGeo && !s.goals.empty();
  if (needs_gmm) st.gmm = fit_gmm(s.goals, {.k = p.gmm_k, .k_max = p.gmm_k_max, .max_points = p.gmm_points, .seed = p.seed});
  st.generators = s.robots;
  st.cell_robot.resize(s.robots.size());
  for (std::size_t m = 0; m < st.cell_robot.size(); ++m) st.cell_robot[m] = static_cast<int>(m);
  if (variant == Variant::kGmmLloyd && needs_gmm) {
    std::mt19937_64 rng(p.seed);
    st.generators = lloyd_generators(s.robots, st.gmm, workspace,
                                     {.iterations = p.lloyd_iters, .samples = p.lloyd_samples}, rng);
    st.cell_robot = match_robots(s.robots, st.generators);
  }
  st.diagram = geometry::compute_voronoi(st.generators, workspace);
  st.boundaries = geometry::shared_boundaries(st.diagram, 1e-9 * scale);
  for (const auto& b : st.boundaries) {
    if (variant == Variant::kRcp && needs_gmm) {
      st.relays.push_back(demand_relay_point(b.a, b.b, st.gmm));
    } else {
      st.relays.push_back(geometric_relay_point(b, st.generators));
    }
  }
  st.graph = build_graph(s, st.generators, st.boundaries, st.relays, p);
  st.trunk = steiner_trunk(st.graph);
  return st;
}

Plan plan_vcst(const Scenario& s, Variant variant, const VcstParams& p) {
  return plan_from_structure(s, build_structure(s, variant, p), p);
}

Plan plan_from_structure(const Scenario& s, Structure st, const VcstParams& p) {
  Plan plan;
  plan.timelines =
      build_timelines(s, st.graph, st.trunk, st.cell_robot, {.improve_tours = p.improve_tours});
  plan.relays = std::move(st.relays);
  plan.trunk = std::move(st.trunk.edges);
  plan.generators = std::move(st.generators);
  plan.cell_robot = std::move(st.cell_robot);
  plan.predicted = schedule::predict(s, plan.timelines);
  plan.status = PlanStatus::kOk;
  // VCST plans as if there were no limits, then says whether the plan breaks one.
  limits::report_breaches(s, &plan);
  return plan;
}

}  // namespace relayfleet::vcst
