#pragma once
// The renderer's entry points (docs/design.md §6): an MP4 replay of a logged run, a still summary image,
// and a side-by-side comparison of several methods on one scenario. Rendering reads a Plan and a
// SimLog only, so any logged run can be replayed later. Nothing here prints: progress goes
// through a callback.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "render/video.hpp"
#include "sim/log.hpp"

namespace relayfleet::render {

/// Seconds of video an automatic playback speed aims for (motion only, before the hold).
constexpr double kAutoReplaySeconds = 40.0;
/// Seconds of video a handoff's ring pulse and link line take to fade (docs/renderer.md).
constexpr double kHandoffVideoSeconds = 1.2;

struct RenderOptions {
  int width = 1280;             // px, even for MP4
  int height = 720;             // px, even for MP4
  double fps = 30.0;            // video frames per second
  double playback_speed = 0.0;  // sim s per video s; 0 = auto: max(1, run length / 40 s)
  double trail_seconds = 0.0;   // s of sim time behind each robot; 0 = auto: 3 s of video
  double hold_seconds = 2.0;    // s of video the final frame is held
  int msaa = 0;                 // multisample anti-aliasing samples; 0 or 1 = analytic coverage
  std::string frames_dir;       // when set, every frame is also written there as PNG
  EncoderSettings encoder{};    // x264 settings of the MP4 (video.hpp)
};

/// Called after every frame: frame counts from 1 to total.
using ProgressFn = std::function<void(int frame, int total)>;

/// What the caller knows about where a log should come from; 0 / "" = not checked / unknown.
struct LogExpectations {
  std::uint64_t scenario_hash = 0;  // compared with a non-zero log.scenario_hash
  std::uint64_t plan_hash = 0;      // compared with a non-zero log.plan_hash
  std::string log_file{};           // named in error messages
  std::string scenario_file{};      // named in error messages with log_file
  std::string plan_file{};          // named in error messages with log_file
};

/// Throws InputError with a clear message when the log does not belong to this scenario and
/// plan: robot count, package count or method differ, the hashes differ, or the log refers to
/// robots, packages or relays that do not exist (pose samples of the wrong width included).
void check_log_matches(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                       const LogExpectations& expected = {});

/// Sim seconds per video second actually used for a run lasting `duration` s.
double effective_playback_speed(const RenderOptions& options, double duration);

/// Renders the whole run as an H.264 yuv420p MP4 at `mp4_path` (written atomically).
/// Throws InputError for bad options or a log that does not belong, RenderError otherwise.
void render_replay(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                   const RenderOptions& options, const std::string& mp4_path,
                   const ProgressFn& progress = {});

/// The summary image (final state, every robot's whole path, summary HUD).
Image render_summary_image(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                           const RenderOptions& options);

/// render_summary_image written as a PNG at `png_path`.
void render_still(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                  const RenderOptions& options, const std::string& png_path);

/// One method's run on the shared scenario; the pointers must stay valid during the call.
struct ComparisonEntry {
  std::string label;  // panel title, usually the method name
  const Plan* plan = nullptr;
  const sim::SimLog* log = nullptr;
};

/// Side-by-side summary panels (up to three per row), each titled with its label, fleet
/// distance and makespan; options.height is the height of one panel.
void render_comparison(const Scenario& scenario, const std::vector<ComparisonEntry>& runs,
                       const std::string& png_path, const RenderOptions& options = {});

}  // namespace relayfleet::render
