#pragma once
// Stage two of rendering (docs/design.md §6): draws a Scene (scene.hpp) off-screen with OpenGL 3.3
// core on OSMesa, orthographic and top-down, then writes its text with OpenCV's Hershey fonts.
//
// The map layer (Scene::map: workspace, obstacles, cells, zones, trunk) is tessellated once per
// map and layout into one batch of triangles and drawn, in one call, into a background buffer
// that every frame starts from; it is drawn again only when the map or the scene's other static
// shapes change. The rest is tessellated on the CPU into one triangle list per frame
// (tessellate.hpp): lines of any width become quads with mitred joins (core profile has no wide
// lines), discs become squares the fragment shader rounds, convex polygons fans. Anti-aliasing is
// the shader's analytic coverage by default, or multisampling (docs/renderer.md). Text is drawn
// after the read-back (text_painter.hpp): no font files, no glyph atlas.
//
// For videos, draw_next() overlaps the frames: while llvmpipe's threads rasterise one frame,
// the previous one is read back and gets its text, and the caller builds the next scene.

#include <memory>

#include "render/osmesa_context.hpp"
#include "render/scene.hpp"
#include "render/video.hpp"

namespace relayfleet::render {

/// Pixel position (x right, y down, in pixels from the top-left corner) of a world point in a
/// width x height frame of `scene`: the map fitted into scene.map_area, aspect preserved.
Vec2 world_to_pixel(const Scene& scene, int height, Vec2 world);

/// What a renderer has done so far, for tests and benchmarks.
struct DrawStats {
  int frames = 0;             // frames handed to the rasteriser
  int map_tessellations = 0;  // map layers turned into triangles (once per map and layout)
  int background_draws = 0;   // times the static layers were drawn into the background buffer
};

class SceneRenderer {
 public:
  /// A width x height renderer. msaa_samples > 1 anti-aliases with a multisample framebuffer
  /// and exact outlines; 0 or 1 with the fragment shader's analytic coverage (the default,
  /// several times cheaper on llvmpipe). Throws RenderError.
  SceneRenderer(int width, int height, int msaa_samples, Readback readback = Readback::kPixels);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws `scene` into `frame` (resized to width x height RGB). Layers in order, text last.
  /// Precondition: no frame of draw_next is pending (throws std::logic_error otherwise).
  void draw(const Scene& scene, Image* frame);

  /// Queues `scene` and, when an earlier one is pending, completes that one into `previous`
  /// and returns true: its pixels are read back and its text drawn while `scene` is being
  /// rasterised. The pixels equal draw()'s. Call finish() after the last scene.
  bool draw_next(const Scene& scene, Image* previous);
  /// Completes the pending frame into `frame`; false when none is pending.
  bool finish(Image* frame);

  int width() const;
  int height() const;
  int samples() const;  // effective MSAA samples, 0 = none (analytic anti-aliasing)
  const DrawStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace relayfleet::render
