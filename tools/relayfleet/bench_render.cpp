// relayfleet bench render: frames per second of the replay renderer, with and without encoding,
// on an open map and on a warehouse of a thousand shelves, where a frame's CPU time goes, and
// (without --quick) the x264 settings the default was chosen from (docs/renderer.md).

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "render/draw.hpp"
#include "render/replay.hpp"
#include "render/scene.hpp"
#include "render/video.hpp"
#include "sim/simulate.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFrames = 300;        // frames timed per measurement
constexpr int kQuickFrames = 60;    // with --quick
constexpr int kSweepFrames = 300;   // replay frames per encoder setting
constexpr double kVideoFps = 30.0;  // frame rate written into the MP4 (does not pace encoding)

// Render + encode targets (frames/s) per frame height.
double target_fps(int height) { return height == 720 ? 120.0 : height == 1080 ? 60.0 : 0.0; }

// One simulated run the renderer reads: Scenario, Plan and SimLog.
struct Run {
  Scenario scenario;
  Plan plan;
  sim::SimLog log;
};

// medium-balanced seed 1 (16 robots, 150 goals), planned with vcst-rcp and simulated.
Run simulated_run() {
  Run run;
  run.scenario =
      world::sample_scenario(io::load_world_file(share_path("worlds/medium-balanced.yaml")), 1);
  const methods::MethodInfo* m = methods::find_method("vcst-rcp");
  run.plan = methods::run_method(*m, run.scenario, methods::default_params(*m));
  run.log = sim::simulate(run.scenario, run.plan, sim::SimConfig{});
  render::check_log_matches(run.scenario, run.plan, run.log);
  return run;
}

// Warehouse hall (docs/renderer.md, "Obstacles"): 25 x 40 shelves of 10 m x 2 m with 1 m aisles
// in 321 m x 123 m, open strips at both ends, like MovingAI's warehouse-20-40-10-2-1 with more
// shelf columns, so that the map holds a thousand rectangles.
constexpr int kShelfColumns = 25;
constexpr int kShelfRows = 40;
constexpr double kHallWidth = 321.0;   // m
constexpr double kHallHeight = 123.0;  // m
constexpr int kHallRobots = 40;
constexpr double kHallSeconds = 600.0;  // s of the run
constexpr double kHallSpeed = 1.5;      // m/s
constexpr double kPoseStep = 0.5;       // s between pose samples

std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Where robot m is at time t: up and down its own aisle between two shelf rows, turning at the
// hall's open ends.
Vec2 aisle_position(int m, double t) {
  const double y = 4.5 + 3.0 * (m % (kShelfRows - 1));
  const double lo = 5.0;
  const double span = kHallWidth - 2.0 * lo;
  const double s = std::fmod(kHallSpeed * t + 37.0 * m, 2.0 * span);
  return {lo + (s < span ? s : 2.0 * span - s), y};
}

// The hall with kHallRobots robots driving its aisles and a goal delivered every few seconds:
// the scenario, plan and log are written here (no planning, no simulation), so only drawing
// is measured.
Run warehouse_run() {
  Run run;
  Scenario& s = run.scenario;
  s.world = "warehouse hall";
  s.workspace = box(0.0, 0.0, kHallWidth, kHallHeight);
  for (int col = 0; col < kShelfColumns; ++col) {
    for (int row = 0; row < kShelfRows; ++row) {
      const double x = 23.0 + 11.0 * col;
      const double y = 2.0 + 3.0 * row;
      s.obstacles.push_back(box(x, y, x + 10.0, y + 2.0));
    }
  }
  s.depot = {5.0, 0.5 * kHallHeight};
  for (int k = 0; k < 2 * kHallRobots; ++k) {
    s.goals.push_back({k % 2 == 0 ? 12.0 : kHallWidth - 12.0, 4.5 + 1.5 * k});
  }
  for (int m = 0; m < kHallRobots; ++m) s.robots.push_back(aisle_position(m, 0.0));
  s.capacity = 4;
  s.speed = kHallSpeed;
  run.plan.method = "aisles";
  run.log.method = "aisles";
  run.log.robots = kHallRobots;
  run.log.packages = s.packages();
  for (int m = 0; m < kHallRobots; ++m) {
    Timeline timeline{m, {}};
    for (double t = 10.0; t <= kHallSeconds; t += 10.0) {
      timeline.actions.push_back(make_action(ActionKind::kTravel, aisle_position(m, t)));
    }
    run.plan.timelines.push_back(std::move(timeline));
  }
  for (double t = 0.0; t <= kHallSeconds + 1e-9; t += kPoseStep) {
    sim::PoseSample sample{t, {}, std::vector<int>(kHallRobots, 1)};
    for (int m = 0; m < kHallRobots; ++m) sample.pos.push_back(aisle_position(m, t));
    run.log.poses.push_back(std::move(sample));
  }
  for (int k = 0; k < s.packages(); ++k) {
    sim::SimEvent e;
    e.t = 6.0 * (k + 1);
    e.t_start = e.t - 2.0;
    e.robot = k % kHallRobots;
    e.kind = "deliver";
    e.packages = {k};
    run.log.events.push_back(e);
  }
  run.log.summary.makespan = kHallSeconds;
  run.log.summary.delivered = s.packages();
  render::check_log_matches(run.scenario, run.plan, run.log);
  return run;
}

// CPU seconds used so far by this process (all threads, llvmpipe's and the video writer's
// included) and its finished children (ffmpeg, ffprobe): on a shared machine CPU per frame is
// steadier than wall time.
double cpu_seconds() {
  double total = 0.0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    total += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return total;
}

struct Timing {
  double fps = 0.0;
  double cpu_ms = 0.0;  // per frame
  double wall_s = 0.0;  // in all
  double cpu_s = 0.0;   // in all
};

// Frames/s and CPU ms per frame of `work` doing `frames` frames, less `overhead` (wall and CPU
// seconds that do not depend on the number of frames).
Timing timed(int frames, const std::function<void()>& work, const Timing& overhead = {}) {
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  work();
  Timing t;
  t.wall_s = std::chrono::duration<double>(Clock::now() - t0).count() - overhead.wall_s;
  t.cpu_s = cpu_seconds() - c0 - overhead.cpu_s;
  t.fps = frames / t.wall_s;
  t.cpu_ms = t.cpu_s / frames * 1e3;
  return t;
}

// What one frame size needs: the scene options a replay uses and the times of its frames.
struct Setup {
  render::SceneOptions options;
  double speed = 1.0;  // sim s per video s
};

Setup setup_for(const render::SceneCache& cache, int width, int height) {
  const render::RenderOptions defaults;
  Setup s;
  s.speed = render::effective_playback_speed(defaults, cache.end_time);
  s.options.aspect = static_cast<double>(width) / height;
  s.options.trail_seconds = 3.0 * s.speed;  // 3 s of video behind each robot, as a replay
  s.options.handoff_seconds = render::kHandoffVideoSeconds * s.speed;
  return s;
}

// The replay pipeline of render_replay on the frames at `times`: build_scene, the pipelined
// renderer and, when `video` is set, the encoder's writer thread.
void run_frames(const Run& run, const render::SceneCache& cache, const Setup& setup,
                render::SceneRenderer& renderer, const std::vector<double>& times,
                render::VideoWriter* video) {
  render::Image frame;
  auto deliver = [&] {
    if (video != nullptr) video->submit(&frame);
  };
  for (double t : times) {
    if (renderer.draw_next(build_scene(run.scenario, run.plan, run.log, cache, t, setup.options),
                           &frame)) {
      deliver();
    }
  }
  if (renderer.finish(&frame)) deliver();
}

std::string temp_mp4(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("relayfleet-bench-" + std::to_string(getpid()) + "-" + tag + ".mp4"))
      .string();
}

// What a video costs whatever its length: starting ffmpeg, and ffprobe's check of the finished
// file (a one-frame video, its frame included).
Timing video_overhead(int width, int height, const std::string& mp4) {
  const render::RenderOptions defaults;
  const render::Image frame{
      width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3U, 200)};
  return timed(1, [&] {
    render::VideoWriter video(mp4, width, height, kVideoFps, defaults.encoder);
    video.write(frame);
    video.finish();
  });
}

// The times of `frames` replay frames as a replay draws them (one video frame apart) in
// kWindows stretches spread over the run, so that both the busy and the quiet parts count.
constexpr int kWindows = 5;
std::vector<double> replay_times(const render::SceneCache& cache, const Setup& setup, int frames) {
  std::vector<double> times;
  for (int w = 0; w < kWindows; ++w) {
    const int n = frames / kWindows + (w < frames % kWindows ? 1 : 0);
    const double centre = (w + 0.5) / kWindows * cache.end_time;
    for (int f = 0; f < n; ++f) times.push_back(centre + (f - n / 2) * setup.speed / kVideoFps);
  }
  return times;
}

// Two table rows for one frame size: render only, then render + encode with the default
// settings, less the per-video overhead (`overhead`, measured here).
std::vector<std::vector<std::string>> measure(const Run& run, const render::SceneCache& cache,
                                              int width, int height, int frames, Timing* overhead) {
  const Setup setup = setup_for(cache, width, height);
  const render::RenderOptions defaults;
  render::SceneRenderer renderer(width, height, defaults.msaa);
  const std::vector<double> times = replay_times(cache, setup, frames);
  run_frames(run, cache, setup, renderer, {0.0}, nullptr);  // draws the static layers; untimed
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string mp4 = temp_mp4(size);
  *overhead = video_overhead(width, height, mp4);
  std::vector<std::vector<std::string>> rows;
  for (const bool encode : {false, true}) {
    const Timing t = timed(
        frames,
        [&] {
          if (!encode) return run_frames(run, cache, setup, renderer, times, nullptr);
          render::VideoWriter video(mp4, width, height, kVideoFps, defaults.encoder);
          run_frames(run, cache, setup, renderer, times, &video);
          video.finish();  // waits for ffmpeg, so its CPU time is counted
        },
        encode ? *overhead : Timing{});
    std::string target = "-";
    if (encode && target_fps(height) > 0.0) {
      target = ">= " + fixed(target_fps(height), 0) + ": " +
               (t.fps >= target_fps(height) ? "met" : "missed");
    }
    const std::string mode = encode ? "render+encode" : "render";
    rows.push_back({size, mode, std::to_string(renderer.samples()), std::to_string(frames),
                    fixed(t.fps, 1), fixed(t.cpu_ms, 2), target});
    std::cerr << "  " << size << " " << mode << ": " << fixed(t.fps, 1) << " frames/s\n";
  }
  std::filesystem::remove(mp4);
  return rows;
}

// CPU ms per 1280x720 frame of each stage, timed alone on the frames of `measure`.
std::vector<std::vector<std::string>> breakdown(const Run& run, const render::SceneCache& cache,
                                                int frames) {
  const int width = 1280;
  const int height = 720;
  const Setup setup = setup_for(cache, width, height);
  std::vector<render::Scene> scenes;
  const Timing build = timed(frames, [&] {
    for (double t : replay_times(cache, setup, frames)) {
      scenes.push_back(build_scene(run.scenario, run.plan, run.log, cache, t, setup.options));
    }
  });
  std::vector<render::Scene> no_text = scenes;
  for (render::Scene& s : no_text) s.texts.clear();
  auto draw_all = [&](render::SceneRenderer& r, const std::vector<render::Scene>& list) {
    render::Image frame;
    r.draw(list.front(), &frame);  // the static layers; untimed
    return timed(frames, [&] {
      for (const render::Scene& s : list) r.draw(s, &frame);
    });
  };
  render::SceneRenderer analytic(width, height, 0);
  render::SceneRenderer pbo(width, height, 0, render::Readback::kPixelBuffer);
  render::SceneRenderer msaa(width, height, 4);
  const Timing draw_text = draw_all(analytic, scenes);
  const Timing draw_plain = draw_all(analytic, no_text);
  const Timing draw_pbo = draw_all(pbo, scenes);
  const Timing draw_msaa = draw_all(msaa, scenes);
  render::Image frame;
  analytic.draw(scenes.back(), &frame);
  std::vector<std::uint8_t> planes(frame.rgb.size() / 2);
  const Timing yuv = timed(frames, [&] {
    for (int f = 0; f < frames; ++f) render::rgb_to_yuv420p(frame, planes.data());
  });
  auto row = [](const std::string& stage, const Timing& t) {
    return std::vector<std::string>{stage, fixed(t.cpu_ms, 2)};
  };
  return {{"stage (1280x720, one thread at a time)", "cpu_ms_per_frame"},
          row("build_scene", build),
          row("draw, analytic anti-aliasing, no text", draw_plain),
          row("draw, analytic anti-aliasing, with text", draw_text),
          row("draw, as above, read back through a PBO", draw_pbo),
          row("draw, 4x MSAA, with text", draw_msaa),
          row("RGB to yuv420p (writer thread)", yuv)};
}

// One x264 setting of the sweep.
struct Trial {
  std::string preset, tune;
  int crf = 23;
  int threads = 0;  // 0 = x264's choice
};

// The x264 settings tried for the default: each renders and encodes the same `frames` replay
// frames at width x height; a table row per trial, after `rows`.
void sweep_encoders(const Run& run, const render::SceneCache& cache, int width, int height,
                    int frames, const std::vector<Trial>& trials,
                    std::vector<std::vector<std::string>>* rows) {
  const Setup setup = setup_for(cache, width, height);
  const std::vector<double> times = replay_times(cache, setup, frames);
  render::SceneRenderer renderer(width, height, 0);
  run_frames(run, cache, setup, renderer, {times.front()}, nullptr);
  const Timing render_only =
      timed(frames, [&] { run_frames(run, cache, setup, renderer, times, nullptr); });
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string mp4 = temp_mp4("sweep");
  const Timing overhead = video_overhead(width, height, mp4);
  for (const Trial& trial : trials) {
    render::EncoderSettings settings;
    settings.preset = trial.preset;
    settings.tune = trial.tune;
    settings.crf = trial.crf;
    settings.threads = trial.threads;
    settings.ssim = true;
    double ssim = -1.0;
    const Timing t = timed(
        frames,
        [&] {
          render::VideoWriter video(mp4, width, height, kVideoFps, settings);
          run_frames(run, cache, setup, renderer, times, &video);
          video.finish();
          ssim = video.ssim();
        },
        overhead);
    const double mb = static_cast<double>(std::filesystem::file_size(mp4)) / 1e6;
    const double per_minute = mb / (frames / kVideoFps) * 60.0;
    rows->push_back({size, std::to_string(frames), trial.preset,
                     trial.tune.empty() ? "-" : trial.tune, std::to_string(trial.crf),
                     trial.threads == 0 ? "auto" : std::to_string(trial.threads), fixed(t.fps, 1),
                     fixed(t.cpu_ms, 2), fixed(t.cpu_ms - render_only.cpu_ms, 2),
                     fixed(per_minute, 2), fixed(ssim, 4)});
    std::cerr << "  " << size << " x264 " << trial.preset << " " << trial.tune << " crf "
              << trial.crf << ": " << fixed(t.fps, 1) << " frames/s\n";
  }
  std::filesystem::remove(mp4);
  rows->push_back({size, std::to_string(frames), "(render only)", "", "", "",
                   fixed(render_only.fps, 1), fixed(render_only.cpu_ms, 2), "", "", ""});
}

std::vector<std::vector<std::string>> encoder_table(const Run& run,
                                                    const render::SceneCache& cache) {
  std::vector<std::vector<std::string>> rows = {{"size", "frames", "preset", "tune", "crf",
                                                 "threads", "fps", "cpu_ms_per_frame",
                                                 "x264_cpu_ms", "MB_per_min", "ssim_y"}};
  std::vector<Trial> at_720;
  for (const char* tune : {"", "zerolatency", "animation", "stillimage"}) {
    for (const char* preset : {"ultrafast", "superfast", "veryfast"}) {
      at_720.push_back({preset, tune});
    }
  }
  for (const char* tune : {"zerolatency", ""}) {
    for (int crf : {18, 28}) at_720.push_back({"veryfast", tune, crf});
    for (int threads : {1, 2}) at_720.push_back({"veryfast", tune, 23, threads});
  }
  sweep_encoders(run, cache, 1280, 720, kSweepFrames, at_720, &rows);
  sweep_encoders(run, cache, 1920, 1080, kSweepFrames,
                 {{"ultrafast", "zerolatency"},
                  {"superfast", "zerolatency"},
                  {"veryfast", ""},
                  {"veryfast", "zerolatency"},
                  {"veryfast", "zerolatency", 23, 2}},
                 &rows);
  // The --quick frames: five stretches of 12, where a lookahead pays at every cut.
  sweep_encoders(run, cache, 1920, 1080, kQuickFrames,
                 {{"veryfast", ""}, {"veryfast", "zerolatency"}, {"superfast", ""}}, &rows);
  return rows;
}

}  // namespace

void bench_render(bool quick) {
  const int frames = quick ? kQuickFrames : kFrames;
  std::cerr << "  planning vcst-rcp on medium-balanced seed 1 and simulating\n";
  const Run run = simulated_run();
  const render::SceneCache cache = render::prepare_scene(run.scenario, run.plan, run.log);
  const render::RenderOptions defaults;
  std::vector<std::vector<std::string>> rows = {
      {"size", "mode", "msaa", "frames", "fps", "cpu_ms_per_frame", "target_fps"}};
  std::string overheads;
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{{1280, 720}, {1920, 1080}}) {
    Timing overhead;
    for (auto& row : measure(run, cache, width, height, frames, &overhead)) {
      rows.push_back(std::move(row));
    }
    overheads += (overheads.empty() ? "" : ", ") + std::to_string(width) + "x" +
                 std::to_string(height) + " " + fixed(overhead.wall_s, 2) + " s (" +
                 fixed(overhead.cpu_s, 2) + " s CPU)";
  }
  std::cout << format_table(rows);
  const char* lp_threads = std::getenv("LP_NUM_THREADS");
  std::cout << "scenario medium-balanced seed 1: " << run.scenario.fleet_size() << " robots, "
            << run.scenario.packages() << " goals, vcst-rcp, " << run.log.poses.size()
            << " pose samples, " << fixed(cache.end_time, 0) << " s simulated; replay frames "
            << "(automatic speed, " << fixed(kVideoFps, 0) << " frames/s) in " << kWindows
            << " stretches spread over the run\nH.264 via ffmpeg: x264 preset "
            << defaults.encoder.preset
            << (defaults.encoder.tune.empty() ? "" : " tune " + defaults.encoder.tune) << " crf "
            << defaults.encoder.crf << "; " << ::sysconf(_SC_NPROCESSORS_ONLN)
            << " cores, LP_NUM_THREADS " << (lp_threads != nullptr ? lp_threads : "unset")
            << "\nrender+encode leaves out what a video costs whatever its length (starting "
            << "ffmpeg, ffprobe's check): " << overheads
            << "\ntargets (render+encode): >= " << fixed(target_fps(720), 0)
            << " frames/s at 1280x720, >= " << fixed(target_fps(1080), 0)
            << " frames/s at 1920x1080\n\n";
  std::cout << format_table(breakdown(run, cache, frames)) << "\n";
  std::cerr << "  warehouse hall: " << kShelfColumns * kShelfRows << " shelves\n";
  const Run hall = warehouse_run();
  const render::SceneCache hall_cache = render::prepare_scene(hall.scenario, hall.plan, hall.log);
  std::vector<std::vector<std::string>> hall_rows = {
      {"size", "mode", "msaa", "frames", "fps", "cpu_ms_per_frame", "target_fps"}};
  Timing hall_overhead;
  for (auto& row : measure(hall, hall_cache, 1280, 720, frames, &hall_overhead)) {
    hall_rows.push_back(std::move(row));
  }
  std::cout << format_table(hall_rows) << "warehouse hall: " << hall.scenario.obstacles.size()
            << " shelves of 10 m x 2 m, 1 m aisles, " << fixed(kHallWidth, 0) << " m x "
            << fixed(kHallHeight, 0) << " m, " << kHallRobots
            << " robots driving the aisles (scenario, plan and log written in code); the map "
            << "layer is built once per replay and drawn in one batch\n\n";
  if (quick) return;
  std::cerr << "  x264 settings\n";
  std::cout << format_table(encoder_table(run, cache))
            << "x264 settings on replay frames chosen as above (300 = 10 s of video); "
            << "x264_cpu_ms = cpu_ms_per_frame minus rendering alone; ssim_y = x264's mean luma "
            << "SSIM (computing it is included)\n";
}

}  // namespace relayfleet::cli
