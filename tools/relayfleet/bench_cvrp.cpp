// relayfleet bench cvrp: the CVRP route solver against CVRPLIB best-known solutions, under time
// or iteration budgets.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/geometry/vec2.hpp"
#include "planner/cvrp/solver.hpp"
#include "planner/io/cvrplib.hpp"
#include "planner/io/text_file.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

constexpr int kSmallCustomers = 200;     // instances up to this size make the mean gap
constexpr double kTargetSmallGap = 1.0;  // %, wanted mean gap of the small instances
constexpr double kTargetLargeGap = 1.0;  // %, wanted gap of each large instance below
constexpr double kQuickSeconds = 2.0;    // s, time limit with --quick
constexpr std::uint64_t kSeed = 1;       // the solver's seed for every run
const std::vector<std::string> kLargeInstances = {"X-n502-k39", "X-n1001-k43"};
const std::string kGeneratedPrefix = "generated:";  // --data generated:N
// Reference costs of the generated instances: the best this solver found in 10 minutes (seed 1,
// `bench cvrp --data generated:N --seconds 600`, ruin and recreate; its record for N = 10000 is
// docs/figures/bench/cvrp-g10000-600s.md); a size without one shows a gap of 0.
const std::map<int, double> kGeneratedBest = {{10000, 434518.0}};
constexpr int kGeneratedDefault = 10000;  // customers of the generated instance of the default run

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

// Best-known costs by instance name from a CSV with "instance" and "bks" header columns.
std::map<std::string, double> read_bks(const std::string& path) {
  std::istringstream in(io::read_text_file(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw InputError({path, 1, 0, name}, "header must have a '" + name + "' column");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t name_col = column("instance");
  const std::size_t bks_col = column("bks");
  std::map<std::string, double> bks;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv(line);
    if (fields.size() <= std::max(name_col, bks_col)) {
      throw InputError({path, line_no, 0, ""},
                       "expected " + std::to_string(header.size()) + " fields");
    }
    const std::string& text = fields[bks_col];
    char* end = nullptr;
    const double cost = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(cost > 0.0)) {
      throw InputError({path, line_no, 0, "bks"},
                       "expected a positive best-known cost, not '" + text + "'");
    }
    bks[fields[name_col]] = cost;
  }
  return bks;
}

struct Instance {
  std::string name;  // file stem, as in bks.csv
  io::CvrplibInstance data;
  double bks = 0.0;  // best-known cost
};

// A uniform random instance: customers and depot (centre) in a 1000 x 1000 square, demands
// 1..100, capacity 1000 (about 18 customers a route), EUC_2D rounded distances as CVRPLIB's X
// set. Its reference cost is the best this solver found (kGeneratedBest), not a published one.
Instance generated_instance(int customers) {
  Instance in;
  in.name = "G-n" + std::to_string(customers);
  cvrp::CvrpProblem& p = in.data.problem;
  p.num_customers = customers;
  p.capacity = 1000;
  std::mt19937_64 rng(20261212);
  std::uniform_int_distribution<int> coordinate(0, 1000), demand(1, 100);
  p.coordinates.push_back(Vec2{500.0, 500.0});
  p.demand.push_back(0);
  for (int c = 1; c <= customers; ++c) {
    const double x = coordinate(rng), y = coordinate(rng);
    p.coordinates.push_back(Vec2{x, y});
    p.demand.push_back(demand(rng));
  }
  p.distance_fn = [points = p.coordinates](int i, int j) {
    return io::cvrplib_euc_2d(points[i], points[j]);
  };
  const auto it = kGeneratedBest.find(customers);
  in.bks = it == kGeneratedBest.end() ? 0.0 : it->second;
  return in;
}

// Every .vrp file of `dir` with at most `max_customers` customers, smallest first; `dir` may
// also be one .vrp file (its best-known cost read from bks.csv beside it) or "generated:N".
std::vector<Instance> read_instances(const std::string& dir, int max_customers) {
  if (dir.rfind(kGeneratedPrefix, 0) == 0) {
    const std::string count = dir.substr(kGeneratedPrefix.size());
    char* end = nullptr;
    const long customers = std::strtol(count.c_str(), &end, 10);
    if (end == count.c_str() || *end != '\0' || customers < 2 || customers > 100000) {
      throw InputError({dir, 0, 0, "--data"},
                       "expected generated:N with N customers in 2..100000, not '" + dir + "'");
    }
    return {generated_instance(static_cast<int>(customers))};
  }
  if (std::filesystem::path(dir).extension() == ".vrp" && std::filesystem::is_regular_file(dir)) {
    const std::filesystem::path file(dir);
    const std::string bks_path = (file.parent_path() / "bks.csv").string();
    const std::map<std::string, double> bks = read_bks(bks_path);
    Instance in;
    in.name = file.stem().string();
    in.data = io::read_cvrplib_instance(dir);
    const auto it = bks.find(in.name);
    if (it == bks.end())
      throw InputError({bks_path, 0, 0, in.name}, "no best-known cost for this instance");
    in.bks = it->second;
    return {std::move(in)};
  }
  if (!std::filesystem::is_directory(dir)) {
    throw InputError({dir, 0, 0, "--data"},
                     "expected a directory of CVRPLIB .vrp files and bks.csv");
  }
  const std::string bks_path = (std::filesystem::path(dir) / "bks.csv").string();
  const std::map<std::string, double> bks = read_bks(bks_path);
  std::vector<Instance> instances;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".vrp") continue;
    Instance in;
    in.name = entry.path().stem().string();
    in.data = io::read_cvrplib_instance(entry.path().string());
    if (in.data.problem.num_customers > max_customers) continue;
    const auto it = bks.find(in.name);
    if (it == bks.end())
      throw InputError({bks_path, 0, 0, in.name}, "no best-known cost for this instance");
    in.bks = it->second;
    instances.push_back(std::move(in));
  }
  if (instances.empty()) throw InputError({dir, 0, 0, "--data"}, "no .vrp instances to run");
  std::sort(instances.begin(), instances.end(), [](const Instance& a, const Instance& b) {
    const int na = a.data.problem.num_customers;
    const int nb = b.data.problem.num_customers;
    return na != nb ? na < nb : a.name < b.name;
  });
  return instances;
}

// "10.0 s" or "100 it".
std::string budget_label(const CvrpBudget& budget) {
  return budget.iterations > 0 ? std::to_string(budget.iterations) + " it"
                               : fixed(budget.seconds, 1) + " s";
}

// Gap (%) of one solver run under `budget`; a row with cost, gap and wall time goes to `rows`.
double solve_and_report(const Instance& in, const CvrpBudget& budget,
                        std::vector<std::vector<std::string>>* rows) {
  cvrp::CvrpParams params;
  params.seed = kSeed;
  params.time_limit_seconds = budget.seconds;
  // An iteration budget is the `cvrp` method's: stop and restart after that many iterations
  // without improvement (planner/baselines/cvrp_method.cpp).
  params.max_iterations_without_improvement = budget.iterations;
  if (budget.iterations > 0) params.restart_after = budget.iterations;
  const auto t0 = std::chrono::steady_clock::now();
  const cvrp::CvrpResult result = cvrp::solve_cvrp(in.data.problem, params);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool valid = result.status != cvrp::CvrpStatus::kInfeasible &&
                     cvrp::validate_solution(in.data.problem, result.solution).empty();
  const double gap = in.bks > 0.0 ? 100.0 * (result.solution.cost - in.bks) / in.bks : 0.0;
  rows->push_back({in.name, std::to_string(in.data.problem.num_customers), budget_label(budget),
                   fixed(result.solution.cost, 0), fixed(in.bks, 0), fixed(gap, 3),
                   std::to_string(result.iterations), fixed(wall, 2), valid ? "ok" : "INVALID"});
  std::cerr << "  " << in.name << " at " << budget_label(budget) << ": cost "
            << fixed(result.solution.cost, 0) << ", gap " << fixed(gap, 3) << " %, "
            << fixed(wall, 2) << " s\n";
  return gap;
}

std::string verdict(double gap, double target) {
  return "<= " + fixed(target, 1) + " %: " + (gap <= target ? "met" : "missed");
}

}  // namespace

void bench_cvrp(const std::vector<CvrpBudget>& budgets, const std::string& data_dir, bool quick,
                bool with_generated) {
  std::vector<CvrpBudget> runs = budgets;
  if (runs.empty()) {
    runs = quick ? std::vector<CvrpBudget>{{kQuickSeconds, 0}}
                 : std::vector<CvrpBudget>{{10.0, 0}, {60.0, 0}};
  }
  const std::vector<Instance> instances =
      read_instances(data_dir, quick ? kSmallCustomers : 1 << 30);
  std::vector<std::vector<std::string>> rows = {{"instance", "customers", "budget", "cost", "bks",
                                                 "gap_pct", "iterations", "wall_s", "check"}};
  std::vector<std::vector<std::string>> summary = {{"figure", "budget", "gap_pct", "target"}};
  std::map<std::string, double> last_gaps;  // at the largest budget
  const auto largest =
      std::max_element(runs.begin(), runs.end(), [](const CvrpBudget& a, const CvrpBudget& b) {
        return a.iterations != b.iterations ? a.iterations < b.iterations : a.seconds < b.seconds;
      });
  for (auto run = runs.begin(); run != runs.end(); ++run) {
    double small_sum = 0.0;
    int small = 0;
    for (const Instance& in : instances) {
      const double gap = solve_and_report(in, *run, &rows);
      if (in.data.problem.num_customers <= kSmallCustomers) {
        small_sum += gap;
        ++small;
      }
      if (run == largest) last_gaps[in.name] = gap;
    }
    if (small > 0) {
      const double mean = small_sum / small;
      summary.push_back({"mean of " + std::to_string(small) +
                             " with <= " + std::to_string(kSmallCustomers) + " customers",
                         budget_label(*run), fixed(mean, 3), verdict(mean, kTargetSmallGap)});
    }
  }
  if (with_generated) {
    // The generated instance at the largest budget only; its reference is not a published one.
    const Instance generated = generated_instance(kGeneratedDefault);
    last_gaps[generated.name] = solve_and_report(generated, *largest, &rows);
    summary.push_back({generated.name + " vs this code's best in 600 s", budget_label(*largest),
                       fixed(last_gaps[generated.name], 3), "(no published best known)"});
  }
  for (const std::string& name : kLargeInstances) {
    const auto it = last_gaps.find(name);
    summary.push_back({name, budget_label(*largest),
                       it == last_gaps.end() ? "not run" : fixed(it->second, 3),
                       it == last_gaps.end() ? "<= " + fixed(kTargetLargeGap, 1) + " %"
                                             : verdict(it->second, kTargetLargeGap)});
  }
  std::cout << format_table(rows) << "\n" << format_table(summary);
  std::cout << "seed " << kSeed
            << (runs.front().iterations > 0
                    ? ", stopped (and restarted) after the budget's iterations without improvement"
                    : ", stopped by the time limit only")
            << ", one thread; wall_s is each run's wall time; data " << data_dir << "\n";
}

}  // namespace relayfleet::cli
