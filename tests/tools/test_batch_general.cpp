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
bool plans_all(const methods::MethodInfo& method, const Scenario& scenario) {
  const std::vector<FeatureUse> uses = find_features(scenario);
  return std::all_of(uses.begin(), uses.end(), [&](const FeatureUse& u) {
    return std::find(method.features.begin(), method.features.end(), u.feature) !=
           method.features.end();
  });
}

}  // namespace

TEST_CASE("batch: the general worlds' study records unsupported rows only where methods stop",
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
    if (status == "unsupported") CHECK_FALSE(doc.root.find("reason")->text.empty());
    ++count;
  }
  CHECK(count == 2 * 7 * 3);  // worlds x methods x trials of configs/general.yaml
}
