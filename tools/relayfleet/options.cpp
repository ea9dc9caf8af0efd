#include "tools/relayfleet/options.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "render/io/options_io.hpp"
#include "sim/io/config_io.hpp"

namespace relayfleet::cli {
namespace {

std::string flag_of(const char* key) {
  std::string flag = std::string("--") + key;
  for (char& c : flag) c = c == '_' ? '-' : c;
  return flag;
}

// The whole of `text` as a finite number, or nothing.
std::optional<double> parse_finite(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// A CLI11 validator for a number within `range`, with its unit in the message.
CLI::Validator range_check(const io::Range& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<double> parsed = parse_finite(text);
        if (!parsed) return "expected a finite number, got " + text;
        const double v = *parsed;
        if (v < range.min || v > range.max) {
          return "expected a number in [" + CLI::detail::to_string(range.min) + ", " +
                 CLI::detail::to_string(range.max) + "]" +
                 (*range.unit != '\0' ? std::string(" ") + range.unit : "") + ", got " + text;
        }
        return "";
      },
      "NUMBER");
}

}  // namespace

CLI::Validator finite_non_negative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::optional<double> v = parse_finite(text);
        if (!v || *v < 0.0) return "expected a finite number >= 0, got " + text;
        return "";
      },
      "NUMBER >= 0");
}

void add_sim_options(CLI::App* sub, sim::SimConfig* config) {
  for (const sim::io::SimNumberKey& k : sim::io::sim_number_keys()) {
    sub->add_option(flag_of(k.key), config->*k.member, k.doc)->check(range_check(k.range));
  }
  sub->add_flag("--collisions", config->collisions, "robots collide with each other");
  sub->add_flag("--fixed-steps", config->fixed_steps,
                "step Box2D every --dt even where no contact is possible (default: event to event)");
}

void add_render_options(CLI::App* sub, render::RenderOptions* options) {
  const auto pixels = CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          return render::io::pixel_size_problem(std::stoll(text));
        } catch (const std::exception&) {
          return "expected a pixel count, got " + text;
        }
      },
      "PIXELS");
  sub->add_option("--width", options->width, "frame width in pixels (even)")->check(pixels);
  sub->add_option("--height", options->height, "frame height in pixels (even)")->check(pixels);
  for (const render::io::RenderNumberKey& k : render::io::render_number_keys()) {
    std::string names = flag_of(k.key);
    if (std::string(k.key) == "playback_speed") names += ",--speed";
    sub->add_option(names, options->*k.member, k.doc)->check(range_check(k.range));
  }
  sub->add_option("--msaa", options->msaa, "multisample anti-aliasing samples, 2-16 (0 or 1: edges smoothed in the shader instead, the default)")
      ->check(CLI::Range(0, 16));
}

}  // namespace relayfleet::cli
