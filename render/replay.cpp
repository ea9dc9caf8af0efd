#include "render/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "planner/core/error.hpp"
#include "planner/core/provenance.hpp"
#include "render/draw.hpp"
#include "render/scene.hpp"

namespace relayfleet::render {

namespace {

// More frames than this (over 9 hours at 30 fps) is a mistyped playback speed, not a replay.
constexpr double kMaxFrames = 1e6;

// An InputError location that names only the option at fault.
InputLocation at_key(const std::string& key) {
  InputLocation where;
  where.key = key;
  return where;
}

[[noreturn]] void reject(const LogExpectations& expected, const std::string& key,
                         const std::string& message) {
  InputLocation where = at_key(key);
  where.file = expected.log_file;
  throw InputError(where, message);
}

std::string str(long long v) { return std::to_string(v); }

void check_counts(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                  const LogExpectations& expected) {
  if (log.robots != scenario.fleet_size()) {
    reject(expected, "robots",
           "the log is for " + str(log.robots) + " robots but the scenario has " +
               str(scenario.fleet_size()) + ": it belongs to another run");
  }
  if (log.packages != scenario.packages()) {
    reject(expected, "packages",
           "the log is for " + str(log.packages) + " packages but the scenario has " +
               str(scenario.packages()) + ": it belongs to another run");
  }
  if (log.method != plan.method) {
    reject(expected, "method",
           "the log was made by method '" + log.method + "' but the plan is from '" + plan.method +
               "'");
  }
  // The hashes through the one tie check every command uses (planner/core/provenance.hpp).
  auto named = [](const std::string& file, const char* otherwise) {
    return file.empty() ? std::string(otherwise) : file;
  };
  const std::string log_file = named(expected.log_file, "the log");
  require_tie({log_file, "scenario_hash", "is a log of scenario", log.scenario_hash,
               named(expected.scenario_file, "the scenario"), expected.scenario_hash});
  require_tie({log_file, "plan_hash", "is a log of plan", log.plan_hash,
               named(expected.plan_file, "the plan"), expected.plan_hash});
}

// The references inside the log and plan that the scene builder follows must be in range.
void check_references(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                      const LogExpectations& expected) {
  const int robots = scenario.fleet_size();
  const int packages = scenario.packages();
  const int relays = static_cast<int>(plan.relays.size());
  for (std::size_t i = 0; i < log.poses.size(); ++i) {
    const sim::PoseSample& s = log.poses[i];
    if (static_cast<int>(s.pos.size()) != robots || static_cast<int>(s.load.size()) != robots) {
      reject(expected, "poses[" + str(i) + "]",
             "a pose sample must hold one position and one load per robot (" + str(robots) + ")");
    }
    if (i > 0 && s.t < log.poses[i - 1].t) {
      reject(expected, "poses[" + str(i) + "]", "pose samples must be in time order");
    }
  }
  for (std::size_t i = 0; i < log.events.size(); ++i) {
    const sim::SimEvent& e = log.events[i];
    const std::string key = "events[" + str(i) + "]";
    if (e.robot < -1 || e.robot >= robots) {
      reject(expected, key, "robot " + str(e.robot) + " does not exist");
    }
    if (e.relay < -1 || e.relay >= relays) {
      reject(expected, key, "relay " + str(e.relay) + " is not in the plan");
    }
    for (int p : e.packages) {
      if (p < 0 || p >= packages) reject(expected, key, "package " + str(p) + " does not exist");
    }
    if (e.kind == "deliver" && e.robot < 0) reject(expected, key, "a delivery needs a robot");
  }
  const int nodes = 1 + packages + relays;
  for (std::size_t k = 0; k < plan.trunk.size(); ++k) {
    const TrunkEdge& e = plan.trunk[k];
    if (e.from < 0 || e.from >= nodes || e.to < 0 || e.to >= nodes) {
      reject(expected, "trunk[" + str(k) + "]",
             "the plan's trunk edge names a node that does not exist");
    }
  }
}

void check_options(const RenderOptions& o, bool video) {
  if (video) require_even_size(o.width, o.height, "size");
  if (o.width < 16 || o.height < 16) {
    throw InputError(at_key("size"), "image size must be at least 16x16");
  }
  if (!(o.fps > 0.0)) throw InputError(at_key("fps"), "frames per second must be > 0");
  if (!(o.playback_speed >= 0.0)) {
    throw InputError(at_key("playback_speed"), "playback speed must be >= 0 (0 = automatic)");
  }
  if (!(o.trail_seconds >= 0.0)) throw InputError(at_key("trail_seconds"), "must be >= 0");
  if (!(o.hold_seconds >= 0.0)) throw InputError(at_key("hold_seconds"), "must be >= 0");
  if (o.msaa < 0 || o.msaa > 16) throw InputError(at_key("msaa"), "samples must be in 0..16");
}

std::string speed_label(double speed) {
  char buf[64];
  std::snprintf(buf, sizeof buf, speed >= 10.0 ? "replay speed %.0fx" : "replay speed %.1fx",
                speed);
  return buf;
}

std::string figures_line(const sim::SimLog& log, int packages) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.2f km   makespan %.1f s   %d/%d delivered",
                log.summary.fleet_distance / 1000.0, log.summary.makespan, log.summary.delivered,
                packages);
  return buf;
}

// Copies `panel` into `canvas` with its top-left corner at (x, y).
void blit(const Image& panel, int x, int y, Image* canvas) {
  for (int row = 0; row < panel.height; ++row) {
    std::memcpy(canvas->rgb.data() + (static_cast<std::size_t>(y + row) * canvas->width + x) * 3U,
                panel.pixel(0, row), static_cast<std::size_t>(panel.width) * 3U);
  }
}

}  // namespace

void check_log_matches(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                       const LogExpectations& expected) {
  check_counts(scenario, plan, log, expected);
  check_references(scenario, plan, log, expected);
}

double effective_playback_speed(const RenderOptions& options, double duration) {
  if (options.playback_speed > 0.0) return options.playback_speed;
  return std::max(1.0, duration / kAutoReplaySeconds);
}

void render_replay(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                   const RenderOptions& options, const std::string& mp4_path,
                   const ProgressFn& progress) {
  check_options(options, true);
  check_log_matches(scenario, plan, log);
  SceneOptions scene_options;
  scene_options.aspect = static_cast<double>(options.width) / options.height;
  // The map layer is laid out for this frame shape once, and every frame shares it.
  const SceneCache cache = prepare_scene(scenario, plan, log, scene_options);
  const double duration = cache.end_time;
  const double speed = effective_playback_speed(options, duration);
  const double motion_frames = std::ceil(duration / speed * options.fps - 1e-9);
  if (motion_frames > kMaxFrames) {
    throw InputError(at_key("playback_speed"),
                     "a replay at " + std::to_string(speed) + " sim s per video s would need " +
                         std::to_string(motion_frames) + " frames; raise the playback speed");
  }
  const int motion = static_cast<int>(motion_frames);
  const int total = motion + 1 + static_cast<int>(std::lround(options.hold_seconds * options.fps));
  scene_options.trail_seconds = options.trail_seconds > 0.0 ? options.trail_seconds : 3.0 * speed;
  scene_options.handoff_seconds = kHandoffVideoSeconds * speed;
  scene_options.footer = speed_label(speed);
  if (!options.frames_dir.empty()) std::filesystem::create_directories(options.frames_dir);
  SceneRenderer renderer(options.width, options.height, options.msaa);
  VideoWriter video(mp4_path, options.width, options.height, options.fps, options.encoder);
  Image frame;
  int done = 0;
  auto deliver = [&] {  // the frame completed last goes to the PNG folder and the encoder
    if (!options.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", done);
      write_png((std::filesystem::path(options.frames_dir) / name).string(), frame);
    }
    video.submit(&frame);
    ++done;
    if (progress) progress(done, total);
  };
  // Frame f is built while frame f - 1 is rasterised; f - 1 comes back from draw_next.
  for (int f = 0; f < total; ++f) {
    const double t = std::min(f * speed / options.fps, duration);
    if (renderer.draw_next(build_scene(scenario, plan, log, cache, t, scene_options), &frame)) {
      deliver();
    }
  }
  if (renderer.finish(&frame)) deliver();
  video.finish();
}

Image render_summary_image(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                           const RenderOptions& options) {
  check_options(options, false);
  check_log_matches(scenario, plan, log);
  SceneOptions scene_options;
  scene_options.aspect = static_cast<double>(options.width) / options.height;
  SceneRenderer renderer(options.width, options.height, options.msaa);
  Image image;
  renderer.draw(build_summary_scene(scenario, plan, log, scene_options), &image);
  return image;
}

void render_still(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                  const RenderOptions& options, const std::string& png_path) {
  write_png(png_path, render_summary_image(scenario, plan, log, options));
}

void render_comparison(const Scenario& scenario, const std::vector<ComparisonEntry>& runs,
                       const std::string& png_path, const RenderOptions& options) {
  check_options(options, false);
  if (runs.empty()) throw InputError(at_key("runs"), "a comparison needs at least one run");
  for (const ComparisonEntry& run : runs) {
    if (run.plan == nullptr || run.log == nullptr) {
      throw InputError(at_key(run.label), "comparison entry without a plan or a log");
    }
    check_log_matches(scenario, *run.plan, *run.log);
  }
  // Panel width follows the workspace's aspect: the map takes ~85% of the panel height.
  const geometry::Box box = geometry::bounding_box(scenario.workspace);
  const double ratio = (box.hi.x - box.lo.x) / std::max(box.hi.y - box.lo.y, 1e-9);
  const int height = options.height;
  const int width = static_cast<int>(std::lround(height * std::max(0.9, 0.85 * ratio + 0.06)));
  const int n = static_cast<int>(runs.size());
  const int cols = n == 4 ? 2 : std::min(n, 3);  // 4 panels as 2 x 2, else rows of 3
  const int rows = (n + cols - 1) / cols;
  Image canvas{cols * width, rows * height, {}};
  const Rgba bg = palette::kBackground;
  canvas.rgb.resize(static_cast<std::size_t>(canvas.width) * canvas.height * 3U);
  for (std::size_t i = 0; i < canvas.rgb.size(); i += 3) {
    canvas.rgb[i] = static_cast<std::uint8_t>(std::lround(bg.r * 255.0F));
    canvas.rgb[i + 1] = static_cast<std::uint8_t>(std::lround(bg.g * 255.0F));
    canvas.rgb[i + 2] = static_cast<std::uint8_t>(std::lround(bg.b * 255.0F));
  }
  SceneRenderer renderer(width, height, options.msaa);
  Image panel;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SceneOptions scene_options;
    scene_options.aspect = static_cast<double>(width) / height;
    scene_options.hud = false;
    scene_options.title = runs[i].label;
    scene_options.subtitle = figures_line(*runs[i].log, scenario.packages());
    renderer.draw(build_summary_scene(scenario, *runs[i].plan, *runs[i].log, scene_options),
                  &panel);
    const int col = static_cast<int>(i) % cols;
    const int row = static_cast<int>(i) / cols;
    blit(panel, col * width, row * height, &canvas);
  }
  write_png(png_path, canvas);
}

}  // namespace relayfleet::render
