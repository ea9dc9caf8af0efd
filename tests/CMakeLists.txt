# One test binary for the whole suite (each Catch2 binary costs a link); tests mirror the
# source tree. Tags: [slow] for every test case that takes seconds to minutes (property sweeps,
# end-to-end runs, videos, batch kill/resume and shards), [gl] for OpenGL, [e2e] for the CLI.
add_executable(relayfleet_tests
  planner/io/test_doc.cpp
  planner/io/test_input_limits.cpp
  planner/io/test_world_yaml.cpp
  planner/io/test_world_general.cpp
  planner/io/test_scenario_json_v3.cpp
  planner/io/test_scenario_plan_json.cpp
  planner/io/test_hashes.cpp
  planner/io/test_method_params.cpp
  planner/io/test_csv_jsonl.cpp
  planner/io/test_pdpt.cpp
  planner/io/test_grid_map.cpp
  planner/io/test_world_obstacles.cpp
  planner/io/test_scenario_json_v4.cpp
  planner/world/test_sampler.cpp
  planner/world/test_walled_worlds.cpp
  planner/limits/test_limit_worlds.cpp
  planner/limits/test_trim.cpp
  planner/limits/test_reach.cpp
  planner/limits/test_zones.cpp
  planner/assign/test_lap.cpp
  planner/bounds/test_lower_bound.cpp
  planner/bounds/test_general_bound.cpp
  planner/baselines/test_hungarian.cpp
  planner/baselines/test_cvrp_method.cpp
  planner/baselines/test_unserved.cpp
  planner/baselines/test_general_baselines.cpp
  planner/check/test_validator.cpp
  planner/methods/test_budget.cpp
  planner/methods/test_unsupported.cpp
  planner/methods/test_coincident_goals.cpp
  planner/core/test_general_form.cpp
  planner/core/test_scenario.cpp
  planner/geometry/test_clip.cpp
  planner/geometry/test_paths.cpp
  planner/geometry/test_paths_worlds.cpp
  planner/geometry/test_vec2.cpp
  planner/geometry/test_voronoi.cpp
  planner/geometry/test_grid_rectangles.cpp
  planner/vcst/test_gmm.cpp
  planner/vcst/test_gmm_em.cpp
  planner/vcst/test_steiner.cpp
  planner/vcst/test_tour.cpp
  planner/vcst/test_vcst.cpp
  planner/schedule/test_retime.cpp
  planner/relay/test_handoff_span.cpp
  planner/relay/test_relay.cpp
  planner/relay/test_legs.cpp
  planner/relay/test_chains.cpp
  planner/pdp/test_pdp.cpp
  planner/cvrp/test_cvrp.cpp
  planner/cvrp/test_ruin_recreate.cpp
  render/test_render_gl.cpp
  render/test_scene.cpp
  render/test_scene_limits.cpp
  render/test_scene_general.cpp
  render/test_obstacles_render.cpp
  render/test_handoffs.cpp
  render/test_labels.cpp
  render/test_draw_pipeline.cpp
  render/test_video_pipeline.cpp
  render/io/test_options_io.cpp
  sim/test_check.cpp
  sim/test_limit_watch.cpp
  sim/test_log_io.cpp
  sim/test_simulate.cpp
  sim/test_stepping.cpp
  sim/test_neighbours.cpp
  sim/test_stand_off.cpp
  sim/test_solid_zones.cpp
  sim/test_tampering.cpp
  sim/test_general_form.cpp
  sim/test_obstacles_sim.cpp
  sim/test_obstacle_pipeline.cpp
  sim/io/test_config_io.cpp
  tools/test_batch.cpp
  tools/test_batch_general.cpp
  tools/test_batch_faults.cpp
  tools/test_sim_cli.cpp
  tools/test_study_config.cpp
  tools/test_cli.cpp
  tools/test_bad_inputs.cpp
  tools/bad_input_cases.cpp
  tools/test_report.cpp
  tools/test_report_rules.cpp
  tools/report_support.cpp
  tools/test_determinism.cpp
  tools/test_doc_commands.cpp
  tools/test_tutorial.cpp
  tools/test_record.cpp
  support/limit_cases.cpp
  support/process.cpp
  support/cvrp_problems.cpp
  support/doc_commands.cpp
  support/general_checks.cpp
  support/scenarios.cpp
  support/steiner_reference.cpp
  support/tampering.cpp
  support/tampering_general.cpp
  support/general_case.cpp
  support/pdpt_data.cpp
  support/path_oracle.cpp
  support/pdp_oracle.cpp
  support/test_pdp_oracle.cpp
  fuzz/test_regression.cpp
)
add_subdirectory(fuzz)
target_link_libraries(relayfleet_tests PRIVATE relayfleet_cli relayfleet_study relayfleet_io relayfleet_sim_io relayfleet_render relayfleet_fuzz_targets Catch2::Catch2WithMain)
target_include_directories(relayfleet_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(relayfleet_tests PRIVATE
  RELAYFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELAYFLEET_BINARY="$<TARGET_FILE:relayfleet>")
add_dependencies(relayfleet_tests relayfleet)
# Catch2 v2 does not turn tags into ctest labels, so the binary is discovered twice: the [slow]
# test cases get the label `slow` (`ctest -LE slow` runs the fast suite, `ctest -L slow` the
# rest). Each call writes its own test file, named by a hash of its TEST_SPEC.
catch_discover_tests(relayfleet_tests TEST_SPEC "~[slow]" TEST_LIST relayfleet_fast_tests
                     EXTRA_ARGS --warn NoTests)
catch_discover_tests(relayfleet_tests TEST_SPEC "[slow]" TEST_LIST relayfleet_slow_tests
                     EXTRA_ARGS --warn NoTests
                     PROPERTIES LABELS slow)

# The installed copy on its own (docs/design.md §8): install, then run, batch and report.
add_test(NAME "install: an installed copy runs, batches and reports on its own"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties("install: an installed copy runs, batches and reports on its own"
                     PROPERTIES LABELS slow TIMEOUT 900)

# The Python module's tests (tests/python/, docs/python.md), one ctest test per file, run by
# pytest with the build tree's package first on the path. Nothing is written into the source
# tree (no bytecode, no pytest cache).
if(RELAYFLEET_WITH_PYTHON)
  foreach(area scenarios plans runs parity errors studies gil docs install)
    add_test(NAME "python: ${area}"
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${area}.py)
    set_tests_properties("python: ${area}" PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;RELAYFLEET_CLI=$<TARGET_FILE:relayfleet>;RELAYFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR};RELAYFLEET_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()
