// relayfleet bench pdpt: each bundled PDPT instance planned by the chosen methods at a time
// limit, with the gap to the best published value (tests/data/pdpt/README.md).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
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

// The methods to run on one scenario: those asked for, else pdp when it exists, else every
// method that plans the scenario (every method, shown unsupported, when none does).
std::vector<const methods::MethodInfo*> pdpt_methods(const std::vector<std::string>& asked,
                                                     const Scenario& s) {
  std::vector<const methods::MethodInfo*> chosen;
  for (const std::string& name : asked) chosen.push_back(methods::find_method(name));
  if (!chosen.empty()) return chosen;
  if (const methods::MethodInfo* pdp = methods::find_method("pdp")) return {pdp};
  for (const methods::MethodInfo& m : methods::all_methods()) {
    if (methods::unsupported_reason(m, s).empty()) chosen.push_back(&m);
  }
  if (chosen.empty()) {
    for (const methods::MethodInfo& m : methods::all_methods()) chosen.push_back(&m);
  }
  return chosen;
}

// What the summary keeps of one method on the instances of one request count.
struct PdptTally {
  int instances = 0;
  int ok = 0;
  int proven = 0;        // ok plans of instances with a proven optimum
  double gap_sum = 0.0;  // %, over those
  int unsupported = 0;
  int not_solved = 0;  // infeasible or timeout
};

}  // namespace

void bench_pdpt(const std::vector<std::string>& method_names, const std::string& time_limit,
                const std::string& filter, const std::string& data_dir) {
  const std::vector<std::string> files = pdpt_files(data_dir, filter);
  const std::string results_file = (fs::path(data_dir) / "results-lyu-yu-2023.tsv").string();
  const std::map<std::string, io::PdptBest> best = io::read_pdpt_results(results_file);
  const ParamValue limit = time_limit_arg(time_limit);
  std::vector<std::vector<std::string>> rows = {{"instance", "requests", "method", "status",
                                                 "distance", "best_published", "gap_pct",
                                                 "proven"}};
  std::map<std::pair<std::string, int>, PdptTally> tallies;  // (method, requests)
  for (const std::string& file : files) {
    const io::PdptInstance inst = io::read_pdpt_instance(file);
    const Scenario& s = inst.scenario;
    const auto known = best.find(inst.name);
    const io::PdptBest published = known == best.end() ? io::PdptBest{} : known->second;
    for (const methods::MethodInfo* method : pdpt_methods(method_names, s)) {
      const methods::ParamValues params =
          methods::default_params(*method).with("time_limit", limit);
      const Plan plan = methods::run_method(*method, s, params);
      PdptTally& t = tallies[{method->name, s.packages()}];
      ++t.instances;
      std::string distance = "-", gap = "-";
      if (plan.status == PlanStatus::kOk && plan.unserved.empty()) {
        ++t.ok;
        distance = fixed(plan.predicted.fleet_distance, 4);
        if (published.objective < kUnlimited) {
          const double g =
              100.0 * (plan.predicted.fleet_distance - published.objective) / published.objective;
          gap = fixed(g, 2);
          if (published.proven) {
            ++t.proven;
            t.gap_sum += g;
          }
        }
      } else if (plan.status == PlanStatus::kUnsupported) {
        ++t.unsupported;
      } else {
        ++t.not_solved;
      }
      rows.push_back(
          {inst.name, std::to_string(s.packages()), method->name,
           plan.status == PlanStatus::kOk && !plan.unserved.empty() ? "unserved"
                                                                    : to_string(plan.status),
           distance, published.objective < kUnlimited ? fixed(published.objective, 4) : "-", gap,
           published.proven ? "yes" : "no"});
      std::cerr << "  " << inst.name << " " << method->name << ": " << to_string(plan.status)
                << (distance == "-" ? "" : " " + distance) << "\n";
    }
  }
  std::cout << format_table(rows) << "\n";
  std::vector<std::vector<std::string>> summary = {{"method", "requests", "instances", "ok",
                                                    "with_proven_optimum", "mean_gap_pct",
                                                    "unsupported", "infeasible"}};
  for (const auto& [key, t] : tallies) {
    summary.push_back({key.first, std::to_string(key.second), std::to_string(t.instances),
                       std::to_string(t.ok), std::to_string(t.proven),
                       t.proven > 0 ? fixed(t.gap_sum / t.proven, 2) : "-",
                       std::to_string(t.unsupported), std::to_string(t.not_solved)});
  }
  std::cout << format_table(summary);
}

}  // namespace relayfleet::cli
