# relayfleet_render: GL-free scene building, OSMesa off-screen drawing, PNG and MP4 output
# (docs/design.md §6). Reads Plans and SimLogs only, never a live Box2D world.
add_library(relayfleet_render STATIC
  scene.cpp
  frame_state.cpp
  scene_layers.cpp
  scene_parts.cpp
  scene_limits.cpp
  scene_handoffs.cpp
  scene_labels.cpp
  scene_general.cpp
  labels.cpp
  text_metrics.cpp
  handoffs.cpp
  hud_compact.cpp
  osmesa_context.cpp
  tessellate.cpp
  triangulate.cpp
  text_painter.cpp
  draw.cpp
  subprocess.cpp
  video.cpp
  replay.cpp
)
target_include_directories(relayfleet_render PUBLIC ${PROJECT_SOURCE_DIR})
# Public headers use the planner's and the simulator's types (Scenario, Plan, SimLog).
target_link_libraries(relayfleet_render PUBLIC relayfleet_planner relayfleet_sim)
# OSMesa only: linking libGL / OpenGL::GL as well makes GL_VERSION null and every frame black
# (docs/design.md §6). libOSMesa exports every gl* entry point, so no loader is needed.
target_link_libraries(relayfleet_render PRIVATE PkgConfig::OSMESA ${OpenCV_LIBS} PNG::PNG)
target_include_directories(relayfleet_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(relayfleet_render PRIVATE GL_GLEXT_PROTOTYPES)

# relayfleet_render_io: the `render:` settings of run and batch files.
add_library(relayfleet_render_io STATIC io/options_io.cpp)
target_link_libraries(relayfleet_render_io PUBLIC relayfleet_render relayfleet_io)
