# The fuzz targets (docs/reliability.md) as a library: the ordinary test binary replays the
# regression corpus through it, and with RELAYFLEET_FUZZ each target becomes a libFuzzer
# executable fuzz_<target> in this folder of the build tree.
add_library(relayfleet_fuzz_targets STATIC fuzz_targets.cpp targets_io.cpp target_plan_sim.cpp)
target_include_directories(relayfleet_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(relayfleet_fuzz_targets PRIVATE RELAYFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(relayfleet_fuzz_targets PUBLIC relayfleet_study relayfleet_io relayfleet_sim_io)

if(RELAYFLEET_FUZZ)
  set(RELAYFLEET_FUZZ_TARGETS world_yaml run_config batch_config scenario_json plan_json sim_log
      summary_json cvrplib results_journal plan_sim)
  foreach(target IN LISTS RELAYFLEET_FUZZ_TARGETS)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE RELAYFLEET_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE relayfleet_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(relayfleet_fuzzers)
  list(TRANSFORM RELAYFLEET_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_executables)
  add_dependencies(relayfleet_fuzzers ${fuzz_executables})
endif()
