# The relayfleet command line: one executable with subcommands (docs/design.md §8).
add_library(relayfleet_cli STATIC
  relayfleet/scenario_arg.cpp
  relayfleet/output.cpp
  relayfleet/cmd_sample.cpp
  relayfleet/cmd_plan.cpp
  relayfleet/cmd_bound.cpp
  relayfleet/cmd_validate.cpp
  relayfleet/cmd_run.cpp
  relayfleet/cmd_bench.cpp
  relayfleet/bench_sim.cpp
  relayfleet/bench_render.cpp
  relayfleet/bench_cvrp.cpp
  relayfleet/cmd_sim.cpp
  relayfleet/cmd_render.cpp
  relayfleet/cmd_batch.cpp
  relayfleet/cmd_report.cpp
  relayfleet/batch_config.cpp
  relayfleet/batch_runner.cpp
  relayfleet/results.cpp
  relayfleet/pipeline.cpp
  relayfleet/replay_files.cpp
  relayfleet/sections.cpp
  relayfleet/cmd_cvrplib.cpp
)
target_link_libraries(relayfleet_cli PUBLIC relayfleet_io relayfleet_sim_io relayfleet_render CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
# `relayfleet report` runs the statistics script from the source tree (or RELAYFLEET_REPORT_SCRIPT).
target_compile_definitions(relayfleet_cli PRIVATE RELAYFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(relayfleet relayfleet/main.cpp)
target_link_libraries(relayfleet PRIVATE relayfleet_cli)
# The documented place: build/relayfleet.
set_target_properties(relayfleet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
