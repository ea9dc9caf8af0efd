// relayfleet bench [WHAT]: speed and memory figures (never asserted by tests).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/io/text_file.hpp"
#include "planner/methods/registry.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/options.hpp"
#include "tools/relayfleet/record.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/relayfleet/scenario_arg.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1.0;
}

// Writing 5 to clear_refs resets the peak RSS counter (Linux >= 4.0).
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

namespace {

// Uniform goals and robots in a square whose side keeps the goal density of 1,000 goals per
// square kilometre; depot at the centre; capacity 4, 1.5 m/s, 2 s service.
Scenario bench_scenario(int goals, int robots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double side) { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * side; };
  const double side = 1000.0 * std::sqrt(goals / 1000.0);
  Scenario s;
  s.workspace = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  s.depot = {side / 2, side / 2};
  for (int i = 0; i < goals; ++i) s.goals.push_back({uniform(side), uniform(side)});
  for (int i = 0; i < robots; ++i) s.robots.push_back({uniform(side), uniform(side)});
  s.capacity = 4;
  s.speed = 1.5;
  s.service_time = 2.0;
  s.world = "bench";
  s.seed = seed;
  return s;
}

// Every method at its default budget (or at `time_limit` when given) on uniform scenarios of
// each size; `goals` keeps only the sizes with that many goals.
void bench_planner(const std::vector<std::string>& only, const std::vector<int>& goals,
                   const std::string& time_limit, bool quick) {
  std::vector<std::pair<int, int>> sizes = {{200, 20}, {1000, 50}, {5000, 200}, {20000, 500}};
  if (quick) sizes.resize(2);
  if (!goals.empty()) {
    std::erase_if(sizes, [&](const auto& size) {
      return std::find(goals.begin(), goals.end(), size.first) == goals.end();
    });
    if (sizes.empty()) {
      throw InputError({"command line", 0, 0, "--goals"},
                       "expected one of 200, 1000, 5000 or 20000 goals");
    }
  }
  std::vector<std::vector<std::string>> rows = {{"goals", "robots", "method", "wall_ms",
                                                 "time_limit_s", "stopped", "peak_rss_mb",
                                                 "fleet_distance_km", "handoffs"}};
  for (const auto& [n, m] : sizes) {
    const Scenario s = bench_scenario(n, m, 1);
    for (const auto& method : methods::all_methods()) {
      if (!only.empty() && std::find(only.begin(), only.end(), method.name) == only.end()) continue;
      auto params = methods::default_params(method);
      if (!time_limit.empty()) params = params.with("time_limit", time_limit_arg(time_limit));
      reset_peak_rss();
      const auto t0 = std::chrono::steady_clock::now();
      const Plan plan = methods::run_method(method, s, params);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      rows.push_back({std::to_string(n), std::to_string(m), method.name, fixed(ms, 1),
                      plan.budget.time_limit > 0.0 ? fixed(plan.budget.time_limit, 1) : "-",
                      plan.budget.stopped, fixed(peak_rss_mb(), 1),
                      fixed(plan.predicted.fleet_distance / 1000.0, 2),
                      std::to_string(plan.predicted.handoffs)});
      std::cerr << "  " << n << " x " << m << " " << method.name << ": " << fixed(ms, 1) << " ms\n";
    }
  }
  std::cout << format_table(rows);
}

// Options that belong to one WHAT only are refused with any other.
void check_options_apply(const std::string& what, const CLI::App& sub) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> owners = {
      {"--method", {"planner", "pdpt", "paths"}},
      {"--goals", {"planner"}},
      {"--time-limit", {"planner", "pdp", "pdpt", "paths"}},
      {"--seconds", {"cvrp"}},
      {"--iterations", {"cvrp"}},
      {"--data", {"cvrp", "pdpt"}},
      {"--filter", {"pdpt"}},
      {"--threads", {"pdpt"}},
      {"--robots", {"sim"}},
      {"--large", {"pdp"}},
      {"--vs-cvrp", {"pdp"}}};
  for (const auto& [option, only_for] : owners) {
    if (std::find(only_for.begin(), only_for.end(), what) == only_for.end() &&
        sub.count(option) > 0) {
      std::string names;
      for (const std::string& w : only_for) {
        names += (names.empty() ? "'bench " : " and 'bench ") + w + "'";
      }
      throw InputError({"command line", 0, 0, option}, "applies to " + names + " only");
    }
  }
}

struct BenchArgs {
  std::string what = "planner";
  std::vector<std::string> methods;
  std::vector<int> goals;
  std::string time_limit;
  std::vector<double> seconds;
  std::vector<long long> iterations;
  std::vector<int> robots;
  std::string filter;    // pdpt: only the instances whose name contains it
  int threads = 1;       // pdpt: runs at once
  std::string data;      // default: the CVRPLIB (PDPT) instances shipped in share/relayfleet
  std::string markdown;  // a record of the figures to write there (tools/relayfleet/record.hpp)
  bool quick = false;
  bool large = false;    // pdp: also 10,000 requests x 500 robots
  bool vs_cvrp = false;  // pdp: against cvrp on the paper's worlds
};

// A stream buffer that passes everything to `out` and keeps a copy, so that the figures a bench
// prints also go to its record.
class TeeBuffer : public std::streambuf {
 public:
  explicit TeeBuffer(std::streambuf* out) : out_(out) {}
  const std::string& copy() const { return copy_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    copy_ += traits_type::to_char_type(c);
    return out_->sputc(traits_type::to_char_type(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    copy_.append(s, static_cast<std::size_t>(n));
    return out_->sputn(s, n);
  }
  int sync() override { return out_->pubsync(); }

 private:
  std::streambuf* out_;
  std::string copy_;
};

// The cvrp budgets asked for: time limits or iteration budgets, not both in one run.
std::vector<CvrpBudget> cvrp_budgets(const BenchArgs& a, const CLI::App& sub) {
  if (sub.count("--seconds") > 0 && sub.count("--iterations") > 0) {
    throw InputError({"command line", 0, 0, "--iterations"},
                     "give --seconds or --iterations, not both");
  }
  std::vector<CvrpBudget> budgets;
  for (const double s : a.seconds) budgets.push_back({s, 0});
  for (const long long k : a.iterations) budgets.push_back({0.0, k});
  return budgets;
}

void run_bench(const BenchArgs& a, const CLI::App& sub) {
  if (a.what == "machine") {
    std::cout << machine_description();
  } else if (a.what == "sim") {
    bench_sim(a.quick, a.robots);
  } else if (a.what == "render") {
    bench_render(a.quick);
  } else if (a.what == "pdp") {
    bench_pdp(a.large, a.vs_cvrp, a.time_limit);
  } else if (a.what == "cvrp") {
    bench_cvrp(cvrp_budgets(a, sub), a.data.empty() ? share_path("cvrplib") : a.data, a.quick,
               a.data.empty() && !a.quick);
  } else if (a.what == "paths") {
    bench_paths(a.methods, a.time_limit, a.quick);
  } else if (a.what == "pdpt") {
    bench_pdpt(a.methods, a.time_limit.empty() ? "5" : a.time_limit, a.filter,
               a.data.empty() ? share_path("pdpt") : a.data, a.threads);
  } else {
    bench_planner(a.methods, a.goals, a.time_limit, a.quick);
  }
}

int bench_command(const BenchArgs& a, const CLI::App& sub) {
  check_options_apply(a.what, sub);
  for (const auto& m : a.methods) {
    if (!methods::find_method(m)) {
      throw InputError({"command line", 0, 0, "--method"}, methods::unknown_method_message(m));
    }
  }
  if (a.what != "machine") {
    std::cerr << "bench " << a.what << " (" << std::thread::hardware_concurrency()
              << " cores; planner, simulator and CVRP solver use one)\n";
  }
  if (a.markdown.empty()) {
    run_bench(a, sub);
    return kExitOk;
  }
  // A path that cannot be written fails now, not after a run of minutes.
  { const io::AtomicFileWriter probe(a.markdown); }
  RecordInfo record;
  record.title = "relayfleet bench " + a.what;
  record.command_line = process_command_line();
  record.started = std::chrono::system_clock::now();
  TeeBuffer tee(std::cout.rdbuf());
  std::streambuf* const console = std::cout.rdbuf(&tee);
  try {
    run_bench(a, sub);
  } catch (...) {
    std::cout.rdbuf(console);
    throw;
  }
  std::cout.flush();
  std::cout.rdbuf(console);
  record.finished = std::chrono::system_clock::now();
  record.body = tee.copy();
  write_record(a.markdown, record);
  std::cerr << "bench " << a.what << ": record written to " << a.markdown << "\n";
  return kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "print speed and memory figures");
  sub->add_option("WHAT", a->what,
                  "what to measure: planner, sim, render, cvrp, pdp, pdpt or paths (obstacles: "
                  "the MovingAI warehouse); machine prints the description of this machine that "
                  "records carry")
      ->check(
          CLI::IsMember({"planner", "sim", "render", "cvrp", "pdp", "pdpt", "paths", "machine"}));
  sub->add_option("--method,--methods", a->methods,
                  "planner, paths: only these methods; pdpt: these methods (default pdp and "
                  "relay); repeatable or comma separated")
      ->delimiter(',');
  sub->add_option("--goals", a->goals,
                  "planner: only the sizes with this many goals (200, 1000, 5000, 20000; "
                  "repeatable)");
  sub->add_option("--time-limit", a->time_limit,
                  "planner, pdp: time limit of the methods that search instead of their "
                  "default; pdpt: per instance and method, default 5 (seconds, auto, or 0 for "
                  "none)");
  sub->add_flag("--large", a->large, "pdp: also 10,000 requests x 500 robots");
  sub->add_flag("--vs-cvrp", a->vs_cvrp,
                "pdp: instead, pdp against cvrp on the paper's seven worlds, seeds 1-3, at one "
                "time limit (--time-limit, default 5 s)");
  sub->add_option("--filter", a->filter,
                  "pdpt: only the instances whose name contains this text (R10- keeps those of "
                  "10 requests, K3 those of 3 vehicles)");
  sub->add_option("--threads", a->threads,
                  "pdpt: runs planned at once, each on a thread and clock of its own (default 1; "
                  "at most the cores, or the runs slow each other and the time limits bind "
                  "sooner)")
      ->check(CLI::Range(1, 256));
  sub->add_option("--seconds", a->seconds,
                  "cvrp: time limit per run in s (repeatable; default 10 and 60)")
      ->check(CLI::PositiveNumber & finite_non_negative());
  sub->add_option("--iterations", a->iterations,
                  "cvrp: instead of a time limit, stop after K iterations without improvement, "
                  "as the cvrp method's `iterations` (repeatable)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--robots", a->robots,
                  "sim: only these fleet sizes (repeatable; default 20, 100, 500 and 1000)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--data", a->data,
                  "cvrp: directory of CVRPLIB .vrp files and bks.csv, one .vrp file (bks.csv "
                  "beside it), or generated:N (N uniform customers; default: the bundled X "
                  "instances and generated:10000 at the largest budget); pdpt: a folder of "
                  "instances/*.txt and results-lyu-yu-2023.tsv (default: the bundled PDPT set)");
  sub->add_option("--markdown", a->markdown,
                  "also write the figures to this Markdown file (atomically), headed by the exact "
                  "command line, the date (UTC) and the machine");
  sub->add_flag("--quick", a->quick,
                "smaller runs: planner the two smallest sizes, sim 20 and 100 robots, render 60 "
                "frames, cvrp instances up to 200 customers (at 2 s unless a budget is given)");
  return {sub, [a, sub] { return bench_command(*a, *sub); }};
}

}  // namespace relayfleet::cli
