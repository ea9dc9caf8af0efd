#pragma once
// Stage two of rendering (docs/design.md §6): draws a Scene (scene.hpp) off-screen with OpenGL 3.3 core
// on OSMesa, orthographic and top-down, then writes its text with OpenCV's Hershey fonts.
//
// Geometry is tessellated on the CPU into one triangle list per frame: lines of any width
// become quads with mitred joins (core profile has no wide lines), discs become fans, convex
// polygons fans. Text is drawn after the read-back with cv::putText (anti-aliased), the
// simplest robust option: no font files, no glyph atlas.

#include <memory>

#include "render/scene.hpp"
#include "render/video.hpp"

namespace relayfleet::render {

/// Pixel position (x right, y down, in pixels from the top-left corner) of a world point in a
/// width x height frame of `scene`: the map fitted into scene.map_area, aspect preserved.
Vec2 world_to_pixel(const Scene& scene, int height, Vec2 world);

class SceneRenderer {
 public:
  /// A width x height renderer; msaa_samples > 1 anti-aliases with a multisample framebuffer
  /// (4 is a good default), 0 or 1 turns anti-aliasing off. Throws RenderError.
  SceneRenderer(int width, int height, int msaa_samples);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws `scene` into `frame` (resized to width x height RGB). Layers in order, text last.
  void draw(const Scene& scene, Image* frame);

  int width() const;
  int height() const;
  int samples() const;  // effective MSAA samples, 0 = none

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace relayfleet::render
