// relayfleet batch BATCH.yaml -o OUT [--threads T] [--shard K/N]: a resumable study.

#include <unistd.h>

#include <iostream>
#include <memory>
#include <thread>

#include "tools/relayfleet/commands.hpp"
#include "tools/study/batch.hpp"
#include "tools/study/config.hpp"
#include "tools/study/run_files.hpp"

namespace relayfleet::cli {
namespace {

std::string duration_text(double s) {
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600) return std::to_string(t / 3600) + "h" + std::to_string(t % 3600 / 60) + "m";
  if (t >= 60) return std::to_string(t / 60) + "m" + std::to_string(t % 60) + "s";
  return std::to_string(t) + "s";
}

// A bar redrawn in place on a terminal; a plain line every 10 % (or minute) otherwise.
std::function<void(const study::BatchProgress&)> progress_printer() {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto last_line = std::make_shared<double>(-1e9);
  auto last_decile = std::make_shared<std::size_t>(0);
  return [tty, last_line, last_decile](const study::BatchProgress& p) {
    const double rate = p.elapsed > 0.0 ? static_cast<double>(p.done) / p.elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(p.todo - p.done) / rate : 0.0;
    const std::string figures = std::to_string(p.done) + "/" + std::to_string(p.todo) + " runs, " +
                                fixed(rate, 2) + " runs/s, ETA " + duration_text(eta);
    if (tty) {
      const int width = 30;
      const int filled = p.todo ? static_cast<int>(width * p.done / p.todo) : width;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
                << figures << "   " << std::flush;
      if (p.done == p.todo) std::cerr << "\n";
      return;
    }
    const std::size_t decile = p.todo ? 10 * p.done / p.todo : 10;
    if (decile != *last_decile || p.elapsed - *last_line >= 60.0 || p.done == p.todo) {
      *last_decile = decile;
      *last_line = p.elapsed;
      std::cerr << "batch: " << figures << "\n";
    }
  };
}

struct BatchArgs {
  std::string batch;
  std::string out;
  int threads = 0;
  std::string shard = "1/1";
};

int batch_command(const BatchArgs& a) {
  const study::Shard shard = study::parse_shard(a.shard);
  const study::BatchConfig config = study::load_batch_config(a.batch);
  const int threads = a.threads > 0 ? a.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::cerr << "batch " << config.name << ": " << config.worlds.size() << " worlds x "
            << config.methods.size() << " methods x " << config.trials << " trials"
            << (config.simulate ? ", simulated" : "") << ", shard " << shard.index << "/"
            << shard.count << ", " << threads << " threads\n";
  study::BatchHooks hooks;
  hooks.progress = progress_printer();
  const auto& render = config.sections.render;
  hooks.replay = [&render](const study::Trial& t, const study::PipelineResult& r, const std::string& dir) {
    study::write_run_files(t.scenario, r, dir, render.enabled ? &render.options : nullptr);
  };
  const study::BatchSummary s = study::run_batch(config, a.out, threads, shard, hooks);
  std::cerr << "batch: " << s.ran << " runs in " << fixed(s.wall_seconds, 1) << " s ("
            << fixed(s.wall_seconds > 0 ? static_cast<double>(s.ran) / s.wall_seconds : 0.0, 2)
            << " runs/s); " << s.skipped << " already done; results in " << a.out
            << "/results.csv\n";
  if (s.failed_checks > 0) {
    std::cerr << "batch: " << s.failed_checks << " runs failed their check (column 'check')\n";
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "batch", "run a study: worlds x methods x trials, resumable after any interruption");
  sub->add_option("BATCH", a->batch, "batch YAML (see configs/quick.yaml)")->required();
  sub->add_option("-o,--output", a->out, "output folder (results.csv, results.jsonl, replays/)")
      ->required();
  sub->add_option("--threads", a->threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--shard", a->shard, "run only shard K of N (1-based), e.g. 3/8");
  return {sub, [a] { return batch_command(*a); }};
}

}  // namespace relayfleet::cli
