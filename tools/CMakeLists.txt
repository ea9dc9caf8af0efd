# relayfleet_study: the study engine (docs/design.md §7, §8): run and batch files, the pipeline
# plan -> validate -> simulate -> check -> render, the main job, the batch runner with shards and
# resume, the results journal and table. A library, so that the command line stays thin.
add_library(relayfleet_study STATIC
  study/config.cpp
  study/scenario_source.cpp
  study/pipeline.cpp
  study/run_files.cpp
  study/run_job.cpp
  study/results.cpp
  study/batch.cpp
  study/text.cpp
)
target_link_libraries(relayfleet_study PUBLIC relayfleet_io relayfleet_sim_io relayfleet_render_io
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# The relayfleet command line: one executable with subcommands (docs/design.md §8), each a thin
# named function over the libraries.
configure_file(relayfleet/version.hpp.in ${PROJECT_BINARY_DIR}/generated/tools/relayfleet/version.hpp @ONLY)
add_library(relayfleet_cli STATIC
  relayfleet/resources.cpp
  relayfleet/options.cpp
  relayfleet/scenario_arg.cpp
  relayfleet/plan_progress.cpp
  relayfleet/cmd_sample.cpp
  relayfleet/cmd_plan.cpp
  relayfleet/cmd_bound.cpp
  relayfleet/cmd_validate.cpp
  relayfleet/cmd_run.cpp
  relayfleet/cmd_bench.cpp
  relayfleet/record.cpp
  relayfleet/bench_sim.cpp
  relayfleet/bench_render.cpp
  relayfleet/bench_cvrp.cpp
  relayfleet/bench_pdp.cpp
  relayfleet/cmd_sim.cpp
  relayfleet/cmd_render.cpp
  relayfleet/cmd_batch.cpp
  relayfleet/cmd_report.cpp
  relayfleet/cmd_cvrplib.cpp
  relayfleet/cmd_pdpt.cpp
  relayfleet/bench_paths.cpp
  relayfleet/bench_pdpt.cpp
)
target_include_directories(relayfleet_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
# A record of figures names the build type and the source tree's commit (tools/relayfleet/record.hpp).
set_source_files_properties(relayfleet/record.cpp PROPERTIES COMPILE_DEFINITIONS
  "RELAYFLEET_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";RELAYFLEET_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(relayfleet_cli PUBLIC relayfleet_study CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(relayfleet relayfleet/main.cpp)
target_include_directories(relayfleet PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(relayfleet PRIVATE relayfleet_cli)
# The documented place: build/relayfleet.
set_target_properties(relayfleet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The files the executable ships with, laid out as they are installed, so build/relayfleet and an
# installed bin/relayfleet find them the same way (tools/relayfleet/resources.hpp).
set(RELAYFLEET_SHARE_BUILD ${PROJECT_BINARY_DIR}/share/relayfleet)
add_custom_target(relayfleet_share ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RELAYFLEET_SHARE_BUILD}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tools/report ${RELAYFLEET_SHARE_BUILD}/report
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/worlds ${RELAYFLEET_SHARE_BUILD}/worlds
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/configs ${RELAYFLEET_SHARE_BUILD}/configs
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tests/data/cvrplib ${RELAYFLEET_SHARE_BUILD}/cvrplib
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tests/data/pdpt ${RELAYFLEET_SHARE_BUILD}/pdpt
  COMMENT "Copying the report script, worlds, configs, CVRPLIB and PDPT instances into share/relayfleet"
  VERBATIM)
add_dependencies(relayfleet relayfleet_share)

include(GNUInstallDirs)
install(TARGETS relayfleet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relayfleet/report
        FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relayfleet/worlds)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relayfleet/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/cvrplib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relayfleet/cvrplib)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/pdpt/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relayfleet/pdpt)

# The Python module `relayfleet` (tools/python/, docs/python.md).
if(RELAYFLEET_WITH_PYTHON)
  add_subdirectory(python)
endif()
