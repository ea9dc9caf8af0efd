// relayfleet batch BATCH.yaml -o OUT [--threads T] [--shard K/N]: a resumable study.

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "tools/relayfleet/commands.hpp"
#include "tools/study/batch.hpp"
#include "tools/study/config.hpp"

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

// A batch stopped by its environment (an output it cannot write, a folder in use) exits with
// the code of internal errors; its message says which (docs/batch.md, "Exit codes").
constexpr int kExitEnvironment = kExitInternal;

std::string shell_quoted(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                          "0123456789_./:=@%+,-") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (char ch : word) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

// The command that resumes this batch: the same program, file, folder, threads and shard.
std::string resume_command(const std::string& program, const BatchArgs& a) {
  std::string cmd =
      shell_quoted(program) + " batch " + shell_quoted(a.batch) + " -o " + shell_quoted(a.out);
  if (a.threads > 0) cmd += " --threads " + std::to_string(a.threads);
  if (a.shard != "1/1") cmd += " --shard " + shell_quoted(a.shard);
  return cmd;
}

const char* signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

// SIGINT and SIGTERM stop the batch (docs/batch.md, "Stopping a batch"). They are blocked in
// every thread (the workers start after this object) and taken by one thread with sigwait, which
// may print and lock: the first asks the batch to stop after the runs in progress, a second ends
// the process at once, between two journal rows. A signal ignored when the batch starts (SIGINT
// in a script's background job) stays ignored. Child processes (ffmpeg) inherit the blocked mask,
// so a Ctrl-C leaves a replay in progress to finish.
class SignalStop {
 public:
  SignalStop(study::BatchControl& control, std::string resume)
      : control_(control), resume_(std::move(resume)) {
    sigemptyset(&set_);
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) sigaddset(&set_, sig);
    }
    wake_ = sigismember(&set_, SIGTERM) ? SIGTERM : sigismember(&set_, SIGINT) ? SIGINT : 0;
    if (wake_ == 0) return;  // both ignored: nothing to wait for
    ::pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    thread_ = std::thread([this] { wait_for_signals(); });
  }
  ~SignalStop() {
    if (wake_ == 0) return;
    done_ = true;
    ::pthread_kill(thread_.native_handle(), wake_);  // blocked, so only sigwait sees it
    thread_.join();
  }
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  /// The first signal received, 0 when none.
  int first() const { return first_; }

 private:
  void wait_for_signals() {
    for (;;) {
      int sig = 0;
      if (::sigwait(&set_, &sig) != 0) continue;
      if (done_) return;
      const char* lead = ::isatty(STDERR_FILENO) ? "\n" : "";
      if (first_ == 0) {
        first_ = sig;
        const std::size_t running = control_.request_stop();
        const auto hold = control_.hold_journal();  // not in the middle of a progress line
        std::cerr << lead << "batch: " << signal_name(sig)
                  << " received: no new run starts; waiting for the " << running << " run"
                  << (running == 1 ? "" : "s") << " in progress to finish (" << signal_name(sig)
                  << " again stops at once)\n";
        continue;
      }
      // Whole rows only: the journal is not being written while this lock is held.
      const auto hold = control_.hold_journal();
      std::cerr << lead << "batch: " << signal_name(sig)
                << " again: stopped at once; the journal keeps every "
                << "finished run.\nbatch: resume with: " << resume_ << "\n"
                << std::flush;
      ::_exit(128 + sig);
    }
  }

  study::BatchControl& control_;
  std::string resume_;
  sigset_t set_{};
  int wake_ = 0;  // the signal that wakes the thread to end it
  std::atomic<bool> done_{false};
  std::atomic<int> first_{0};
  std::thread thread_;
};

int batch_command(const BatchArgs& a, const std::string& program) {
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
  hooks.replay = study::run_files_hook(config);
  // A write past `ulimit -f` fails with EFBIG (reported with the file's name) instead of
  // killing the process.
  ::signal(SIGXFSZ, SIG_IGN);
  const std::string resume = resume_command(program, a);
  study::BatchControl control;
  hooks.control = &control;
  study::BatchSummary s;
  int stopped_by = 0;
  try {
    const SignalStop signals(control, resume);
    s = study::run_batch(config, a.out, threads, shard, hooks);
    stopped_by = signals.first();
  } catch (const study::FolderBusyError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitEnvironment;
  } catch (const study::OutputError& e) {
    std::cerr << "error: " << e.what() << "\nbatch: stopped; the journal keeps every finished run. "
              << "Once the cause is gone (space freed, folder writable), resume with: " << resume
              << "\n";
    return kExitEnvironment;
  }
  if (s.stopped) {
    std::cerr << "batch: stopped by " << signal_name(stopped_by) << ": " << s.skipped + s.ran
              << " of " << s.runs << " runs done (" << s.ran
              << " in this invocation); results.csv holds those rows.\n"
              << "batch: resume with: " << resume << "\n";
    return 128 + stopped_by;
  }
  std::cerr << "batch: " << s.ran << " runs in " << fixed(s.wall_seconds, 1) << " s ("
            << fixed(s.wall_seconds > 0 ? static_cast<double>(s.ran) / s.wall_seconds : 0.0, 2)
            << " runs/s); " << s.skipped << " already done; results in " << a.out
            << "/results.csv\n";
  // How the runs ended, by reason kind (columns 'reason_kind' and 'check').
  std::istringstream outcome(study::batch_outcome_text(s.rows));
  for (std::string line; std::getline(outcome, line);) std::cerr << "batch: " << line << "\n";
  return s.failed_checks > 0 ? kExitCheckFailed : kExitOk;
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
  // CLI11 names the top-level app after argv[0] when it parses: the program to resume with.
  return {sub, [a, &app] {
            return batch_command(*a, app.get_name().empty() ? "relayfleet" : app.get_name());
          }};
}

}  // namespace relayfleet::cli
