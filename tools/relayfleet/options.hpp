#pragma once
// Command-line flags for the simulator's and the renderer's settings, built from the same key
// tables the config-file readers use (sim/io/config_io.hpp, render/io/options_io.hpp), so a
// setting has one name, one range and one unit everywhere.

#include <CLI/CLI.hpp>

#include "render/replay.hpp"
#include "sim/config.hpp"

namespace relayfleet::cli {

/// --dt, --robot-radius, ... (every sim key, '_' written '-') and --collisions.
void add_sim_options(CLI::App* sub, sim::SimConfig* config);

/// --width, --height, --fps, --playback-speed (also --speed), --trail-seconds, --hold-seconds,
/// --msaa.
void add_render_options(CLI::App* sub, render::RenderOptions* options);

/// A CLI11 check for a finite number >= 0 (tolerances, time limits): NaN and infinity are refused
/// with "expected a finite number >= 0, got nan".
CLI::Validator finite_non_negative();

}  // namespace relayfleet::cli
