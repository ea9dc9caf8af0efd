# relayfleet_planner: scenario and plan types, geometry, sampling, methods, bounds, validator.
# No YAML, JSON, Box2D or GL here (docs/design.md §2).
add_library(relayfleet_planner STATIC
  core/error.cpp
  core/param_value.cpp
  core/plan.cpp
  core/provenance.cpp
  core/features.cpp
  core/scenario.cpp
  core/search_clock.cpp
  core/suggest.cpp
  limits/zones.cpp
  limits/reach.cpp
  limits/breaches.cpp
  limits/trim.cpp
  limits/certificate.cpp
  geometry/clip.cpp
  geometry/polygon.cpp
  geometry/segment_search.cpp
  geometry/grid_rectangles.cpp
  world/sampler.cpp
  world/world_key.cpp
  world/free_points.cpp
  world/shelf_faces.cpp
  assign/lap.cpp
  schedule/timeline_builder.cpp
  schedule/retime.cpp
  baselines/unserved.cpp
  baselines/hungarian.cpp
  bounds/lower_bound.cpp
  check/validator.cpp
  methods/params.cpp
  methods/registry.cpp
  geometry/voronoi.cpp
  vcst/gmm.cpp
  vcst/gmm_em.cpp
  vcst/lloyd.cpp
  vcst/relay_graph.cpp
  vcst/steiner_trunk.cpp
  vcst/tour.cpp
  vcst/stage2.cpp
  vcst/vcst.cpp
  cvrp/construction.cpp
  cvrp/genetic.cpp
  cvrp/individual.cpp
  cvrp/instance.cpp
  cvrp/large_start.cpp
  cvrp/local_moves.cpp
  cvrp/local_search.cpp
  cvrp/moves.cpp
  cvrp/population.cpp
  cvrp/problem.cpp
  cvrp/route_set.cpp
  cvrp/ruin_recreate.cpp
  cvrp/solver.cpp
  cvrp/swap_star.cpp
  baselines/cvrp_method.cpp
  baselines/cvrp_limits.cpp
  baselines/cvrp_general.cpp
  baselines/trip_repair.cpp
  relay/handoff_span.cpp
  relay/zone_tree.cpp
  relay/virtual_zones.cpp
  relay/rescue.cpp
  relay/repack.cpp
  relay/relay.cpp
  relay/legs.cpp
  relay/leg_search.cpp
  pdp/problem.cpp
  pdp/route.cpp
  pdp/solution.cpp
  pdp/two_opt.cpp
  pdp/tail_swap.cpp
  pdp/ruin.cpp
  pdp/search.cpp
  pdp/pdp.cpp
)
target_include_directories(relayfleet_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(relayfleet_planner PRIVATE Eigen3::Eigen)

# relayfleet_io: the edge where files become plain structs and back. Only here are
# yaml-cpp and nlohmann-json seen.
add_library(relayfleet_io STATIC
  io/doc.cpp
  io/json_doc.cpp
  io/yaml_doc.cpp
  io/fields.cpp
  io/text_file.cpp
  io/jsonl.cpp
  io/csv.cpp
  io/json_write.cpp
  io/bounds_json.cpp
  io/world_yaml.cpp
  io/world_points.cpp
  io/world_general.cpp
  io/world_obstacles.cpp
  io/grid_map.cpp
  io/limits_doc.cpp
  io/scenario_json.cpp
  io/plan_json.cpp
  io/hashes.cpp
  io/method_params.cpp
  io/text_lines.cpp
  io/cvrplib.cpp
  io/pdpt.cpp
)
target_link_libraries(relayfleet_io PUBLIC relayfleet_planner PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
