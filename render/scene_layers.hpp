#pragma once
// Internal to render/: a scene is built in layers, in order (docs/renderer.md, "Layers"):
//   1. map      — workspace, obstacles, cells, zones, trunk, transfer points: the same in every
//                 frame, built once per replay (build_map_layer, kept in SceneCache::map);
//   2. agents   — goals, packages at their origins, starts and ends, relays and what waits
//                 there, the depot, robots, trails (replay) or whole paths (still);
//   3. overlays — marks over the agents: late and never-delivered goals, handoff rings and
//                 links, range rings, the scale bar, and the map's labels;
//   4. HUD      — the panel beside the map and the title above it.
// Each layer function adds its shapes through a SceneBuilder (how things look); which layer a
// shape's draw order puts it in is its Layer value (scene.hpp).

#include <memory>

#include "render/scene.hpp"
#include "render/scene_parts.hpp"

namespace relayfleet::render {

/// What the per-frame layers read.
struct FrameInputs {
  const Scenario& scenario;
  const Plan& plan;
  const sim::SimLog& log;
  const SceneCache& cache;
  const FrameState& state;
  const SceneOptions& options;
  const HudInfo& hud;
  double t = 0.0;                       // s, the frame's sim time
  bool summary = false;                 // the still: whole paths instead of trails
  const PackageChain* chain = nullptr;  // the still's highlighted chain, or none
};

/// Whether the map draws the Voronoi cells (zones replace them).
bool draws_cells(const SceneCache& cache, const SceneOptions& options);

/// The map layer for `options`' layout.
std::shared_ptr<const MapLayer> build_map_layer(const Scenario& scenario, const Plan& plan,
                                                const SceneCache& cache,
                                                const SceneOptions& options);

void add_agent_layer(const FrameInputs& in, SceneBuilder* b);
void add_overlay_layer(const FrameInputs& in, SceneBuilder* b);
void add_hud_layer(const FrameInputs& in, SceneBuilder* b);

/// The four layers in order: cache.map when it fits the layout, else a map of its own.
Scene compose_scene(const FrameInputs& in);

}  // namespace relayfleet::render
