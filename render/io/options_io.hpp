#pragma once
// The renderer's settings read from a `render:` mapping of a run or batch file. Each key's name
// and range is declared once here; the command line's flags use the same table.

#include <string>
#include <vector>

#include "planner/io/fields.hpp"
#include "render/replay.hpp"

namespace relayfleet::render::io {

/// One numeric RenderOptions field.
struct RenderNumberKey {
  const char* key;                  // as in files, e.g. "fps"
  double RenderOptions::*member;
  relayfleet::io::Range range;
  const char* doc;                  // one line for --help
};
const std::vector<RenderNumberKey>& render_number_keys();

/// Frame width and height: even pixel counts in this range (H.264 yuv420p).
inline constexpr int kMinPixels = 16;
inline constexpr int kMaxPixels = 8192;
/// Why a width or height cannot be encoded, or "" when it can.
std::string pixel_size_problem(long long pixels);

/// A `render:` section: whether run and batch write replays, and how they look.
struct RenderSettings {
  bool enabled = true;  // write replay.mp4 and still.png
  RenderOptions options;
};

/// Reads a `render:` mapping {enabled, width, height, fps, playback_speed, trail_seconds,
/// hold_seconds, msaa}; absent keys keep their defaults (docs/renderer.md).
RenderSettings render_settings_from(const relayfleet::io::Fields& f);
/// The keys of a `render:` mapping.
std::vector<std::string> render_keys();

}  // namespace relayfleet::render::io
