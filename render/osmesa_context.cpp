#include "render/osmesa_context.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <string>

#include "render/video.hpp"

namespace relayfleet::render {

namespace {

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height, int msaa_samples, Readback readback)
    : width_(width), height_(height), readback_(readback) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw RenderError("off-screen context: size " + std::to_string(width) + "x" +
                      std::to_string(height) + " is outside 1..16384");
  }
  // clang-format off
  const int attribs[] = {
      OSMESA_FORMAT, OSMESA_RGBA,
      OSMESA_DEPTH_BITS, 0,  // 2-D layers are drawn in order: no depth or stencil buffer
      OSMESA_STENCIL_BITS, 0,
      OSMESA_ACCUM_BITS, 0,
      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION, 3,
      OSMESA_CONTEXT_MINOR_VERSION, 3,
      0};
  // clang-format on
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (context_ == nullptr) {
    throw RenderError("OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context");
  }
  if (!try_make_current()) {
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " frame");
  }
  if (gl_string(GL_VERSION).empty()) {
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw RenderError(
        "OSMesa context has no GL_VERSION: is libGL/libOpenGL linked besides libOSMesa? "
        "(an OSMesa target must link libOSMesa only)");
  }
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::min(msaa_samples, static_cast<int>(max_samples));
  if (samples_ <= 1) samples_ = 0;
  try {
    frame_fbo_ = create_target(0, &frame_colour_);
    if (samples_ > 0) msaa_fbo_ = create_target(samples_, &msaa_colour_);
    background_fbo_ = create_target(samples_, &background_colour_);
  } catch (...) {
    release_targets();
    OSMesaDestroyContext(context_);
    context_ = nullptr;
    throw;
  }
  const auto bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U;
  if (readback_ == Readback::kPixelBuffer) {
    glGenBuffers(1, &pixel_buffer_);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pixel_buffer_);
    glBufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_READ);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  } else {
    pixels_.assign(bytes, 0);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

OsmesaContext::~OsmesaContext() {
  if (context_ == nullptr) return;
  // Without a current context the GL names cannot be deleted, but destroying the context
  // frees them anyway.
  if (try_make_current()) {
    release_rgba();
    release_targets();
    if (pixel_buffer_ != 0) glDeleteBuffers(1, &pixel_buffer_);
  }
  OSMesaDestroyContext(context_);
}

bool OsmesaContext::try_make_current() noexcept {
  if (OSMesaGetCurrentContext() == context_) return true;
  return OSMesaMakeCurrent(context_, unused_, GL_UNSIGNED_BYTE, 1, 1) != 0;
}

void OsmesaContext::make_current() {
  if (!try_make_current()) throw RenderError("OSMesaMakeCurrent failed");
}

unsigned OsmesaContext::create_target(int samples, unsigned* colour) {
  glGenRenderbuffers(1, colour);
  glBindRenderbuffer(GL_RENDERBUFFER, *colour);
  if (samples > 0) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  }
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *colour);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &fbo);
    throw RenderError("framebuffer object incomplete (status " + std::to_string(status) + ")");
  }
  return fbo;
}

void OsmesaContext::release_targets() {
  for (unsigned* fbo : {&frame_fbo_, &msaa_fbo_, &background_fbo_}) {
    if (*fbo != 0) glDeleteFramebuffers(1, fbo);
    *fbo = 0;
  }
  for (unsigned* rb : {&frame_colour_, &msaa_colour_, &background_colour_}) {
    if (*rb != 0) glDeleteRenderbuffers(1, rb);
    *rb = 0;
  }
}

void OsmesaContext::begin_frame() {
  make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target());
  glViewport(0, 0, width_, height_);
}

void OsmesaContext::begin_background() {
  make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, background_fbo_);
  glViewport(0, 0, width_, height_);
}

void OsmesaContext::copy_background() {
  // Same size and sample count on both sides: a plain copy, no resolve.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, background_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_target());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target());
}

void OsmesaContext::end_frame() {
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, frame_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // Rasterisation runs on llvmpipe's threads from here while the caller goes on.
  glFlush();
}

const std::uint8_t* OsmesaContext::read_rgba() {
  make_current();
  release_rgba();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, frame_fbo_);
  if (readback_ == Readback::kPixels) {
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return pixels_.data();
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, pixel_buffer_);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  const auto bytes = static_cast<GLsizeiptr>(width_) * height_ * 4;
  const void* p = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, bytes, GL_MAP_READ_BIT);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (p == nullptr) throw RenderError("glMapBufferRange failed for the frame's pixels");
  mapped_ = true;
  return static_cast<const std::uint8_t*>(p);
}

void OsmesaContext::release_rgba() {
  if (!mapped_) return;
  glBindBuffer(GL_PIXEL_PACK_BUFFER, pixel_buffer_);
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  mapped_ = false;
}

}  // namespace relayfleet::render
