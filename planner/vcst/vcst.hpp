#pragma once
// VCST-RCP and its ablations (docs/design.md §3): partition, relays, trunk, Stage 2.

#include <cstdint>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/voronoi.hpp"
#include "planner/vcst/gmm.hpp"
#include "planner/vcst/relay_graph.hpp"

namespace relayfleet::vcst {

enum class Variant {
  kGeo,       // vcst-geo: Voronoi of the robots' starts, geometric relays
  kRcp,       // vcst-rcp: Voronoi of the robots' starts, demand-aware (GMM) relays
  kGmmLloyd,  // gmm-lloyd: GMM-weighted Lloyd generators, geometric relays
};

struct VcstParams {
  double lambda_svc = 1.0;    // weight of relay service time in the trunk cost (docs/design.md §3.4)
  int gmm_k = 0;              // GMM components; 0 = chosen by BIC over 1..gmm_k_max
  int gmm_k_max = 8;          // upper end of the BIC search
  int gmm_points = 0;         // 0 = fit the GMM to every goal, else to at most this many (seeded subset)
  std::uint64_t seed = 1;     // EM initialisation and Lloyd's Monte Carlo samples
  int lloyd_iters = 20;       // Lloyd iterations (gmm-lloyd)
  int lloyd_samples = 10000;  // Monte Carlo points of the GMM for the centroids (gmm-lloyd)
  bool improve_tours = false; // tour=2opt: 2-opt and Or-opt on every batch tour
};

/// The geometric relay of a shared boundary: argmin over the segment of
/// max(|q - p_i|, |q - p_j|) (docs/design.md §3.2).
Vec2 geometric_relay_point(const geometry::SharedBoundary& boundary,
                           const std::vector<Vec2>& generators);

/// Everything Stage 1 builds, kept for tests and drawing.
struct Structure {
  Gmm gmm;                                          // empty for vcst-geo or no goals
  std::vector<Vec2> generators;                     // m, one per cell
  std::vector<int> cell_robot;                      // robot serving cell c
  geometry::VoronoiDiagram diagram;
  std::vector<geometry::SharedBoundary> boundaries; // relay r lies on boundaries[r]
  std::vector<Vec2> relays;                         // m
  RelayGraph graph;
  Trunk trunk;
};

/// Stage 1 (docs/design.md §3.1–3.6): partition, relay candidates, graph, Steiner trunk with flows.
Structure build_structure(const Scenario& scenario, Variant variant, const VcstParams& params);

/// Stage 2 on a built structure: timelines and predictions (docs/design.md §3.7–3.8).
Plan plan_from_structure(const Scenario& scenario, Structure structure, const VcstParams& params);

/// Plans the scenario with the given variant. Precondition: find_scenario_problems is empty.
Plan plan_vcst(const Scenario& scenario, Variant variant, const VcstParams& params);

}  // namespace relayfleet::vcst
