#include "render/io/options_io.hpp"

namespace relayfleet::render::io {

const std::vector<RenderNumberKey>& render_number_keys() {
  static const std::vector<RenderNumberKey> kKeys = {
      {"fps", &RenderOptions::fps, {1.0, 240.0, "frames/s"}, "video frames per second"},
      {"playback_speed", &RenderOptions::playback_speed, {0.0, 1e6, "sim s per video s"},
       "sim seconds per video second (0 = fit the run into about 40 s)"},
      {"trail_seconds", &RenderOptions::trail_seconds, {0.0, 1e6, "s"},
       "sim seconds of trail behind each robot (0 = 3 s of video)"},
      {"hold_seconds", &RenderOptions::hold_seconds, {0.0, 600.0, "s"},
       "video seconds the final frame is held"},
  };
  return kKeys;
}

std::string pixel_size_problem(long long pixels) {
  if (pixels < kMinPixels || pixels > kMaxPixels) {
    return "expected a pixel count in [" + std::to_string(kMinPixels) + ", " +
           std::to_string(kMaxPixels) + "], got " + std::to_string(pixels);
  }
  if (pixels % 2 != 0) return "expected an even number of pixels (H.264 yuv420p), got " + std::to_string(pixels);
  return "";
}

RenderSettings render_settings_from(const relayfleet::io::Fields& f) {
  RenderSettings r;
  RenderOptions& o = r.options;
  f.read("enabled", &r.enabled);
  for (const char* key : {"width", "height"}) {
    int* out = std::string(key) == "width" ? &o.width : &o.height;
    if (!f.optional(key)) continue;
    const long long n = f.integer(key);
    if (const std::string why = pixel_size_problem(n); !why.empty()) f.fail_at(key, why);
    *out = static_cast<int>(n);
  }
  for (const RenderNumberKey& k : render_number_keys()) f.read(k.key, &(o.*k.member), k.range);
  f.read("msaa", &o.msaa, 0, 16);
  return r;
}

std::vector<std::string> render_keys() {
  std::vector<std::string> keys = {"enabled", "width", "height"};
  for (const RenderNumberKey& k : render_number_keys()) keys.emplace_back(k.key);
  keys.emplace_back("msaa");
  return keys;
}

}  // namespace relayfleet::render::io
