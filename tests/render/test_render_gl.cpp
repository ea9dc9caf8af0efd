// Off-screen rendering end to end: OSMesa pixels at places computed from the view transform,
// MP4s that decode back frame for frame, PNG stills, and refused odd video sizes.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "render/draw.hpp"
#include "render/replay.hpp"
#include "render/scene.hpp"
#include "render/video.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
namespace fs = std::filesystem;

namespace {

// Nothing is symmetric about the workspace's middle, so a flipped image cannot pass.
Scenario gl_scenario() {
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  s.depot = {20, 15};
  s.goals = {{10, 50}, {90, 50}};
  s.robots = {{30, 45}, {75, 20}};
  s.capacity = 2;
  return s;
}

Plan gl_plan() {
  Plan p;
  p.method = "hungarian";
  p.timelines = {{0, {}}, {1, {}}};
  return p;
}

sim::SimLog gl_log() {
  sim::SimLog log;
  log.method = "hungarian";
  log.robots = 2;
  log.packages = 2;
  log.poses = {{0, {{30, 45}, {75, 20}}, {0, 0}}, {10, {{60, 45}, {75, 40}}, {1, 1}}};
  sim::SimEvent deliver;
  deliver.t = 10;
  deliver.t_start = 8;
  deliver.robot = 1;
  deliver.kind = "deliver";
  deliver.packages = {1};
  log.events = {deliver};
  log.summary.fleet_distance = 50;
  log.summary.makespan = 10;
  log.summary.delivered = 1;
  return log;
}

// A fresh folder per test run.
fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("relayfleet-render-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void check_pixel(const Image& image, Vec2 px, Rgba expected, int tolerance = 3) {
  const int x = static_cast<int>(px.x);
  const int y = static_cast<int>(px.y);
  INFO("pixel (" << x << ", " << y << ")");
  REQUIRE(x >= 0);
  REQUIRE(y >= 0);
  REQUIRE(x < image.width);
  REQUIRE(y < image.height);
  const std::uint8_t* p = image.pixel(x, y);
  CHECK(std::abs(p[0] - static_cast<int>(expected.r * 255.0F + 0.5F)) <= tolerance);
  CHECK(std::abs(p[1] - static_cast<int>(expected.g * 255.0F + 0.5F)) <= tolerance);
  CHECK(std::abs(p[2] - static_cast<int>(expected.b * 255.0F + 0.5F)) <= tolerance);
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig + 1, 3) == "PNG";
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("render: OSMesa frame has the expected colours at known pixels", "[render][gl]") {
  const Scenario scenario = gl_scenario();
  const Plan plan = gl_plan();
  const sim::SimLog log = gl_log();
  const SceneCache cache = prepare_scene(scenario, plan, log);
  const Scene scene = build_scene(scenario, plan, log, cache, 0.0, SceneOptions{});
  for (int msaa : {0, 4}) {
    SceneRenderer renderer(640, 360, msaa);
    Image image;
    renderer.draw(scene, &image);
    REQUIRE(image.width == 640);
    REQUIRE(image.height == 360);
    check_pixel(image, {3, 3}, palette::kBackground);
    check_pixel(image, world_to_pixel(scene, 360, scenario.depot), palette::kInk);
    check_pixel(image, world_to_pixel(scene, 360, {75, 20}), cache.robot_color[1]);
    check_pixel(image, world_to_pixel(scene, 360, {30, 45}), cache.robot_color[0]);
    // Where the depot would be if the image were upside down: plain workspace.
    check_pixel(image, world_to_pixel(scene, 360, {20, 45}), palette::kWorkspace);
    check_pixel(image, world_to_pixel(scene, 360, {55, 30}), palette::kWorkspace);
  }
}

TEST_CASE("render: a 60-frame MP4 decodes back as 60 h264 yuv420p frames", "[render][gl][slow]") {
  const fs::path dir = temp_dir("mp4");
  const std::string path = (dir / "sixty.mp4").string();
  const Scenario scenario = gl_scenario();
  const SceneCache cache = prepare_scene(scenario, gl_plan(), gl_log());
  SceneOptions options;
  options.trail_seconds = 5.0;
  SceneRenderer renderer(320, 180, 4);
  VideoWriter video(path, 320, 180, 30.0);
  Image frame;
  for (int f = 0; f < 60; ++f) {
    renderer.draw(build_scene(scenario, gl_plan(), gl_log(), cache, f / 6.0, options), &frame);
    video.write(frame);
  }
  CHECK(video.frames_written() == 60);
  video.finish();
  const VideoInfo info = probe_video(path, true);
  CHECK(info.frames == 60);
  CHECK(info.codec == "h264");
  CHECK(info.pix_fmt == "yuv420p");
  CHECK(info.width == 320);
  CHECK(info.height == 180);
  CHECK(names_in(dir) == std::vector<std::string>{"sixty.mp4"});  // no temporary left
  fs::remove_all(dir);
}

TEST_CASE("render: replay, still and comparison files", "[render][gl][slow]") {
  const fs::path dir = temp_dir("replay");
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.playback_speed = 5.0;  // 10 s of sim in 2 s of video
  options.hold_seconds = 0.0;
  options.frames_dir = (dir / "frames").string();
  int calls = 0;
  int last_total = 0;
  render_replay(gl_scenario(), gl_plan(), gl_log(), options, (dir / "replay.mp4").string(),
                [&](int frame, int total) {
                  ++calls;
                  CHECK(frame == calls);
                  last_total = total;
                });
  CHECK(calls == 61);
  CHECK(last_total == 61);
  const VideoInfo info = probe_video((dir / "replay.mp4").string(), false);
  CHECK(info.frames == 61);
  CHECK(info.width == 640);
  CHECK(names_in(dir / "frames").size() == 61);
  CHECK(is_png(dir / "frames" / "frame_000060.png"));

  render_still(gl_scenario(), gl_plan(), gl_log(), options, (dir / "still.png").string());
  CHECK(is_png(dir / "still.png"));
  const Plan plan = gl_plan();
  const sim::SimLog log = gl_log();
  render_comparison(gl_scenario(), {{"hungarian", &plan, &log}, {"again", &plan, &log}},
                    (dir / "compare.png").string(), options);
  CHECK(is_png(dir / "compare.png"));
  fs::remove_all(dir);
}

TEST_CASE("render: odd video sizes are refused and failures leave no file", "[render][gl]") {
  const fs::path dir = temp_dir("odd");
  CHECK_THROWS_AS(VideoWriter((dir / "odd.mp4").string(), 321, 180, 30.0), InputError);
  CHECK_THROWS_AS(VideoWriter((dir / "odd.mp4").string(), 320, 181, 30.0), InputError);
  RenderOptions options;
  options.width = 641;
  options.height = 360;
  CHECK_THROWS_WITH(
      render_replay(gl_scenario(), gl_plan(), gl_log(), options, (dir / "odd.mp4").string()),
      Catch::Contains("even"));
  // A log of another run is refused before anything is written.
  sim::SimLog other = gl_log();
  other.robots = 3;
  CHECK_THROWS_AS(
      render_replay(gl_scenario(), gl_plan(), other, RenderOptions{}, (dir / "other.mp4").string()),
      InputError);
  // ffmpeg cannot create a file in a folder that does not exist: an error, and no litter.
  auto write_into_missing_folder = [&] {
    VideoWriter video((dir / "missing" / "x.mp4").string(), 64, 64, 30.0);
    const Image frame{64, 64, std::vector<std::uint8_t>(64 * 64 * 3, 128)};
    for (int f = 0; f < 10; ++f) video.write(frame);
    video.finish();
  };
  CHECK_THROWS_AS(write_into_missing_folder(), RenderError);
  const Image grey{64, 64, std::vector<std::uint8_t>(64 * 64 * 3, 128)};
  CHECK_THROWS_AS(write_png((dir / "missing" / "x.png").string(), grey), RenderError);
  write_png((dir / "grey.png").string(), grey);
  CHECK(is_png(dir / "grey.png"));
  fs::remove(dir / "grey.png");
  CHECK(names_in(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("render: a frame with limits shows zones, range rings and a robot out of range",
          "[render][gl]") {
  // The GL scenario cut at x = 65 into two zones; robot 0 runs out of its 30 m at 10 s, robot 1
  // has used 20 of its 100 m, and package 1 is delivered after the 5 s deadline.
  Scenario scenario = gl_scenario();
  scenario.zone_kind = ZoneKind::kPolygons;
  scenario.zones = {{{{0, 0}, {65, 0}, {65, 60}, {0, 60}}, {0}},
                    {{{65, 0}, {100, 0}, {100, 60}, {65, 60}}, {1}}};
  scenario.range = {30.0, 100.0};
  scenario.deadline = 5.0;
  sim::SimLog log = gl_log();
  sim::SimEvent out;
  out.t = out.t_start = 10.0;
  out.robot = 0;
  out.kind = "violation";
  out.violation = "battery_exhausted";
  out.pos = {60, 45};
  log.events.push_back(out);
  const Plan plan = gl_plan();
  const SceneCache cache = prepare_scene(scenario, plan, log);
  const Scene scene = build_scene(scenario, plan, log, cache, 10.0, SceneOptions{});
  SceneRenderer renderer(1280, 720, 0);
  Image image;
  renderer.draw(scene, &image);
  auto px = [&](Vec2 world) { return world_to_pixel(scene, 720, world); };
  // A zone's tint over the white workspace.
  const Rgba zone = cache.zone_color[0];
  const float a = palette::kZoneTint;
  check_pixel(image, px({10, 30}),
              {1.0F - a + a * zone.r, 1.0F - a + a * zone.g, 1.0F - a + a * zone.b, 1.0F});
  // Robot 0: grey, with a vermillion cross (its load label sits on the centre).
  double robot_radius = 0.0;
  for (const Disc& d : scene.discs) {
    if (d.layer == kLayerRobots) robot_radius = d.radius;
  }
  REQUIRE(robot_radius > 0.0);
  check_pixel(image, px({60 + 0.45 * robot_radius, 45 + 0.45 * robot_radius}), palette::kAlarm, 12);
  check_pixel(image, px({60, 45 + 0.6 * robot_radius}), palette::kExhausted);
  // Robot 1's ring: blue from twelve o'clock clockwise over 80 % of a turn, then the track.
  double ring = 0.0;
  for (const Polyline& l : scene.polylines) {
    if (l.layer == kLayerBattery && l.ref == 1 && l.closed) ring = distance(l.points[0], {75, 40});
  }
  REQUIRE(ring > robot_radius);
  const double turn = 2.0 * std::numbers::pi;
  auto on_ring = [&](double clockwise) {
    return Vec2{75 + ring * std::sin(clockwise * turn), 40 + ring * std::cos(clockwise * turn)};
  };
  check_pixel(image, px(on_ring(0.1)), palette::kRangeLeft, 12);
  check_pixel(image, px(on_ring(0.5)), palette::kRangeLeft, 12);
  check_pixel(image, px(on_ring(0.9)), palette::kTrack, 12);
  // The late goal's vermillion ring.
  double goal_radius = 0.0;
  for (const Disc& d : scene.discs) {
    if (d.layer == kLayerGoals) goal_radius = d.radius;
  }
  check_pixel(image, px({90 + 1.65 * goal_radius, 50}), palette::kAlarm, 12);
}
