// The drawer's pipeline: analytic anti-aliasing blends edge pixels the way multisampling does,
// pixel-buffer and pipelined read-back give the pixels of the plain path, and text drawn from
// the cache is the text drawn the first time.

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "render/draw.hpp"
#include "render/replay.hpp"
#include "render/scene.hpp"

using namespace relayfleet;
using namespace relayfleet::render;

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
constexpr Rgba kBlack = rgb_hex(0x000000);
constexpr Rgba kWhite = rgb_hex(0xFFFFFF);

// A white frame; the scene's screen coordinates are in frame heights.
Scene white_scene() {
  Scene s;
  s.world_view = {{0, 0}, {1, 1}};
  s.map_area = {0, 0, 1, 1};
  s.aspect = static_cast<double>(kWidth) / kHeight;
  s.background = kWhite;
  return s;
}

Vec2 frame_units(double px, double py) { return {px / kHeight, py / kHeight}; }

// A black disc of radius 20 px, a black line 6 px wide and a black square, each with edges
// through pixel centres as well as between them.
Scene edge_scene() {
  Scene s = white_scene();
  s.discs.push_back({.center = frame_units(60.5, 60.5),
                     .radius = 20.0 / kHeight,
                     .fill = kBlack,
                     .outline_width = 0.0,
                     .outline = kBlack,
                     .layer = kLayerRobots,
                     .space = Space::kScreen});
  s.polylines.push_back({.points = {frame_units(120, 60.5), frame_units(200, 60.5)},
                         .width = 6.0 / kHeight,
                         .color = kBlack,
                         .layer = kLayerTrails,
                         .space = Space::kScreen});
  s.polygons.push_back(
      {{frame_units(220, 40), frame_units(260.5, 40), frame_units(260.5, 80), frame_units(220, 80)},
       kBlack,
       kLayerDepot,
       -1,
       Space::kScreen});
  return s;
}

// Red channel of pixel (x, y), 0..255.
int red(const Image& image, int x, int y) { return image.pixel(x, y)[0]; }

// A replay-like scene with text in both spaces, halos, bold and plain.
Scene text_scene(double t) {
  Scene s = edge_scene();
  s.texts.push_back({.text = "relayfleet 42",
                     .pos = frame_units(10, 120),
                     .size = 0.06,
                     .color = rgb_hex(0x332288)});
  s.texts.push_back({.text = "42",
                     .pos = frame_units(60, 60),
                     .size = 0.05,
                     .color = rgb_hex(0xCC6677),
                     .h_align = HAlign::kCenter,
                     .v_align = VAlign::kMiddle,
                     .halo = true,
                     .bold = true});
  s.texts.push_back(
      {.text = "42", .pos = frame_units(150, 150), .size = 0.03, .color = kBlack, .halo = true});
  s.texts.push_back({.text = "t = " + std::to_string(t),
                     .pos = frame_units(200, 170),
                     .size = 0.04,
                     .color = kBlack,
                     .bold = true});
  return s;
}

}  // namespace

TEST_CASE("draw: analytic coverage blends edges like multisampling", "[render][gl]") {
  const Scene scene = edge_scene();
  for (int msaa : {0, 4}) {
    INFO("msaa " << msaa);
    SceneRenderer renderer(kWidth, kHeight, msaa);
    Image image;
    renderer.draw(scene, &image);
    // "About half": analytic coverage is continuous, 4 samples give quarters.
    const int half = msaa > 0 ? 70 : 30;
    // Disc centred on pixel (60, 60), radius 20: solid inside, white outside, about half
    // covered where the circle passes through a pixel centre.
    CHECK(red(image, 60, 60) == 0);
    CHECK(red(image, 60 + 18, 60) <= 3);
    CHECK(red(image, 60 + 22, 60) >= 252);
    CHECK(std::abs(red(image, 60 + 20, 60) - 128) <= half);
    CHECK(std::abs(red(image, 60, 60 - 20) - 128) <= half);
    // Diagonal edge pixels of the disc are partly covered too.
    const int d = static_cast<int>(std::lround(20.0 / std::sqrt(2.0)));
    CHECK(red(image, 60 + d, 60 + d) > 20);
    CHECK(red(image, 60 + d, 60 + d) < 235);
    // Line from y = 57.5 to 63.5: rows 58..63 solid, rows 57 and 63 at pixel centres 57.5 and
    // 63.5 are half covered.
    CHECK(red(image, 160, 60) <= 3);
    CHECK(std::abs(red(image, 160, 57) - 128) <= half);
    CHECK(std::abs(red(image, 160, 63) - 128) <= half);
    CHECK(red(image, 160, 55) >= 252);
    // Square: its right edge x = 260.5 runs through pixel 260's centre.
    CHECK(red(image, 240, 60) <= 3);
    CHECK(std::abs(red(image, 260, 60) - 128) <= half);
    CHECK(red(image, 262, 60) >= 252);
  }
}

TEST_CASE("draw: PBO and pipelined read-back give the plain path's pixels", "[render][gl]") {
  std::vector<Scene> scenes;
  for (int k = 0; k < 4; ++k) scenes.push_back(text_scene(k));
  for (int msaa : {0, 4}) {
    INFO("msaa " << msaa);
    SceneRenderer plain(kWidth, kHeight, msaa, Readback::kPixels);
    SceneRenderer pbo(kWidth, kHeight, msaa, Readback::kPixelBuffer);
    SceneRenderer pipelined(kWidth, kHeight, msaa);
    std::vector<Image> expected(scenes.size());
    for (std::size_t k = 0; k < scenes.size(); ++k) plain.draw(scenes[k], &expected[k]);
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      Image image;
      pbo.draw(scenes[k], &image);
      CHECK(image.rgb == expected[k].rgb);
    }
    // draw_next returns each frame one call later; finish() returns the last one.
    std::vector<Image> got;
    Image frame;
    CHECK_FALSE(pipelined.draw_next(scenes[0], &frame));
    for (std::size_t k = 1; k < scenes.size(); ++k) {
      REQUIRE(pipelined.draw_next(scenes[k], &frame));
      got.push_back(frame);
    }
    REQUIRE(pipelined.finish(&frame));
    got.push_back(frame);
    CHECK_FALSE(pipelined.finish(&frame));
    REQUIRE(got.size() == expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      INFO("frame " << k);
      CHECK(got[k].width == kWidth);
      CHECK(got[k].height == kHeight);
      CHECK(got[k].rgb == expected[k].rgb);
    }
    // draw() is refused while a frame is pending.
    pipelined.draw_next(scenes[0], &frame);
    CHECK_THROWS_AS(pipelined.draw(scenes[0], &frame), std::logic_error);
  }
}

TEST_CASE("draw: text from the cache equals text drawn the first time", "[render][gl]") {
  const Scene scene = text_scene(7);
  SceneRenderer warm(kWidth, kHeight, 0);
  Image first;
  Image again;
  warm.draw(scene, &first);
  warm.draw(text_scene(8), &again);  // another clock string in between
  warm.draw(scene, &again);
  CHECK(again.rgb == first.rgb);
  // The text is really there: without it the frame differs where it goes.
  Scene bare = scene;
  bare.texts.clear();
  Image plain;
  SceneRenderer cold(kWidth, kHeight, 0);
  cold.draw(bare, &plain);
  CHECK(plain.rgb != first.rgb);
  // The same string at two sizes and colours: each is drawn in its own.
  Scene two = white_scene();
  two.texts.push_back({.text = "88", .pos = frame_units(20, 60), .size = 0.2, .color = kBlack});
  two.texts.push_back(
      {.text = "88", .pos = frame_units(200, 60), .size = 0.1, .color = rgb_hex(0xFF0000)});
  Image image;
  warm.draw(two, &image);
  int black = 0;
  int red_only = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (x < 160 && p[0] < 100 && std::abs(p[0] - p[1]) < 10) ++black;
      if (x >= 160 && p[0] - p[1] > 60) ++red_only;
      if (x >= 160) CHECK(std::abs(p[1] - p[2]) <= 1);  // red over white: g = b
    }
  }
  CHECK(black > 200);
  CHECK(red_only > 50);
}
