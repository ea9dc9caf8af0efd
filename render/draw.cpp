#include "render/draw.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/tessellate.hpp"
#include "render/text_painter.hpp"

namespace relayfleet::render {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_range;
out vec4 v_color;
out vec2 v_uv;
flat out vec4 v_range;
void main() {
  v_color = a_color;
  v_uv = a_uv;
  v_range = a_range;
  gl_Position = vec4(a_pos, 0.0, 1.0);
})";

// Coverage of a pixel by the interval [lo, hi] of a coordinate measured in pixels: a box filter
// one pixel wide (tessellate.hpp). Radially (disc or ring) when the v interval is empty.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
in vec2 v_uv;
flat in vec4 v_range;
out vec4 o_color;
float cover(float x, float lo, float hi) {
  return clamp(min(x + 0.5, hi) - max(x - 0.5, lo), 0.0, 1.0);
}
void main() {
  float c = v_range.z > v_range.w
      ? cover(length(v_uv), v_range.x, v_range.y)
      : cover(v_uv.x, v_range.x, v_range.y) * cover(v_uv.y, v_range.z, v_range.w);
  o_color = vec4(v_color.rgb, v_color.a * c);
})";

// With multisampling the geometry is exact and every coverage 1: the plain colour is cheaper.
constexpr const char* kSolidFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; })";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string("shader compilation failed: ") + log);
  }
  return shader;
}

GLuint link_program(bool analytic) {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, analytic ? kFragmentShader : kSolidFragmentShader);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    glDeleteProgram(program);
    throw RenderError("shader program failed to link");
  }
  return program;
}

void attribute(GLuint index, int floats, std::size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, floats, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                        reinterpret_cast<const void*>(offset));
}

}  // namespace

Vec2 world_to_pixel(const Scene& scene, int height, Vec2 world) {
  const Vec2 f = fit_view(scene.world_view, scene.map_area).to_frame(world);
  return static_cast<double>(height) * f;
}

struct SceneRenderer::Impl {
  Impl(int width, int height, int msaa, Readback readback)
      : context(width, height, msaa, readback),
        map(width, height, context.samples() == 0),
        background(width, height, context.samples() == 0),
        foreground(width, height, context.samples() == 0) {
    program = link_program(context.samples() == 0);
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    attribute(0, 2, offsetof(GlVertex, x));
    attribute(1, 4, offsetof(GlVertex, r));
    attribute(2, 2, offsetof(GlVertex, u));
    attribute(3, 4, offsetof(GlVertex, u_lo));
    glBindVertexArray(0);
  }
  ~Impl() {
    if (!context.try_make_current()) return;  // the context's destruction frees them anyway
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void tessellate(const Scene& scene);
  void tessellate_map(const Scene& scene);
  void submit(const std::vector<GlVertex>& vertices) const;
  void draw_layers(const Scene& scene);
  bool background_unchanged(const Scene& scene);
  void complete(const std::uint8_t* rgba, Image* frame);

  OsmesaContext context;
  GLuint program = 0;
  GLuint vao = 0;
  GLuint vbo = 0;
  // The map layer's triangles, one batch, and the map and layout they were made for.
  Tessellator map;
  std::shared_ptr<const MapLayer> map_source;
  ViewFit map_fit;
  bool map_changed = false;  // since the background buffer was drawn
  Tessellator background;    // the scene's own layers below kFirstDynamicLayer
  Tessellator foreground;
  bool has_background = false;  // the background buffer holds the map and cached_background
  std::vector<GlVertex> cached_background;
  Rgba cached_clear;
  TextPainter text;
  // The frame handed to the rasteriser and not yet read back: its text waits here.
  bool pending = false;
  ViewFit pending_fit;
  std::vector<TextItem> pending_texts;
  DrawStats stats;
};

namespace {

// The shapes of one list sorted by layer, then polygons < polylines < discs, then insertion
// order, tessellated in pixels; layers below kFirstDynamicLayer go to `low`, the rest to `high`.
void tessellate_shapes(const std::vector<FilledPolygon>& polygons,
                       const std::vector<Polyline>& polylines, const std::vector<Disc>& discs,
                       const ViewFit& fit, double h, Tessellator* low, Tessellator* high) {
  auto px = [&](Vec2 p, Space s) { return s == Space::kWorld ? h * fit.to_frame(p) : h * p; };
  auto len = [&](double v, Space s) { return s == Space::kWorld ? h * fit.scale * v : h * v; };
  struct Item {
    int layer, kind;
    std::size_t index;
  };
  std::vector<Item> items;
  items.reserve(polygons.size() + polylines.size() + discs.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) items.push_back({polygons[i].layer, 0, i});
  for (std::size_t i = 0; i < polylines.size(); ++i) items.push_back({polylines[i].layer, 1, i});
  for (std::size_t i = 0; i < discs.size(); ++i) items.push_back({discs[i].layer, 2, i});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.kind < b.kind;
  });
  std::vector<Vec2> pts;
  for (const Item& it : items) {
    Tessellator* t = it.layer < kFirstDynamicLayer ? low : high;
    if (it.kind == 0) {
      const FilledPolygon& p = polygons[it.index];
      pts.clear();
      for (Vec2 q : p.points) pts.push_back(px(q, p.space));
      if (p.triangles.empty()) {
        t->polygon(pts, p.color);
      } else {
        t->triangles(pts, p.triangles, p.color);
      }
    } else if (it.kind == 1) {
      const Polyline& l = polylines[it.index];
      pts.clear();
      for (Vec2 q : l.points) pts.push_back(px(q, l.space));
      t->polyline(pts, l.alpha, l.closed, len(l.width, l.space), l.color);
    } else {
      const Disc& d = discs[it.index];
      t->disc(px(d.center, d.space), len(d.radius, d.space), len(d.outline_width, d.space), d.fill,
              d.outline);
    }
  }
}

bool same_fit(const ViewFit& a, const ViewFit& b) {
  return a.scale == b.scale && a.offset_x == b.offset_x && a.offset_y == b.offset_y;
}

}  // namespace

// The map layer's triangles, made again only for another map or layout: a replay's frames
// share one MapLayer, so its thousand shelves are tessellated once.
void SceneRenderer::Impl::tessellate_map(const Scene& scene) {
  const ViewFit fit = fit_view(scene.world_view, scene.map_area);
  if (scene.map == map_source && same_fit(fit, map_fit)) return;
  map.clear();
  if (scene.map != nullptr) {
    const MapLayer& m = *scene.map;
    // Everything of the map is below kFirstDynamicLayer; were a shape not, it would still be
    // drawn with the map, under the frame's own shapes.
    tessellate_shapes(m.polygons, m.polylines, m.discs, fit, context.height(), &map, &map);
    ++stats.map_tessellations;
  }
  map_source = scene.map;
  map_fit = fit;
  map_changed = true;
}

void SceneRenderer::Impl::tessellate(const Scene& scene) {
  tessellate_map(scene);
  background.clear();
  foreground.clear();
  tessellate_shapes(scene.polygons, scene.polylines, scene.discs,
                    fit_view(scene.world_view, scene.map_area), context.height(), &background,
                    &foreground);
}

void SceneRenderer::Impl::submit(const std::vector<GlVertex>& v) const {
  if (v.empty()) return;
  glUseProgram(program);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(GlVertex)), v.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
}

bool SceneRenderer::Impl::background_unchanged(const Scene& scene) {
  const Rgba& c = scene.background;
  const std::vector<GlVertex>& v = background.vertices();
  return has_background && !map_changed && c.r == cached_clear.r && c.g == cached_clear.g &&
         c.b == cached_clear.b && v.size() == cached_background.size() &&
         (v.empty() ||
          std::memcmp(v.data(), cached_background.data(), v.size() * sizeof(GlVertex)) == 0);
}

// Issues the frame's GL work (tessellate() first) and hands it to the rasteriser.
void SceneRenderer::Impl::draw_layers(const Scene& scene) {
  context.make_current();
  glEnable(GL_BLEND);
  // Straight alpha for colour; the frame's own alpha stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // The big fills (workspace, cells) are most of llvmpipe's work: draw them only on change.
  if (!background_unchanged(scene)) {
    context.begin_background();
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    submit(map.vertices());  // the map's triangles in one draw call
    submit(background.vertices());
    std::swap(cached_background, background.vertices());
    cached_clear = scene.background;
    has_background = true;
    map_changed = false;
    ++stats.background_draws;
  }
  context.begin_frame();
  context.copy_background();
  submit(foreground.vertices());
  context.end_frame();
  ++stats.frames;
}

// Converts the pending frame's pixels `rgba` (from context.read_rgba) into `frame` (RGB), lets
// go of them and draws the frame's text.
void SceneRenderer::Impl::complete(const std::uint8_t* rgba, Image* frame) {
  const int w = context.width();
  const int h = context.height();
  frame->width = w;
  frame->height = h;
  frame->rgb.resize(static_cast<std::size_t>(w) * h * 3U);
  cv::Mat rgb(h, w, CV_8UC3, frame->rgb.data());
  cv::cvtColor(cv::Mat(h, w, CV_8UC4, const_cast<std::uint8_t*>(rgba)), rgb, cv::COLOR_RGBA2RGB);
  context.release_rgba();
  for (const TextItem& item : pending_texts) {
    const Vec2 p = item.space == Space::kWorld ? h * pending_fit.to_frame(item.pos) : h * item.pos;
    text.draw(rgb, item, p, h * item.size);
  }
  pending = false;
}

SceneRenderer::SceneRenderer(int width, int height, int msaa_samples, Readback readback)
    : impl_(std::make_unique<Impl>(width, height, msaa_samples, readback)) {}

SceneRenderer::~SceneRenderer() = default;

int SceneRenderer::width() const { return impl_->context.width(); }
int SceneRenderer::height() const { return impl_->context.height(); }
int SceneRenderer::samples() const { return impl_->context.samples(); }
const DrawStats& SceneRenderer::stats() const { return impl_->stats; }

bool SceneRenderer::draw_next(const Scene& scene, Image* previous) {
  Impl& s = *impl_;
  s.tessellate(scene);  // overlaps the rasterisation of the pending frame
  const bool had = s.pending;
  // Read the pending frame's pixels first (this waits for its rasterisation), then start
  // rasterising the new one and spend that time on the pending frame's conversion and text.
  const std::uint8_t* rgba = had ? s.context.read_rgba() : nullptr;
  s.draw_layers(scene);
  if (had) s.complete(rgba, previous);
  s.pending = true;
  s.pending_fit = fit_view(scene.world_view, scene.map_area);
  s.pending_texts = scene.texts;
  return had;
}

bool SceneRenderer::finish(Image* frame) {
  if (!impl_->pending) return false;
  impl_->complete(impl_->context.read_rgba(), frame);
  return true;
}

void SceneRenderer::draw(const Scene& scene, Image* frame) {
  if (impl_->pending) throw std::logic_error("SceneRenderer::draw while a frame is pending");
  draw_next(scene, frame);
  finish(frame);
}

}  // namespace relayfleet::render
