// The study over the worlds of the general form (configs/general.yaml, docs/worlds.md §5): it
// runs, and a row is unsupported exactly when its method does not plan a feature its scenario
// uses (MethodInfo::features), never otherwise.

#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>
#include <string>

#include "planner/io/json_doc.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/world/world.hpp"
#include "tests/support/scenarios.hpp"

namespace {

using namespace relayfleet;

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every feature `scenario` uses is one `method` plans.
// Its features cover the scenario's, and it refuses nothing else of it (cvrp: one origin).
bool plans_all(const methods::MethodInfo& method, const Scenario& scenario) {
  return methods::unsupported_reason(method, scenario).empty();
}

}  // namespace

TEST_CASE("batch: the general worlds' study: unsupported rows only where methods say so, every other plan ok and checked",
          "[batch][e2e][general]") {
  const std::string out = testing::temp_path("general");
  REQUIRE(sh(std::string(RELAYFLEET_BINARY) + " batch configs/general.yaml -o " + out +
             " 2>/dev/null") == 0);
  std::istringstream rows(testing::read_file(out + "/results.jsonl"));
  int count = 0;
  for (std::string line; std::getline(rows, line);) {
    const io::Document doc = io::parse_json(line, "results.jsonl");
    const std::string world = doc.root.find("world")->text;
    const std::string method_name = doc.root.find("method_name")->text;
    const std::string status = doc.root.find("status")->text;
    const auto seed = static_cast<std::uint64_t>(doc.root.find("seed")->number);
    INFO(world << " seed " << seed << " " << method_name << ": " << status);
    const methods::MethodInfo* method = methods::find_method(method_name);
    REQUIRE(method != nullptr);
    const Scenario s = world::sample_scenario(
        io::load_world_file(RELAYFLEET_SOURCE_DIR "/worlds/" + world + ".yaml"), seed);
    CHECK((status == "unsupported") == !plans_all(*method, s));
    if (status == "unsupported") {
      CHECK_FALSE(doc.root.find("reason")->text.empty());
    } else {
      // Every plan of a method that plans the world is valid, delivers every package in the
      // simulator with no violation, and passes its check.
      CHECK(status == "ok");
      CHECK(doc.root.find("plan_violations")->number == 0);
      CHECK(doc.root.find("violations")->number == 0);
      CHECK(doc.root.find("delivered")->number == doc.root.find("packages")->number);
      CHECK(doc.root.find("check")->text == "pass");
    }
    ++count;
  }
  CHECK(count == 2 * 8 * 3);  // worlds x methods x trials of configs/general.yaml
}
