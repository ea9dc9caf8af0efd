# One test binary for the whole suite (each Catch2 binary costs a link); tests mirror the
# source tree. Tags: [slow] for long property sweeps, [gl] for OpenGL, [e2e] for the CLI.
add_executable(relayfleet_tests
  planner/io/test_doc.cpp
  planner/io/test_world_yaml.cpp
  planner/io/test_scenario_plan_json.cpp
  planner/io/test_run_config.cpp
  planner/world/test_sampler.cpp
  planner/assign/test_lap.cpp
  planner/bounds/test_lower_bound.cpp
  planner/baselines/test_hungarian.cpp
  planner/baselines/test_cvrp_method.cpp
  planner/check/test_validator.cpp
  planner/core/test_scenario.cpp
  planner/geometry/test_voronoi.cpp
  planner/vcst/test_gmm.cpp
  planner/vcst/test_gmm_em.cpp
  planner/vcst/test_steiner.cpp
  planner/vcst/test_tour.cpp
  planner/vcst/test_vcst.cpp
  planner/cvrp/test_cvrp.cpp
  render/test_render_gl.cpp
  render/test_scene.cpp
  sim/test_check.cpp
  sim/test_log_io.cpp
  sim/test_simulate.cpp
  tools/test_batch.cpp
  tools/test_cli.cpp
  support/scenarios.cpp
)
target_link_libraries(relayfleet_tests PRIVATE relayfleet_cli relayfleet_io relayfleet_sim_io relayfleet_render Catch2::Catch2WithMain)
target_include_directories(relayfleet_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(relayfleet_tests PRIVATE
  RELAYFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELAYFLEET_BINARY="$<TARGET_FILE:relayfleet>")
add_dependencies(relayfleet_tests relayfleet)
catch_discover_tests(relayfleet_tests)
