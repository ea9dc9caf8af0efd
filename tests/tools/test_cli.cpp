// End-to-end tests of the relayfleet executable, as a user runs it.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/io/scenario_json.hpp"
#include "planner/methods/registry.hpp"
#include "tests/support/scenarios.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

using relayfleet::testing::read_file;

// Runs `relayfleet ARGS` from the source tree, capturing both streams.
Result run_relayfleet(const std::string& args) {
  const std::string out = relayfleet::testing::temp_path("stdout");
  const std::string err = relayfleet::testing::temp_path("stderr");
  const std::string cmd = std::string("cd '") + RELAYFLEET_SOURCE_DIR + "' && '" +
                          RELAYFLEET_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = relayfleet::testing::temp_path(name);
  std::ofstream(path) << content;
  return path;
}

}  // namespace

TEST_CASE("sample is deterministic", "[e2e]") {
  const std::string a = relayfleet::testing::temp_path("a.json");
  const std::string b = relayfleet::testing::temp_path("b.json");
  REQUIRE(run_relayfleet("sample worlds/small-dense.yaml --seed 11 -o " + a).exit_code == 0);
  REQUIRE(run_relayfleet("sample worlds/small-dense.yaml --seed 11 -o " + b).exit_code == 0);
  CHECK(read_file(a) == read_file(b));
  CHECK_THAT(read_file(a), Contains("\"format\": \"relayfleet-scenario\""));
  const Result c = run_relayfleet("sample worlds/small-dense.yaml --seed 12");
  CHECK(c.exit_code == 0);
  CHECK(c.out != read_file(a));
}

TEST_CASE("plan, validate and bound every world for seeds 1-20", "[e2e][slow]") {
  for (const auto& world : relayfleet::testing::world_files()) {
    for (int seed = 1; seed <= 20; ++seed) {
      const std::string scen = relayfleet::testing::temp_path("s.json");
      REQUIRE(run_relayfleet("sample " + world + " --seed " + std::to_string(seed) + " -o " + scen).exit_code == 0);
      const Result bound = run_relayfleet("bound " + scen);
      REQUIRE(bound.exit_code == 0);
      const double lb = std::stod(bound.out.substr(bound.out.find("\"lower_bound\":") + 14));
      for (const std::string& method : relayfleet::methods::method_names()) {
        INFO(world << " seed " << seed << " " << method);
        const std::string plan = relayfleet::testing::temp_path("p.json");
        // The route solver's default budget is for quality; a small one keeps this sweep quick.
        const bool searches = method == "cvrp" || method == "relay" || method == "pdp";
        const std::string budget = searches ? " --set iterations=50" : "";
        REQUIRE(run_relayfleet("plan " + scen + " --method " + method + budget + " -o " + plan).exit_code == 0);
        const Result v = run_relayfleet("validate " + scen + " " + plan);
        INFO(v.out);
        REQUIRE(v.exit_code == 0);
        const std::string text = read_file(plan);
        const double d = std::stod(text.substr(text.find("\"fleet_distance\":") + 17));
        REQUIRE(d >= lb);
      }
    }
  }
}

TEST_CASE("hand-written scenario files plan and validate", "[e2e][slow]") {
  for (const auto& [name, s] : relayfleet::testing::hand_cases()) {
    INFO(name);
    const std::string scen = write_temp("hand.json", relayfleet::io::scenario_to_json(s));
    for (const std::string& method : relayfleet::methods::method_names()) {
      INFO(method);
      const std::string plan = relayfleet::testing::temp_path("p.json");
      REQUIRE(run_relayfleet("plan " + scen + " -m " + method + " -o " + plan).exit_code == 0);
      CHECK(run_relayfleet("validate " + scen + " " + plan).exit_code == 0);
    }
  }
}

TEST_CASE("a world YAML with --seed works wherever a scenario does", "[e2e]") {
  const Result b = run_relayfleet("bound worlds/small-sparse.yaml --seed 3");
  CHECK(b.exit_code == 0);
  CHECK_THAT(b.out, Contains("\"steiner\""));
  CHECK_THAT(b.out, Contains("\"capacity\""));
  CHECK_THAT(b.out, Contains("\"radial\""));
  const Result no_seed = run_relayfleet("bound worlds/small-sparse.yaml");
  CHECK(no_seed.exit_code == 2);
  CHECK_THAT(no_seed.err, Contains("--seed"));
}

TEST_CASE("bad input exits 2 and leaves no output behind", "[e2e]") {
  const std::string out = relayfleet::testing::temp_path("never.json");
  const Result unknown = run_relayfleet("plan worlds/small-dense.yaml --seed 1 -m hungarain -o " + out);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("did you mean 'hungarian'"));
  const Result param = run_relayfleet("plan worlds/small-dense.yaml --seed 1 -m hungarian --set retrun=true -o " + out);
  CHECK(param.exit_code == 2);
  CHECK_THAT(param.err, Contains("did you mean 'return'"));
  const std::string bad = write_temp("bad.yaml", "name: x\nworkspace: {rectangle: {width: 10, height: 10}}\n"
                                                 "capacity: 0\n");
  const Result world = run_relayfleet("sample " + bad + " --seed 1 -o " + out);
  CHECK(world.exit_code == 2);
  CHECK_THAT(world.err, Contains("bad.yaml:"));
  const Result missing = run_relayfleet("validate worlds/small-dense.yaml --seed 1 /nonexistent/plan.json");
  CHECK(missing.exit_code == 2);
  const Result cli = run_relayfleet("plan --no-such-flag");
  CHECK(cli.exit_code == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("validate exits 3 on a tampered plan", "[e2e]") {
  const std::string scen = relayfleet::testing::temp_path("s.json");
  const std::string plan = relayfleet::testing::temp_path("p.json");
  REQUIRE(run_relayfleet("sample worlds/small-dense.yaml --seed 2 -o " + scen).exit_code == 0);
  REQUIRE(run_relayfleet("plan " + scen + " -m hungarian -o " + plan).exit_code == 0);
  std::string text = read_file(plan);
  const auto at = text.find("\"kind\":\"deliver\"");
  REQUIRE(at != std::string::npos);
  text.replace(at, 16, "\"kind\":\"deposit\"");
  const std::string tampered = write_temp("t.json", text);
  const Result v = run_relayfleet("validate " + scen + " " + tampered);
  CHECK(v.exit_code == 3);
  CHECK_THAT(v.out, Contains("violation"));
}

TEST_CASE("run writes plans and prints the comparison", "[e2e][slow]") {
  const std::string dir = relayfleet::testing::temp_path("run");
  const Result r = run_relayfleet("run configs/default.yaml --no-render -o " + dir);  // replays: test_batch.cpp
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("fleet_distance_m"));
  CHECK_THAT(r.out, Contains("lower_bound_m"));
  for (const std::string& method : relayfleet::methods::method_names()) {
    CHECK_THAT(r.out, Contains(method));
    CHECK(fs::exists(dir + "/" + method + "/plan.json"));
  }
  CHECK(fs::exists(dir + "/scenario.json"));
  CHECK(fs::exists(dir + "/hungarian/plan.json"));
  CHECK(fs::exists(dir + "/comparison.csv"));
}

TEST_CASE("every subcommand prints help", "[e2e]") {
  for (const char* sub : {"sample", "plan", "bound", "validate", "run"}) {
    const Result r = run_relayfleet(std::string(sub) + " --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("Usage"));
  }
}

TEST_CASE("cvrplib solves an instance and prints the cost JSON", "[e2e][cvrp]") {
  const std::string vrp = std::string(RELAYFLEET_SOURCE_DIR) + "/tests/data/cvrplib/X-n101-k25.vrp";
  INFO("CVRPLIB data file missing: " << vrp << " (see tests/data/cvrplib/README.md)");
  REQUIRE(fs::exists(vrp));
  const Result r = run_relayfleet("cvrplib " + vrp + " --iterations 300 --time-limit 0 --seed 3");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("\"cost\":"));
  CHECK_THAT(r.out, Contains("\"routes\":[["));
  CHECK_THAT(r.out, Contains("\"seconds\":"));
  const double cost = std::stod(r.out.substr(r.out.find("\"cost\":") + 7));
  CHECK(cost >= 27591.0);          // never below the best known
  CHECK(cost <= 27591.0 * 1.05);   // and a strong solver is close to it even on this budget
  const std::string bad = write_temp("bad.vrp", "NAME : x\nTYPE : CVRP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : GEO\n");
  const Result b = run_relayfleet("cvrplib " + bad);
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains("bad.vrp:4"));
}

namespace {

// Two zones side by side; only the western one, with the depot, has robots.
const char* kStrandedWorld =
    "name: stranded\n"
    "workspace: {rectangle: {width: 100, height: 80}}\n"
    "depot: {position: [10, 40]}\n"
    "robots: {placement: explicit, positions: [[20, 40], [30, 40]]}\n"
    "goals: {placement: explicit, positions: [[20, 20], [70, 20], [80, 60]]}\n"
    "zones:\n"
    "  - polygon: [[0, 0], [50, 0], [50, 80], [0, 80]]\n"
    "  - polygon: [[50, 0], [100, 0], [100, 80], [50, 80]]\n"
    "capacity: 2\n"
    "speed: 1.5\n"
    "service_time: 2\n";

}  // namespace

TEST_CASE("an unknown subcommand is named, with the nearest one", "[e2e][cli]") {
  const Result typo = run_relayfleet("plna worlds/small-dense.yaml");
  CHECK(typo.exit_code == 2);
  CHECK_THAT(typo.err, Contains("unknown subcommand 'plna' (did you mean 'plan'?)"));
  CHECK_THAT(typo.err, Contains("expected one of: sample, plan, bound"));
  const Result far = run_relayfleet("foo");
  CHECK(far.exit_code == 2);
  CHECK_THAT(far.err, Contains("unknown subcommand 'foo'; expected one of:"));
}

TEST_CASE("plan --help points each method to the page of its parameters", "[e2e][cli]") {
  const Result r = run_relayfleet("plan --help");
  REQUIRE(r.exit_code == 0);
  for (const auto& m : relayfleet::methods::all_methods()) {
    INFO(m.name);
    CHECK_THAT(r.out, Contains(m.name + ": " + m.page));
    CHECK(fs::exists(fs::path(RELAYFLEET_SOURCE_DIR) / m.page));
  }
}

TEST_CASE("plan prints why a plan is infeasible, and validate names its unserved packages",
          "[e2e][cli][limits]") {
  // hungarian cannot relay: on long-haul some goals lie beyond every robot's range.
  const std::string plan = relayfleet::testing::temp_path("short.json");
  const Result p = run_relayfleet("plan worlds/long-haul.yaml --seed 1 -m hungarian -o " + plan);
  REQUIRE(p.exit_code == 3);
  CHECK_THAT(p.err, Contains("hungarian: infeasible (range), "));  // the reason's kind
  CHECK_THAT(read_file(plan), Contains("\"reason_kind\": \"range\""));
  CHECK_THAT(p.err, Contains(" unserved: "));
  CHECK_THAT(p.err, Contains("hungarian: unserved packages "));
  const Result v = run_relayfleet("validate worlds/long-haul.yaml --seed 1 " + plan);
  CHECK(v.exit_code == 0);
  CHECK_THAT(v.out, Contains("packages unserved, as the plan declares (status infeasible): "));
}

TEST_CASE("plan names the feature a method does not plan and writes an unsupported plan",
          "[e2e][cli][general]") {
  const std::string scenario = write_temp("origins.json", R"({
  "format": "relayfleet-scenario", "version": 3,
  "workspace": [[0, 0], [100, 0], [100, 100], [0, 100]], "depot": [50, 50],
  "capacity": 2, "speed": 1.5, "service_time": 2,
  "robots": [[0, 0], [10, 10]],
  "goals": [[1, 1], [9, 1], [30, 30], [40, 40]],
  "origins": [[50, 50], [50, 50], [50, 50], [12, 40]]
})");
  const std::string plan = relayfleet::testing::temp_path("unsupported.json");
  const Result p = run_relayfleet("plan " + scenario + " -m vcst-rcp -o " + plan);
  CHECK(p.exit_code == 3);
  CHECK_THAT(p.err, Contains("vcst-rcp: unsupported: vcst-rcp needs one origin for every "
                             "package: package 3 starts at (12, 40)"));
  CHECK_THAT(read_file(plan), Contains("\"status\": \"unsupported\""));
  const Result v = run_relayfleet("validate " + scenario + " " + plan);
  CHECK(v.exit_code == 0);
  CHECK_THAT(v.out, Contains("(status unsupported)"));
}

TEST_CASE("plan and sample refuse zones that no method can serve", "[e2e][limits]") {
  const std::string world = write_temp("stranded.yaml", kStrandedWorld);
  const std::string out = relayfleet::testing::temp_path("never.json");
  const Result sample = run_relayfleet("sample " + world + " --seed 1 -o " + out);
  CHECK(sample.exit_code == 2);
  CHECK_THAT(sample.err, Contains("stranded.yaml:8:5: 'zones[1]': holds goals 1, 2 but no robot"));
  const Result plan = run_relayfleet("plan " + world + " --seed 1 -m hungarian -o " + out);
  CHECK(plan.exit_code == 2);
  CHECK_THAT(plan.err, Contains("stranded.yaml:8:5: 'zones[1]': holds goals 1, 2 but no robot"));
  CHECK_FALSE(fs::exists(out));

  // The same scenario as a JSON file: refused by plan with the zone's place in that file, while
  // bound reports it as the certificate it is.
  relayfleet::Scenario s = relayfleet::testing::hand_scenario(
      relayfleet::testing::rectangle(100, 80), {10, 40}, {{20, 20}, {70, 20}, {80, 60}},
      {{20, 40}, {30, 40}}, 2);
  s.zone_kind = relayfleet::ZoneKind::kPolygons;
  s.zones = {{{{0, 0}, {50, 0}, {50, 80}, {0, 80}}, {0, 1}}, {{{50, 0}, {100, 0}, {100, 80}, {50, 80}}, {}}};
  const std::string scen = write_temp("stranded.json", relayfleet::io::scenario_to_json(s));
  const Result from_json = run_relayfleet("plan " + scen + " -m cvrp -o " + out);
  CHECK(from_json.exit_code == 2);
  CHECK_THAT(from_json.err, Contains("stranded.json:"));
  CHECK_THAT(from_json.err, Contains("'zones[1]': holds goals 1, 2 but no robot"));
  CHECK_FALSE(fs::exists(out));
  const Result bound = run_relayfleet("bound " + scen);
  CHECK(bound.exit_code == 0);
  CHECK_THAT(bound.out, Contains("\"zone_infeasibility\": [\"zones[1] holds goals 1, 2 but no robot\"]"));
  CHECK_THAT(bound.out, Contains("\"needing_handoff\": 2"));
}

TEST_CASE("bound adds the direct-reach test only for scenarios with limits", "[e2e][limits]") {
  const Result plain = run_relayfleet("bound worlds/small-sparse.yaml --seed 3");
  REQUIRE(plain.exit_code == 0);
  // The keys and their order of a scenario without limits, as before limits existed.
  std::vector<std::string> keys;
  for (std::size_t at = plain.out.find('"'); at != std::string::npos; at = plain.out.find('"', at + 1)) {
    const std::size_t end = plain.out.find('"', at + 1);
    keys.push_back(plain.out.substr(at + 1, end - at - 1));
    at = end;
  }
  CHECK(keys == std::vector<std::string>{"steiner", "capacity", "radial", "lower_bound", "emst"});

  // A 300 m range: robot 0 at the depot reaches the goals 100 m and 250 m away, not the one 350 m
  // away (robot 1, 200 m out, reaches even less).
  relayfleet::Scenario s = relayfleet::testing::hand_scenario(
      relayfleet::testing::rectangle(400, 100), {0, 50}, {{100, 50}, {350, 50}, {250, 50}},
      {{0, 50}, {200, 50}}, 2);
  s.range = {300, 300};
  const Result haul = run_relayfleet("bound " + write_temp("haul.json", relayfleet::io::scenario_to_json(s)));
  REQUIRE(haul.exit_code == 0);
  INFO(haul.out);
  CHECK(haul.out.find("\"emst\"") < haul.out.find("\"direct_reach\""));
  CHECK_THAT(haul.out, Contains("\"needing_handoff\": 1"));
  CHECK_THAT(haul.out, Contains("\"ids\": [1]"));
  CHECK_THAT(haul.out, Contains("goal 1 is 350 m from the depot; robot 0, the best placed, would need "
                                "at least 350 m of its 300 m range"));
  CHECK_THAT(haul.out, Contains("\"zone_infeasibility\": []"));
  // needed 700 m; carriable 2 * ((300 + 350 - 0) + (300 + 350 - 200)) / 2 = 1100 m.
  CHECK_THAT(haul.out, Contains("\"range_budget\": {\"needed\":700.0,\"carriable\":1100.0,"));
}

TEST_CASE("bad limit inputs exit 2 with file, line, column and key, and write nothing", "[e2e][limits]") {
  const std::string head =
      "name: w\nworkspace: {rectangle: {width: 100, height: 40}}\ndepot: {position: [5, 20]}\n"
      "robots: {placement: explicit, positions: [[10, 10], [60, 20]]}\n"
      "goals: {placement: uniform, count: 5}\ncapacity: 2\nspeed: 1.5\nservice_time: 1\n";
  struct Case {
    std::string yaml;
    std::string key;
  };
  const std::vector<Case> worlds = {
      {"range: -5\n", "'range'"},
      {"range: far\n", "'range'"},
      {"range: {min: 50, max: 10}\n", "'range.max'"},
      {"deadline: 0\n", "'deadline'"},
      {"zones: [{polygon: [[0, 0], [60, 0], [60, 40], [0, 40]]}, {polygon: [[50, 0], [100, 0], [100, 40], [50, 40]]}]\n",
       "'zones[1]"},
      {"zones: [{polygon: [[0, 0], [100, 0], [50, 10], [100, 40], [0, 40]]}]\n", "'zones[0].polygon'"},
      {"rnage: 100\n", "did you mean 'range'"},
  };
  const std::string out = relayfleet::testing::temp_path("never.json");
  for (const Case& c : worlds) {
    INFO(c.yaml);
    const std::string file = write_temp("bad-limits.yaml", head + c.yaml);
    const Result r = run_relayfleet("sample " + file + " --seed 1 -o " + out);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("bad-limits.yaml:"));
    CHECK_THAT(r.err, Contains(c.key));
    CHECK_FALSE(fs::exists(out));
  }
  // A scenario JSON: a per-robot range list of the wrong length, a misspelt key.
  const std::string good = write_temp("limits.yaml", head + "range: 500\n");
  REQUIRE(run_relayfleet("sample " + good + " --seed 1 -o " + out).exit_code == 0);
  std::string text = read_file(out);
  fs::remove(out);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& expect) {
    std::string t = text;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    const std::string plan = relayfleet::testing::temp_path("never-plan.json");
    const Result r = run_relayfleet("plan " + write_temp("bad-limits.json", t) + " -m hungarian -o " + plan);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("bad-limits.json:"));
    CHECK_THAT(r.err, Contains(expect));
    CHECK_FALSE(fs::exists(plan));
  };
  refused("\"range\": 500.0", "\"range\": [500, 600, 700]", "'range'");
  refused("\"range\": 500.0", "\"rnage\": 500.0", "did you mean 'range'");
  refused("\"range\": 500.0", "\"range\": 500.0, \"deadline\": -1", "'deadline'");
  // A misspelt key in a run config.
  const std::string config = write_temp("bad-run.yaml", "world: " + good + "\nmethods: [hungarian]\ndeadlin: 5\n");
  const Result run = run_relayfleet("run " + config + " --no-render -o " + relayfleet::testing::temp_path("never-run"));
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Contains("did you mean 'deadline'"));
}

TEST_CASE("plan --time-limit bounds every searching method and the plan records it", "[e2e][budget]") {
  const std::string scenario = relayfleet::testing::temp_path("tl.json");
  REQUIRE(run_relayfleet("sample worlds/medium-balanced.yaml --seed 2 -o " + scenario).exit_code == 0);
  const std::string plan = relayfleet::testing::temp_path("tl-plan.json");
  // A billion iterations without improvement cannot run out within 0.25 s on any machine: the
  // time limit is what stops the search.
  const Result r = run_relayfleet("plan " + scenario +
                                  " -m cvrp --set iterations=1000000000 --time-limit 0.25 -o " + plan);
  REQUIRE(r.exit_code == 0);
  const std::string text = read_file(plan);
  CHECK_THAT(text, Contains(R"("iterations":1000000000,"time_limit":0.25})"));  // the parameter
  CHECK_THAT(text, Contains(R"("budget": {"time_limit":0.25,"stopped":"time_limit"})"));
  CHECK_THAT(r.err, Contains("stopped at its 0.25 s time limit"));
  // Not a terminal: no progress line.
  CHECK_FALSE(Contains("route solver").match(r.err));
  // A method without a search takes the flag and has nothing to stop.
  const Result h = run_relayfleet("plan " + scenario + " -m hungarian --time-limit 0.25 -o " + plan);
  REQUIRE(h.exit_code == 0);
  CHECK_THAT(read_file(plan), Contains(R"("budget": {"time_limit":0.0,"stopped":"complete"})"));
  const Result bad = run_relayfleet("plan " + scenario + " -m cvrp --time-limit soon -o " + plan);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("'--time-limit'"));
  CHECK_THAT(bad.err, Contains("or auto, got soon"));
}

TEST_CASE("plan shows its progress on a terminal once the quiet time is over", "[e2e][budget]") {
  INFO("`script` (bsdutils, installed by tools/setup.sh) gives the plan a terminal");
  REQUIRE(std::system("command -v script >/dev/null 2>&1") == 0);
  const std::string scenario = relayfleet::testing::temp_path("tty.json");
  REQUIRE(run_relayfleet("sample worlds/medium-balanced.yaml --seed 3 -o " + scenario).exit_code == 0);
  const std::string plan = relayfleet::testing::temp_path("tty-plan.json");
  // RELAYFLEET_PROGRESS_AFTER=0 shows the line from the start instead of after 2 s, and a
  // billion iterations without improvement keep the search going to its 1 s time limit on any
  // machine, so the line is drawn (four times a second) while the search runs.
  // `script` runs the command with a terminal as its stdout and stderr.
  const Result r = run_relayfleet("--version >/dev/null && RELAYFLEET_PROGRESS_AFTER=0 script -qec \"'" +
                                  std::string(RELAYFLEET_BINARY) + "' plan " + scenario +
                                  " -m cvrp --set iterations=1000000000 --time-limit 1 -o " + plan +
                                  "\" /dev/null");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("cvrp: planning (route solver), best "));
  CHECK_THAT(r.out, Contains(" s left"));
  CHECK_THAT(r.out, Contains("\r\033[K"));  // redrawn in place
  CHECK_THAT(r.out, Contains("stopped at its 1 s time limit"));
}

namespace {

// `text` with the first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// `text` without its lines that contain `needle` (a file as written before a key existed).
std::string without_lines(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find(needle) == std::string::npos) out += line + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("inputs that do not belong together exit 2, naming both files", "[e2e][provenance]") {
  const std::string dir = relayfleet::testing::temp_path("provenance");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto at = [&](const std::string& name) { return dir + "/" + name; };
  const std::string world = "worlds/small-dense.yaml";
  REQUIRE(run_relayfleet("sample " + world + " --seed 1 -o " + at("s1.json")).exit_code == 0);
  REQUIRE(run_relayfleet("sample " + world + " --seed 2 -o " + at("s2.json")).exit_code == 0);
  // p1 from the world and seed, p2 from a scenario file.
  REQUIRE(
      run_relayfleet("plan " + world + " --seed 1 -m hungarian -o " + at("p1.json")).exit_code ==
      0);
  REQUIRE(run_relayfleet("plan " + at("s2.json") + " -m hungarian -o " + at("p2.json")).exit_code ==
          0);
  CHECK_THAT(read_file(at("p1.json")), Contains("\"world_file\": \"" + world + "\""));
  CHECK_THAT(read_file(at("p1.json")), Contains("\"world_seed\": 1"));
  CHECK_THAT(read_file(at("p2.json")), Contains("\"scenario_hash\": "));
  CHECK_FALSE(Contains("world_file").match(read_file(at("p2.json"))));

  auto refused = [](const Result& r, const std::string& a, const std::string& b) {
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(a));
    CHECK_THAT(r.err, Contains(b));
    CHECK_THAT(r.err, Contains("they do not belong together"));
  };
  SECTION("validate") {
    // The sampled file and the world with its seed are the same scenario.
    CHECK(run_relayfleet("validate " + at("s1.json") + " " + at("p1.json")).exit_code == 0);
    CHECK(run_relayfleet("validate " + world + " --seed 2 " + at("p2.json")).exit_code == 0);
    const Result r = run_relayfleet("validate " + at("s1.json") + " " + at("p2.json"));
    refused(r, at("p2.json") + " was planned for scenario ", " but " + at("s1.json") + " is ");
    const Result w = run_relayfleet("validate " + world + " --seed 2 " + at("p1.json"));
    refused(w, at("p1.json"), world + " (seed 2)");
    CHECK_THAT(w.err, Contains("it was planned for " + world + " with seed 1"));
    // A plan from before plans recorded their scenario is validated as it always was.
    std::string text = without_lines(without_lines(read_file(at("p1.json")), "world_"), "_hash");
    const std::string older =
        write_temp("older-plan.json", replaced(text, "\"version\": 2", "\"version\": 1"));
    CHECK(run_relayfleet("validate " + at("s1.json") + " " + older).exit_code == 0);
    CHECK(run_relayfleet("validate " + at("s2.json") + " " + older).exit_code == 3);
  }
  SECTION("sim and check") {
    REQUIRE(run_relayfleet("sim " + at("s1.json") + " " + at("p1.json") + " -o " + at("l1.jsonl") +
                           " --summary " + at("sum1.json"))
                .exit_code == 0);
    CHECK_THAT(read_file(at("sum1.json")), Contains("\"plan_hash\": "));
    const Result sim =
        run_relayfleet("sim " + at("s1.json") + " " + at("p2.json") + " -o " + at("l2.jsonl"));
    refused(sim, at("p2.json"), at("s1.json"));
    CHECK_FALSE(fs::exists(at("l2.jsonl")));
    CHECK(run_relayfleet("check " + at("p1.json") + " " + at("sum1.json")).exit_code == 0);
    const Result check = run_relayfleet("check " + at("p2.json") + " " + at("sum1.json"));
    refused(check, at("sum1.json") + " is a run of plan ", " but " + at("p2.json") + " is ");
    // A summary from before summaries recorded their plan is checked as it always was.
    const std::string old =
        write_temp("old-sum.json", replaced(without_lines(read_file(at("sum1.json")), "_hash"),
                                            "\"version\": 2", "\"version\": 1"));
    CHECK(run_relayfleet("check " + at("p1.json") + " " + old).exit_code == 0);
    CHECK(run_relayfleet("check " + at("p2.json") + " " + old).exit_code == 3);
  }
  SECTION("render") {
    REQUIRE(run_relayfleet("sim " + at("s1.json") + " " + at("p1.json") + " -o " + at("l1.jsonl"))
                .exit_code == 0);
    const std::string mp4 = at("replay.mp4");
    // The plan against the scenario first, then the log against both.
    refused(run_relayfleet("render " + at("s1.json") + " " + at("p2.json") + " " + at("l1.jsonl") +
                           " -o " + mp4),
            at("p2.json") + " was planned for scenario ", at("s1.json"));
    refused(run_relayfleet("render " + at("s2.json") + " " + at("p2.json") + " " + at("l1.jsonl") +
                           " -o " + mp4),
            at("l1.jsonl") + " is a log of scenario ", " but " + at("s2.json") + " is ");
    CHECK_FALSE(fs::exists(mp4));
  }
}

TEST_CASE("render takes a log with the scenario and plan it was made from",
          "[e2e][provenance][gl]") {
  const std::string dir = relayfleet::testing::temp_path("provenance-render");
  fs::create_directories(dir);
  const auto at = [&](const std::string& name) { return dir + "/" + name; };
  const std::string world = "worlds/small-dense.yaml --seed 1";
  REQUIRE(run_relayfleet("sample " + world + " -o " + at("s1.json")).exit_code == 0);
  REQUIRE(run_relayfleet("plan " + world + " -m hungarian -o " + at("p1.json")).exit_code == 0);
  REQUIRE(
      run_relayfleet("sim " + world + " " + at("p1.json") + " -o " + at("l1.jsonl")).exit_code ==
      0);
  // The log came from the world and seed; the scenario file sampled from them is the same one.
  const Result r = run_relayfleet("render " + at("s1.json") + " " + at("p1.json") + " " +
                                  at("l1.jsonl") + " -o " + at("r.mp4") +
                                  " --width 160 --height 96 --fps 5 --speed 200 --hold-seconds 0");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(at("r.mp4")));
}

TEST_CASE("a scenario with origins: every command takes it, and a method that does not plan it "
          "says so",
          "[e2e][cli][general]") {
  const std::string twin = R"({
  "format": "relayfleet-scenario", "version": 3,
  "workspace": [[0, 0], [100, 0], [100, 100], [0, 100]], "depot": [50, 50],
  "capacity": 2, "speed": 1.5, "service_time": 2,
  "robots": [[0, 0], [10, 10]],
  "goals": [[1, 1], [9, 1], [30, 30], [40, 40]],
  "origins": [[50, 50], [50, 50], [50, 50], [50, 50]]
})";
  // Every origin at the depot uses no feature: the same scenario as today's special case.
  const std::string special = write_temp("origins-at-depot.json", twin);
  const std::string scenario =
      write_temp("origins-away.json", replaced(twin, "[50, 50]]", "[12, 40]]"));
  // bound handles the general form: its terms for origins join the special case's.
  const Result general_bound = run_relayfleet("bound " + scenario);
  CHECK(general_bound.exit_code == 0);
  CHECK_THAT(general_bound.out, Contains("\"package\":"));
  const Result special_bound = run_relayfleet("bound " + special);
  REQUIRE(special_bound.exit_code == 0);
  CHECK_THAT(special_bound.out, !Contains("\"package\":"));

  // A plan with actions, made for the special case and with no recorded scenario hash, so that
  // only the origin tells the two scenarios apart.
  const std::string made = relayfleet::testing::temp_path("special-plan.json");
  REQUIRE(run_relayfleet("plan " + special + " -m hungarian -o " + made).exit_code == 0);
  REQUIRE_THAT(read_file(made), Contains("{\"kind\":\"deliver\""));
  const std::string plan =
      write_temp("any-plan.json", without_lines(read_file(made), "scenario_hash"));
  CHECK(run_relayfleet("validate " + special + " " + plan).exit_code == 0);
  // Checked as the general form: the depot pickup of package 3 is away from its origin.
  const Result wrong = run_relayfleet("validate " + scenario + " " + plan);
  CHECK(wrong.exit_code == 3);
  CHECK_THAT(wrong.out, Contains("wrong-origin"));
  CHECK_THAT(wrong.out, Contains("its origin is (12, 40)"));

  // The plan of the scenario itself has no action: validate still accepts it.
  const std::string unsupported = relayfleet::testing::temp_path("origins-unsupported.json");
  REQUIRE(run_relayfleet("plan " + scenario + " -m vcst-rcp -o " + unsupported).exit_code == 3);
  const Result v = run_relayfleet("validate " + scenario + " " + unsupported);
  CHECK(v.exit_code == 0);
  CHECK_THAT(v.out,
             Contains("4 of 4 packages unserved, as the plan declares (status unsupported)"));

  // The simulator runs it: nothing moves, every package stays at its origin as declared.
  const std::string log = relayfleet::testing::temp_path("origins-log.jsonl");
  fs::remove(log);
  const Result simulated = run_relayfleet("sim " + scenario + " " + unsupported + " -o " + log);
  INFO(simulated.err);
  CHECK(simulated.exit_code == 0);
  CHECK(fs::exists(log));
  // The plan of a method that plans origins goes through validate, sim and render.
  const std::string planned = relayfleet::testing::temp_path("origins-hungarian.json");
  REQUIRE(run_relayfleet("plan " + scenario + " -m hungarian -o " + planned).exit_code == 0);
  REQUIRE(run_relayfleet("validate " + scenario + " " + planned).exit_code == 0);
  const std::string planned_log = relayfleet::testing::temp_path("origins-hungarian.jsonl");
  REQUIRE(run_relayfleet("sim " + scenario + " " + planned + " -o " + planned_log).exit_code == 0);
  const std::string still = relayfleet::testing::temp_path("origins.png");
  fs::remove(still);
  const Result drawn = run_relayfleet("render " + scenario + " " + planned + " " + planned_log +
                                      " -o " + relayfleet::testing::temp_path("origins.mp4") +
                                      " --still " + still +
                                      " --width 160 --height 96 --fps 5 --speed 200 --hold-seconds 0");
  INFO(drawn.err);
  CHECK(drawn.exit_code == 0);
  CHECK(fs::exists(still));

  const std::string out = relayfleet::testing::temp_path("origins-run");
  fs::remove_all(out);
  const std::string config = write_temp(
      "origins-run.yaml", "scenario: " + scenario + "\nmethods: [hungarian, vcst-rcp]\noutput: " +
                              out + "\n");
  // run bounds, plans, validates, simulates and checks with every method: hungarian plans the
  // origins, vcst-rcp's row is unsupported (not simulated, no failure).
  const Result r = run_relayfleet("run " + config + " --no-render");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(out + "/bound.json"));
  CHECK(fs::exists(out + "/hungarian/plan.json"));
  CHECK(fs::exists(out + "/hungarian/log.jsonl"));
  CHECK_FALSE(fs::exists(out + "/vcst-rcp/log.jsonl"));
  const std::string table = read_file(out + "/comparison.csv");
  CHECK_THAT(table, Contains("\nhungarian,ok,"));
  CHECK_THAT(table, Contains(",yes,pass\n"));
  CHECK_THAT(table, Contains("\nvcst-rcp,unsupported,"));
  CHECK_THAT(r.out, Contains("vcst-rcp needs one origin for every package: package 3 starts at "
                             "(12, 40)"));
}

TEST_CASE("pdpt writes a PDPT instance as a version-3 scenario, and nothing for a bad file",
          "[e2e][pdpt]") {
  const std::string instance = "tests/data/pdpt/instances/PDPT-R5-K2-T1-Q100-0.txt";
  const std::string out = relayfleet::testing::temp_path("pdpt-r5.json");
  fs::remove(out);
  const Result r = run_relayfleet("pdpt " + instance + " -o " + out);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("5 requests, 2 vehicles, 1 transfer points"));
  const std::string json = read_file(out);
  CHECK_THAT(json, Contains("\"version\": 3"));
  for (const char* key : {"\"origins\"", "\"sizes\"", "\"ends\"", "\"transfer_points\""}) {
    CHECK_THAT(json, Contains(key));
  }
  CHECK_THAT(json, !Contains("\"depot\""));
  // The scenario reads back as the reader built it, and bound takes it.
  const relayfleet::Scenario s = relayfleet::io::load_scenario_file(out);
  CHECK(s.packages() == 5);
  CHECK(s.size_of(0) == 14);
  CHECK(s.end_of(1) == relayfleet::Vec2{90, 4});
  const Result bound = run_relayfleet("bound " + out);
  CHECK(bound.exit_code == 0);
  CHECK_THAT(bound.out, Contains("\"drives\":"));

  const std::string bad = write_temp(
      "bad-pdpt.txt", replaced(read_file(std::string(RELAYFLEET_SOURCE_DIR) + "/" + instance),
                               "p3\t87\t11\t0\t999\t74", "p3\t87\t11\t0\t999\t174"));
  const std::string not_written = relayfleet::testing::temp_path("bad-pdpt.json");
  fs::remove(not_written);
  const Result refused = run_relayfleet("pdpt " + bad + " -o " + not_written);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Contains(bad + ":8:"));
  CHECK_THAT(refused.err, Contains("expected a pickup load from 1 to the capacity 100"));
  CHECK_FALSE(fs::exists(not_written));
}

TEST_CASE("bench pdpt lists every instance of the filter with its best published value",
          "[e2e][pdpt]") {
  // Two instances, pdp and relay, two runs at a time: the rows come in instance and method
  // order whatever order the runs finish in.
  const Result r = run_relayfleet(
      "bench pdpt --filter R5-K2-T1-Q100-0 --time-limit 0.5 --threads 2 --methods pdp,relay");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("PDPT-R5-K2-T1-Q100-0.txt"));
  CHECK_THAT(r.out, Contains("512.7915"));
  CHECK_THAT(r.out, Contains("mean_gap_pct"));
  CHECK_THAT(r.out, !Contains("PDPT-R5-K2-T1-Q100-1.txt"));
  const auto pdp_row = r.out.find("5  pdp ");
  const auto relay_row = r.out.find("5  relay ");
  REQUIRE(pdp_row != std::string::npos);
  REQUIRE(relay_row != std::string::npos);
  CHECK(pdp_row < relay_row);
  const Result no_threads = run_relayfleet("bench pdpt --filter R5-K2-T1-Q100-0 --threads 0");
  CHECK(no_threads.exit_code != 0);
  CHECK_THAT(no_threads.err, Contains("--threads"));
  const Result threads_elsewhere = run_relayfleet("bench sim --threads 2");
  CHECK(threads_elsewhere.exit_code == 2);
  CHECK_THAT(threads_elsewhere.err, Contains("applies to 'bench pdpt' only"));
  const Result none = run_relayfleet("bench pdpt --filter no-such-instance");
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("no instance"));
  const Result wrong = run_relayfleet("bench sim --filter R5");
  CHECK(wrong.exit_code == 2);
  CHECK_THAT(wrong.err, Contains("applies to 'bench pdpt' only"));
}
