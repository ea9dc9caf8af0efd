// relayfleet bench pdpt: each bundled PDPT instance planned by the chosen methods at a time
// limit, with the gap to the best published value (tests/data/pdpt/README.md).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <variant>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/io/pdpt.hpp"
#include "planner/methods/registry.hpp"
#include "tools/relayfleet/bench.hpp"
#include "tools/relayfleet/scenario_arg.hpp"

namespace relayfleet::cli {

namespace {

namespace fs = std::filesystem;

// The instance files of `data_dir`/instances whose name contains `filter`, sorted.
std::vector<std::string> pdpt_files(const std::string& data_dir, const std::string& filter) {
  const fs::path folder = fs::path(data_dir) / "instances";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw InputError({folder.string(), 0, 0, "--data"},
                     "expected a folder of PDPT instances (instances/*.txt beside "
                     "results-lyu-yu-2023.tsv)");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".txt" && name.find(filter) != std::string::npos) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw InputError({"command line", 0, 0, "--filter"},
                     "no instance in " + folder.string() + " has '" + filter + "' in its name");
  }
  return files;
}

// The methods to run: those asked for, else pdp and relay.
std::vector<const methods::MethodInfo*> pdpt_methods(const std::vector<std::string>& asked) {
  std::vector<const methods::MethodInfo*> chosen;
  for (const std::string& name : asked) chosen.push_back(methods::find_method(name));
  if (chosen.empty()) {
    for (const char* name : {"pdp", "relay"}) chosen.push_back(methods::find_method(name));
  }
  return chosen;
}

// A plan's gap to a published value closer than this (%) is the value itself.
constexpr double kAtOptimumPct = 0.01;

// What the summary keeps of one method on the instances of one request count (or all).
struct PdptTally {
  int instances = 0;
  int ok = 0;
  int proven = 0;          // ok plans of instances with a proven optimum
  int at_optimum = 0;      // of those, within kAtOptimumPct of it
  double gap_sum = 0.0;    // %, over the proven ones
  double gap_max = 0.0;    // %, over the proven ones
  int unproven = 0;        // ok plans of instances with a published value that is not proven
  int at_or_below = 0;     // of those, at most that value (to 1e-6 relative)
  int longer_than_pdp = 0; // instances where pdp ran and this plan is longer (by > 1e-9 m)
  int with_transfer = 0;   // ok plans with a handoff
  int unsupported = 0;
  int not_solved = 0;      // infeasible or timeout
  double seconds_sum = 0.0, seconds_max = 0.0;
};

std::vector<std::string> summary_row(const std::string& method, const std::string& requests,
                                     const PdptTally& t) {
  return {method,
          requests,
          std::to_string(t.instances),
          std::to_string(t.ok),
          std::to_string(t.at_optimum) + " / " + std::to_string(t.proven),
          t.proven > 0 ? fixed(t.gap_sum / t.proven, 3) : "-",
          t.proven > 0 ? fixed(t.gap_max, 3) : "-",
          std::to_string(t.at_or_below) + " / " + std::to_string(t.unproven),
          std::to_string(t.longer_than_pdp),
          std::to_string(t.with_transfer),
          t.instances > 0 ? fixed(t.seconds_sum / t.instances, 2) : "-",
          fixed(t.seconds_max, 2),
          std::to_string(t.unsupported),
          std::to_string(t.not_solved)};
}

// A limit in seconds lifts the iteration budgets (`iterations` at its largest), so that every
// method searches for the whole time it is given; `auto` and 0 keep them.
methods::ParamValues pdpt_params(const methods::MethodInfo& method, const ParamValue& limit) {
  methods::ParamValues params = methods::default_params(method).with("time_limit", limit);
  const auto* seconds = std::get_if<double>(&limit);
  const methods::ParamSpec* iterations = methods::find_param(method, "iterations");
  if (seconds != nullptr && *seconds > 0.0 && iterations != nullptr) {
    params = params.with("iterations", static_cast<long long>(iterations->max));
  }
  return params;
}

// Plans every (instance, method) job on `threads` threads, each run on its own clock; the
// plans in job order.
std::vector<Plan> run_pdpt_jobs(const std::vector<io::PdptInstance>& instances,
                                const std::vector<const methods::MethodInfo*>& chosen,
                                const ParamValue& limit, int threads) {
  const std::size_t jobs = instances.size() * chosen.size();
  std::vector<Plan> plans(jobs);
  std::atomic<std::size_t> next{0};
  std::mutex log;
  auto work = [&] {
    for (std::size_t j = next++; j < jobs; j = next++) {
      const io::PdptInstance& inst = instances[j / chosen.size()];
      const methods::MethodInfo& method = *chosen[j % chosen.size()];
      plans[j] = methods::run_method(method, inst.scenario, pdpt_params(method, limit));
      const std::lock_guard<std::mutex> hold(log);
      std::cerr << "  " << inst.name << " " << method.name << ": " << to_string(plans[j].status)
                << " " << fixed(plans[j].predicted.fleet_distance, 4) << "\n";
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  return plans;
}

}  // namespace

void bench_pdpt(const std::vector<std::string>& method_names, const std::string& time_limit,
                const std::string& filter, const std::string& data_dir, int threads) {
  const std::vector<std::string> files = pdpt_files(data_dir, filter);
  const std::string results_file = (fs::path(data_dir) / "results-lyu-yu-2023.tsv").string();
  const std::map<std::string, io::PdptBest> best = io::read_pdpt_results(results_file);
  const ParamValue limit = time_limit_arg(time_limit);
  std::vector<std::vector<std::string>> rows = {{"instance", "requests", "method", "status",
                                                 "distance", "best_published", "gap_pct",
                                                 "proven", "handoffs", "seconds"}};
  std::map<std::pair<std::string, int>, PdptTally> tallies;  // (method, requests)
  std::map<std::string, PdptTally> totals;                   // by method
  const std::vector<const methods::MethodInfo*> chosen = pdpt_methods(method_names);
  std::vector<io::PdptInstance> instances;
  for (const std::string& file : files) instances.push_back(io::read_pdpt_instance(file));
  const std::vector<Plan> plans = run_pdpt_jobs(instances, chosen, limit, threads);
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const io::PdptInstance& inst = instances[i];
    const Scenario& s = inst.scenario;
    const auto known = best.find(inst.name);
    const io::PdptBest published = known == best.end() ? io::PdptBest{} : known->second;
    std::map<std::string, double> distance_of;  // ok plans only
    for (std::size_t mi = 0; mi < chosen.size(); ++mi) {
      const methods::MethodInfo* method = chosen[mi];
      const Plan& plan = plans[i * chosen.size() + mi];
      PdptTally& t = tallies[{method->name, s.packages()}];
      PdptTally& all = totals[method->name];
      std::string distance = "-", gap = "-";
      for (PdptTally* x : {&t, &all}) {
        ++x->instances;
        x->seconds_sum += plan.planner_seconds;
        x->seconds_max = std::max(x->seconds_max, plan.planner_seconds);
      }
      if (plan.status == PlanStatus::kOk && plan.unserved.empty()) {
        const double d = plan.predicted.fleet_distance;
        distance_of[method->name] = d;
        distance = fixed(d, 4);
        double g = 0.0;
        if (published.objective < kUnlimited) {
          g = 100.0 * (d - published.objective) / published.objective;
          gap = fixed(g, 2);
        }
        for (PdptTally* x : {&t, &all}) {
          ++x->ok;
          x->with_transfer += plan.predicted.handoffs > 0 ? 1 : 0;
          if (published.objective >= kUnlimited) continue;
          if (published.proven) {
            ++x->proven;
            x->at_optimum += g <= kAtOptimumPct ? 1 : 0;
            x->gap_sum += g;
            x->gap_max = std::max(x->gap_max, g);
          } else {
            ++x->unproven;
            x->at_or_below += d <= published.objective * (1.0 + 1e-6) ? 1 : 0;
          }
        }
      } else {
        for (PdptTally* x : {&t, &all}) {
          ++(plan.status == PlanStatus::kUnsupported ? x->unsupported : x->not_solved);
        }
      }
      rows.push_back(
          {inst.name, std::to_string(s.packages()), method->name,
           plan.status == PlanStatus::kOk && !plan.unserved.empty() ? "unserved"
                                                                    : to_string(plan.status),
           distance, published.objective < kUnlimited ? fixed(published.objective, 4) : "-", gap,
           published.proven ? "yes" : "no", std::to_string(plan.predicted.handoffs),
           fixed(plan.planner_seconds, 2)});
    }
    // Longer than pdp's plan of the same instance (a method without an ok plan counts too).
    const auto pdp = distance_of.find("pdp");
    if (pdp == distance_of.end()) continue;
    for (const methods::MethodInfo* method : chosen) {
      if (method->name == "pdp") continue;
      const auto mine = distance_of.find(method->name);
      if (mine != distance_of.end() && mine->second <= pdp->second + 1e-9) continue;
      ++tallies[{method->name, s.packages()}].longer_than_pdp;
      ++totals[method->name].longer_than_pdp;
    }
  }
  std::cout << format_table(rows) << "\n";
  std::vector<std::vector<std::string>> summary = {
      {"method", "requests", "instances", "ok", "at_optimum", "mean_gap_pct", "max_gap_pct",
       "at_or_below_best", "longer_than_pdp", "with_transfer", "mean_s", "max_s", "unsupported",
       "infeasible"}};
  for (const auto& [key, t] : tallies) {
    summary.push_back(summary_row(key.first, std::to_string(key.second), t));
  }
  for (const auto& [method, t] : totals) summary.push_back(summary_row(method, "all", t));
  std::cout << format_table(summary);
  std::cout << "\nat_optimum: plans within " << fixed(kAtOptimumPct, 2)
            << " % of a proven optimum / ok plans of instances with one; gaps over those; "
               "at_or_below_best: plans at most the best published value / ok plans of "
               "instances whose value is not proven; longer_than_pdp: instances where the plan "
               "is longer than pdp's or not ok while pdp's is; with_transfer: ok plans with a "
               "handoff.\n";
}

}  // namespace relayfleet::cli
