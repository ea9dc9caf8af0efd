#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "planner/io/method_params.hpp"
#include "tests/support/errors.hpp"
#include "planner/io/yaml_doc.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

const methods::MethodInfo& cvrp() { return *methods::find_method("cvrp"); }

// The parameters as a config file's `params:` mapping gives them.
methods::ParamValues from_yaml(const std::string& mapping) {
  const io::Document doc = io::parse_yaml("params: " + mapping + "\n", "c.yaml");
  return io::read_method_params(cvrp(), doc, doc.root.find("params"), "params");
}

// The same parameters as `--set key=value` arguments.
methods::ParamValues from_set(const std::vector<std::string>& sets) {
  const io::Document doc = io::assignments_document(sets, "command line (--set)");
  return io::read_method_params(cvrp(), doc, &doc.root, "");
}

std::string error_of(const std::function<void()>& f) { return testing::input_error_of(f).detail(); }

}  // namespace

TEST_CASE("a number is a number in a config file and on the command line", "[io][params]") {
  CHECK(from_yaml("{iterations: 5e3}").get_int("iterations") == 5000);
  CHECK(from_set({"iterations=5e3"}).get_int("iterations") == 5000);
  CHECK(from_yaml("{max_makespan: 120}").get_double("max_makespan") == 120.0);
  CHECK(from_set({"max_makespan=1.2e2"}).get_double("max_makespan") == 120.0);
  CHECK(from_yaml("{return: true}").get_bool("return"));
  CHECK(from_set({"return=true"}).get_bool("return"));
  CHECK(from_yaml("{fleet: all}").get_string("fleet") == "all");
  CHECK(from_set({"fleet=all"}).get_string("fleet") == "all");
  // Defaults fill the rest, typed as declared.
  const auto defaults = from_set({});
  CHECK(defaults.get_int("iterations") == 5000);
  CHECK(defaults.get_string("fleet") == "min");
  CHECK_FALSE(defaults.get_bool("return"));
  // The last --set of a key wins.
  CHECK(from_set({"seed=3", "seed=4"}).get_int("seed") == 4);
}

TEST_CASE("a bad parameter is refused the same way from either source", "[io][params]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"iterations", "1.5"}, {"iterations", "0"},     {"iterations", "many"}, {"return", "yes"},
      {"return", "1"},       {"fleet", "some"},       {"max_makespan", "-1"}, {"time_limit", ".inf"},
  };
  for (const auto& kv : cases) {
    const std::string& key = kv.first;  // named, not a structured binding: clang 14 cannot
    const std::string& value = kv.second;  // capture those in the lambdas below
    INFO(key << " = " << value);
    const std::string yaml = error_of([&] { from_yaml("{" + key + ": " + value + "}"); });
    const std::string set = error_of([&] { from_set({key + "=" + value}); });
    CHECK(yaml == set);
    CHECK_FALSE(yaml.empty());
  }
  CHECK_THAT(error_of([&] { from_yaml("{iterations: 1.5}"); }), Contains("expected an integer"));
  CHECK_THAT(error_of([&] { from_yaml("{iterations: 0}"); }), Contains("in [1, 1000000000]"));
  // A quoted "true" in a file is a string, not a boolean.
  CHECK_THAT(error_of([&] { from_yaml("{return: \"true\"}"); }), Contains("true or false"));
  CHECK_THAT(error_of([&] { from_set({"iteratons=5"}); }), Contains("did you mean 'iterations'"));
  CHECK_THAT(error_of([&] { from_yaml("{iteratons: 5}"); }), Contains("did you mean 'iterations'"));
  CHECK_THAT(error_of([&] { from_set({"=5"}); }), Contains("expected key=value"));
  CHECK_THAT(error_of([&] { from_set({"seed"}); }), Contains("expected key=value"));
}

TEST_CASE("errors in a params mapping name the file, line and key", "[io][params]") {
  const io::Document doc = io::parse_yaml("params:\n  seed: 1\n  iterations: 2.5\n", "m.yaml");
  try {
    io::read_method_params(cvrp(), doc, doc.root.find("params"), "params");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().file == "m.yaml");
    CHECK(e.where().line == 3);
    CHECK(e.where().key == "params.iterations");
  }
}
