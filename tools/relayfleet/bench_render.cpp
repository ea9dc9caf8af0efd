// relayfleet bench render: frames per second of the replay renderer, with and without encoding.

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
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

constexpr int kFrames = 300;         // frames timed per measurement
constexpr int kQuickFrames = 60;     // with --quick
constexpr double kTargetFps = 60.0;  // wanted at 1280x720
constexpr double kVideoFps = 30.0;   // frame rate written into the MP4 (does not pace encoding)

// One simulated run the renderer reads: Scenario, Plan and SimLog.
struct Run {
  Scenario scenario;
  Plan plan;
  sim::SimLog log;
};

// medium-balanced seed 1 (16 robots, 150 goals), planned with vcst-rcp and simulated.
Run simulated_run() {
  Run run;
  run.scenario = world::sample_scenario(
      io::load_world_file(share_path("worlds/medium-balanced.yaml")), 1);
  const methods::MethodInfo* m = methods::find_method("vcst-rcp");
  run.plan = methods::run_method(*m, run.scenario, methods::default_params(*m));
  run.log = sim::simulate(run.scenario, run.plan, sim::SimConfig{});
  render::check_log_matches(run.scenario, run.plan, run.log);
  return run;
}

// CPU seconds used so far by this process (all threads, llvmpipe's included) and its finished
// children (ffmpeg): on a shared machine CPU per frame is steadier than wall time.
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

// Frames/s and CPU ms per frame of `frames` frames spread evenly over the run, each built and
// drawn, and encoded into an MP4 at `mp4` when that is not empty.
std::pair<double, double> time_frames(const Run& run, const render::SceneCache& cache,
                                      const render::SceneOptions& options,
                                      render::SceneRenderer& renderer, int frames,
                                      const std::string& mp4) {
  render::Image frame;
  const double step = cache.end_time / frames;
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  if (mp4.empty()) {
    for (int f = 0; f < frames; ++f) {
      renderer.draw(build_scene(run.scenario, run.plan, run.log, cache, f * step, options), &frame);
    }
  } else {
    render::VideoWriter video(mp4, renderer.width(), renderer.height(), kVideoFps);
    for (int f = 0; f < frames; ++f) {
      renderer.draw(build_scene(run.scenario, run.plan, run.log, cache, f * step, options), &frame);
      video.write(frame);
    }
    video.finish();  // waits for ffmpeg, so its CPU time is counted
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return {frames / wall, (cpu_seconds() - c0) / frames * 1e3};
}

// Two table rows for one frame size: render only, then render + encode.
std::vector<std::vector<std::string>> measure(const Run& run, const render::SceneCache& cache,
                                              int width, int height, int frames) {
  const render::RenderOptions defaults;
  render::SceneOptions options;
  options.aspect = static_cast<double>(width) / height;
  // What a replay uses: 3 s of video behind each robot at the automatic playback speed.
  options.trail_seconds = 3.0 * render::effective_playback_speed(defaults, cache.end_time);
  render::SceneRenderer renderer(width, height, defaults.msaa);
  render::Image warm_up;  // the first frame also draws the static layers; not timed
  renderer.draw(build_scene(run.scenario, run.plan, run.log, cache, 0.0, options), &warm_up);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::filesystem::path mp4 =
      std::filesystem::temp_directory_path() /
      ("relayfleet-bench-" + std::to_string(getpid()) + "-" + size + ".mp4");
  std::vector<std::vector<std::string>> rows;
  for (const bool encode : {false, true}) {
    const auto [fps, cpu_ms] =
        time_frames(run, cache, options, renderer, frames, encode ? mp4.string() : "");
    std::string target = "-";
    if (height == 720)
      target = ">= " + fixed(kTargetFps, 0) + ": " + (fps >= kTargetFps ? "met" : "missed");
    const std::string mode = encode ? "render+encode" : "render";
    rows.push_back({size, mode, std::to_string(renderer.samples()), std::to_string(frames),
                    fixed(fps, 1), fixed(cpu_ms, 1), target});
    std::cerr << "  " << size << " " << mode << ": " << fixed(fps, 1) << " frames/s\n";
  }
  std::filesystem::remove(mp4);
  return rows;
}

}  // namespace

void bench_render(bool quick) {
  const int frames = quick ? kQuickFrames : kFrames;
  std::cerr << "  planning vcst-rcp on medium-balanced seed 1 and simulating\n";
  const Run run = simulated_run();
  const render::SceneCache cache = render::prepare_scene(run.scenario, run.plan, run.log);
  std::vector<std::vector<std::string>> rows = {
      {"size", "mode", "msaa", "frames", "fps", "cpu_ms_per_frame", "target_fps"}};
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{{1280, 720}, {1920, 1080}}) {
    for (auto& row : measure(run, cache, width, height, frames)) rows.push_back(std::move(row));
  }
  std::cout << format_table(rows);
  std::cout << "scenario medium-balanced seed 1: " << run.scenario.fleet_size() << " robots, "
            << run.scenario.packages() << " goals, vcst-rcp, " << run.log.poses.size()
            << " pose samples, " << fixed(cache.end_time, 0) << " s simulated; H.264 via ffmpeg\n"
            << "target: >= " << fixed(kTargetFps, 0) << " frames/s at 1280x720\n";
}

}  // namespace relayfleet::cli
