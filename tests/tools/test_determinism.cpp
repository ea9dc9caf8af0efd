// Determinism end to end (docs/design.md "Determinism"): the same inputs give the same bytes in
// every file relayfleet writes — plans, logs, summaries, bounds, comparison and results tables —
// across repeated runs, across --threads 1 and 2, and across shard splits. Wall-clock figures
// (a plan's planner_seconds and the tables' planner time) are the only fields that may differ.

#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "planner/io/plan_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tests/support/scenarios.hpp"

namespace fs = std::filesystem;
using relayfleet::testing::drop_csv_columns;
using relayfleet::testing::read_file;
using relayfleet::testing::temp_path;

namespace {

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string bin() { return RELAYFLEET_BINARY; }

// The file's bytes with every "planner_seconds": value replaced by a mark, and for the CSV
// tables without their planner-time column.
std::string without_wall_clock(const fs::path& file) {
  const std::string text = read_file(file.string());
  if (file.extension() == ".csv") return drop_csv_columns(text, {"planner_s"});
  static const std::regex seconds("\"planner_seconds\": *[-+0-9.eE]+");
  return std::regex_replace(text, seconds, "\"planner_seconds\": WALL");
}

// Every regular file under `dir`, by path relative to it.
std::map<std::string, fs::path> files_under(const std::string& dir) {
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = e.path();
  }
  return out;
}

void check_same_files(const std::string& a, const std::string& b) {
  const auto fa = files_under(a);
  const auto fb = files_under(b);
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, _] : fa) names_a.push_back(name);
  for (const auto& [name, _] : fb) names_b.push_back(name);
  REQUIRE(names_a == names_b);
  for (const auto& [name, path] : fa) {
    INFO(name);
    CHECK(without_wall_clock(path) == without_wall_clock(fb.at(name)));
  }
}

}  // namespace

TEST_CASE("determinism: every method plans, simulates and summarises to the same bytes twice",
          "[determinism]") {
  using namespace relayfleet;
  // Without limits, and with zones, range and deadline at once.
  world::World limited = io::load_world_file(RELAYFLEET_SOURCE_DIR "/worlds/small-dense.yaml");
  limited.zones.mode = world::ZoneMode::kVoronoi;
  const std::vector<std::pair<std::string, Scenario>> scenarios = {
      {"small-dense", testing::sampled_scenarios(1, 7).front()},
      {"small-dense with zones", world::sample_scenario(limited, 7)},
  };
  sim::SimConfig config;
  config.dt = 0.25;
  for (const auto& [name, scenario] : scenarios) {
    for (const methods::MethodInfo& method : methods::all_methods()) {
      INFO(name << " / " << method.name);
      // Small route-solver budgets: the seed, not the budget, is what must repeat.
      ParamList given;
      if (methods::find_param(method, "iterations") != nullptr) given.emplace_back("iterations", 20LL);
      std::vector<methods::ParamProblem> problems;
      const methods::ParamValues params = methods::resolve_params(method, given, &problems);
      REQUIRE(problems.empty());
      std::string first_plan, first_log, first_summary;
      for (int run = 0; run < 2; ++run) {
        Plan plan = methods::run_method(method, scenario, params);
        plan.planner_seconds = 0.0;  // wall clock
        const sim::SimLog log = sim::io::stamped(sim::simulate(scenario, plan, config), scenario, plan);
        const std::string p = io::plan_to_json(plan);
        const std::string l = sim::io::log_to_jsonl(log);
        const std::string s = sim::io::summary_to_json(log.summary);
        REQUIRE(!p.empty());
        REQUIRE(!l.empty());
        if (run == 0) {
          first_plan = p;
          first_log = l;
          first_summary = s;
        } else {
          CHECK(p == first_plan);
          CHECK(l == first_log);
          CHECK(s == first_summary);
        }
      }
    }
  }
}

TEST_CASE("determinism: `run` twice writes the same files but for wall-clock times", "[e2e]") {
  const std::string dir = temp_path("determinism-run");
  fs::create_directories(dir);
  const std::string src = RELAYFLEET_SOURCE_DIR;
  std::ofstream(dir + "/run.yaml")
      << "world: " << src << "/worlds/zoned-floors.yaml\nseed: 2\n"
      << "methods: [hungarian, hungarian-batched, vcst-geo, vcst-rcp, gmm-lloyd,\n"
      << "          {method: cvrp, params: {iterations: 20}}, {method: relay, params: {iterations: 20}}]\n"
      << "sim: {dt: 0.25, trajectory_rate: 0.1}\n";
  for (const char* run : {"a", "b"}) {
    REQUIRE(sh(bin() + " run " + dir + "/run.yaml -o " + dir + "/" + run +
               " --no-render >/dev/null 2>&1") == 0);
  }
  CHECK(fs::exists(dir + "/a/relay/log.jsonl"));
  CHECK(fs::exists(dir + "/a/comparison.csv"));
  check_same_files(dir + "/a", dir + "/b");
}

TEST_CASE("determinism: a batch in one piece, again, or in two or three shards, the same table",
          "[batch][slow]") {
  const std::string dir = temp_path("determinism-shards");
  fs::create_directories(dir);
  const std::string src = RELAYFLEET_SOURCE_DIR;
  std::ofstream(dir + "/study.yaml")
      << "name: shards\nworlds:\n"
      << "  - " << src << "/worlds/tight-battery.yaml\n"
      << "  - " << src << "/worlds/deadline-rush.yaml\n"
      << "  - {path: " << src << "/worlds/small-sparse.yaml, label: sparse-voronoi, zones: voronoi}\n"
      << "methods: [hungarian-batched, vcst-rcp, {method: cvrp, params: {iterations: 20}},\n"
      << "          {method: relay, params: {iterations: 20}}]\n"
      << "trials: 3\nseed: 11\nsimulate: true\nsim: {dt: 0.5, trajectory_rate: 0.05}\n";
  auto batch = [&](const std::string& out, const std::string& flags) {
    return sh(bin() + " batch " + dir + "/study.yaml -o " + out + " " + flags + " 2>/dev/null");
  };
  REQUIRE(batch(dir + "/whole", "--threads 1") == 0);
  REQUIRE(batch(dir + "/again", "--threads 2") == 0);
  const std::string reference = drop_csv_columns(read_file(dir + "/whole/results.csv"), {"planner_seconds"});
  CHECK(std::count(reference.begin(), reference.end(), '\n') == 1 + 3 * 4 * 3);
  CHECK(drop_csv_columns(read_file(dir + "/again/results.csv"), {"planner_seconds"}) == reference);
  for (int n : {2, 3}) {
    INFO(n << " shards");
    std::string folders;
    for (int k = 1; k <= n; ++k) {
      const std::string out = dir + "/s" + std::to_string(n) + "-" + std::to_string(k);
      const std::string shard = std::to_string(k) + "/" + std::to_string(n);
      REQUIRE(batch(out, "--shard " + shard + " --threads " + (k % 2 == 0 ? "2" : "1")) == 0);
      folders += " " + out;
    }
    const std::string report = dir + "/report-" + std::to_string(n);
    REQUIRE(sh(bin() + " report" + folders + " -o " + report + " >/dev/null 2>&1") == 0);
    CHECK(drop_csv_columns(read_file(report + "/results.csv"), {"planner_seconds"}) == reference);
  }
}
