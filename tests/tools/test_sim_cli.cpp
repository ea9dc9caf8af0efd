// `relayfleet sim` writes its log while the run goes: the same bytes as the log in memory, put in
// place only at the end, and nothing left behind when the run is stopped.

#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/io/plan_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tests/support/process.hpp"
#include "tests/support/scenarios.hpp"

namespace fs = std::filesystem;
using namespace relayfleet;

namespace {

const std::string kBin = RELAYFLEET_BINARY;
const std::string kWorld = "worlds/medium-balanced.yaml";

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The files in `dir` whose names start with `prefix`.
int files_named(const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().filename().string().rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("sim cli: the streamed log file holds the bytes of the whole log", "[cli][sim]") {
  const fs::path dir = fs::path(testing::temp_path("sim-cli"));
  fs::create_directories(dir);
  const std::string plan = (dir / "plan.json").string();
  const std::string log = (dir / "log.jsonl").string();
  REQUIRE(sh(kBin + " plan " + kWorld + " --seed 1 -m vcst-rcp -o " + plan + " 2>/dev/null") == 0);
  REQUIRE(sh(kBin + " sim " + kWorld + " --seed 1 " + plan + " -o " + log + " 2>/dev/null") == 0);
  const Scenario s = world::sample_scenario(
      io::load_world_file(std::string(RELAYFLEET_SOURCE_DIR) + "/" + kWorld), 1);
  const Plan p = io::load_plan_file(plan);
  const sim::SimLog expected = sim::io::stamped(sim::simulate(s, p, {}), s, p);
  CHECK(testing::read_file(log) == sim::io::log_to_jsonl(expected));
  CHECK(files_named(dir, "log.jsonl.tmp") == 0);
}

TEST_CASE("sim cli: SIGTERM and SIGINT leave no partial log", "[cli][sim]") {
  for (const int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    const fs::path dir = fs::path(testing::temp_path("sim-stop"));
    fs::create_directories(dir);
    const std::string plan = (dir / "plan.json").string();
    REQUIRE(sh(kBin + " plan " + kWorld + " --seed 1 -m vcst-rcp -o " + plan + " 2>/dev/null") == 0);
    // 1,000 pose samples per simulated second: tens of seconds of writing, stopped at once.
    const pid_t pid = testing::spawn({kBin, "sim", kWorld, "--seed", "1", plan, "-o",
                                      (dir / "log.jsonl").string(), "--trajectory-rate", "1000"},
                                     (dir / "err.txt").string());
    testing::wait_until([&] { return files_named(dir, "log.jsonl.tmp") == 1; });
    ::kill(pid, sig);
    CHECK(testing::wait_exit(pid) == 128 + sig);
    CHECK(files_named(dir, "log.jsonl") == 0);
  }
}
