# relayfleet_sim: Box2D world, timeline executor, relay depots, odometry, event log and the
# plan-vs-sim check (docs/design.md §2, §5). Box2D is seen by physics.cpp only, hence PRIVATE.
add_library(relayfleet_sim STATIC
  physics.cpp
  walls.cpp
  custody.cpp
  recorder.cpp
  motion.cpp
  executor.cpp
  services.cpp
  limit_watch.cpp
  stand_off.cpp
  simulate.cpp
  event_run.cpp
  neighbours.cpp
  run_parts.cpp
  check.cpp
)
target_link_libraries(relayfleet_sim PUBLIC relayfleet_planner PRIVATE box2d::box2d)

# relayfleet_sim_io: logs as JSON Lines, summaries as JSON, the simulator's settings read from
# config files, and the hashes that tie a log to its scenario and plan. Only here does sim/ see
# the JSON library.
add_library(relayfleet_sim_io STATIC io/log_jsonl.cpp io/config_io.cpp)
target_link_libraries(relayfleet_sim_io PUBLIC relayfleet_sim relayfleet_io
                      PRIVATE nlohmann_json::nlohmann_json)
