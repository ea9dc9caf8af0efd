#pragma once
// An off-screen OpenGL context (docs/design.md §6) on Mesa's OSMesa (llvmpipe): no display, no
// window, no environment variable. Frames are drawn into framebuffer objects this object owns and
// read back with glReadPixels.
//
// Profile: OpenGL 3.3 core. Core rules out the fixed-function pipeline (glBegin, wide lines),
// so the drawing code is the same as it would be on any modern driver (one vertex buffer and
// one shader per frame, which is also the fast path on llvmpipe), and multisample framebuffer
// objects are guaranteed.
//
// Link only libOSMesa: with libGL also linked, GL_VERSION is null and every frame is black
// (docs/design.md §6); the constructor checks for that and throws.

#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesaContext is a pointer to this

namespace relayfleet::render {

/// How a frame's pixels come back from GL (docs/renderer.md): glReadPixels into memory, or into
/// a pixel-buffer object that is then mapped. On llvmpipe both wait for the frame to be
/// rasterised and cost about the same.
enum class Readback { kPixels, kPixelBuffer };

class OsmesaContext {
 public:
  /// A width x height RGBA context. `msaa_samples` > 1 renders into a multisample framebuffer
  /// resolved at end_frame (anti-aliasing); 0 or 1 renders straight into the frame's buffer. The
  /// sample count is clamped to what the driver offers. Throws RenderError (video.hpp) on failure.
  OsmesaContext(int width, int height, int msaa_samples, Readback readback = Readback::kPixels);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Binds the context to the calling thread (a context is current on one thread at a time).
  void make_current();
  /// make_current without throwing: false when OSMesa refused.
  bool try_make_current() noexcept;
  /// Makes the context current, binds the render target and sets the viewport.
  void begin_frame();
  /// Binds the background buffer (same size and samples as the render target) for drawing the
  /// layers that stay the same from frame to frame; copy_background() then starts a frame
  /// from it instead of redrawing them.
  void begin_background();
  /// Copies the background buffer into the render target and binds the render target.
  void copy_background();
  /// Resolves the multisample target into the frame's buffer and hands the frame to the
  /// rasteriser (glFlush) without waiting for it.
  void end_frame();

  /// The last frame's pixels, width * height * 4 bytes, RGBA, top row first when the frame was
  /// drawn with y = -1 at its top (draw.cpp does). Waits for the rasteriser. Valid until
  /// release_rgba(), which must come before the next read_rgba.
  const std::uint8_t* read_rgba();
  void release_rgba();

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // effective MSAA samples, 0 = none
  Readback readback() const { return readback_; }

 private:
  unsigned create_target(int samples, unsigned* colour);  // a framebuffer object, throws
  void release_targets();
  unsigned draw_target() const { return samples_ > 0 ? msaa_fbo_ : frame_fbo_; }

  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  Readback readback_ = Readback::kPixels;
  std::uint8_t unused_[4] = {};       // OSMesa's own 1x1 buffer: frames go to frame_fbo_
  std::vector<std::uint8_t> pixels_;  // read_rgba's destination with Readback::kPixels
  osmesa_context* context_ = nullptr;
  unsigned frame_fbo_ = 0;  // GL names, 0 = none
  unsigned frame_colour_ = 0;
  unsigned msaa_fbo_ = 0;
  unsigned msaa_colour_ = 0;
  unsigned background_fbo_ = 0;
  unsigned background_colour_ = 0;
  unsigned pixel_buffer_ = 0;
  bool mapped_ = false;
};

}  // namespace relayfleet::render
