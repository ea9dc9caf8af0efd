#pragma once
// Subcommands of the relayfleet executable. Each registers its options on the CLI11 app and
// returns the named function that runs it once the command line is parsed; the work itself is
// done by the libraries (the study engine in tools/study/).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "tools/study/text.hpp"

namespace relayfleet::cli {

/// Exit codes (docs/design.md §8).
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitCheckFailed = 3;

using study::fixed;
using study::format_table;
using study::format_violations;
using study::package_list;
using study::plan_problem_text;

/// A registered subcommand and what runs it; `run` returns the exit code.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_sample_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_bound_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_sim_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_cvrplib_command(CLI::App& app);
Command add_pdpt_command(CLI::App& app);

}  // namespace relayfleet::cli
