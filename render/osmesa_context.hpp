#pragma once
// An off-screen OpenGL context (docs/design.md §6) on Mesa's OSMesa (llvmpipe): no display, no window,
// no environment variable. The image lands in a buffer this object owns.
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

class OsmesaContext {
 public:
  /// A width x height RGBA context. `msaa_samples` > 1 renders into a multisample framebuffer
  /// resolved at end_frame (anti-aliasing); 0 or 1 renders straight into the buffer. The sample
  /// count is clamped to what the driver offers. Throws RenderError (video.hpp) on failure.
  OsmesaContext(int width, int height, int msaa_samples);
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
  /// Resolves the multisample target into the buffer and waits for GL to finish.
  void end_frame();

  /// width * height * 4 bytes, RGBA, top row first (OSMESA_Y_UP = 0); valid after end_frame.
  std::uint8_t* rgba() { return buffer_.data(); }
  const std::uint8_t* rgba() const { return buffer_.data(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // effective MSAA samples, 0 = none

 private:
  unsigned create_target(int samples, unsigned* colour);  // a framebuffer object, throws
  void release_targets();

  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  std::vector<std::uint8_t> buffer_;
  osmesa_context* context_ = nullptr;
  unsigned msaa_fbo_ = 0;  // GL names, 0 = none (then the render target is the buffer itself)
  unsigned msaa_colour_ = 0;
  unsigned background_fbo_ = 0;
  unsigned background_colour_ = 0;
};

}  // namespace relayfleet::render
