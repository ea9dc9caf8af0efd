#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "planner/io/yaml_doc.hpp"
#include "sim/io/config_io.hpp"
#include "tests/support/errors.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

sim::SimConfig read_sim(const std::string& yaml) {
  const io::Document doc = io::parse_yaml(yaml, "c.yaml");
  return sim::io::sim_config_from(io::Fields(doc, doc.root, "sim", sim::io::sim_config_keys()));
}

std::string error_of(const std::string& yaml) {
  return testing::input_error_of([&] { read_sim(yaml); }).what();
}

}  // namespace

TEST_CASE("sim settings: absent keys keep defaults, given ones are checked", "[sim][io][config]") {
  const sim::SimConfig defaults;
  const sim::SimConfig c = read_sim("dt: 0.25\ncollisions: true\n");
  CHECK(c.dt == 0.25);
  CHECK(c.collisions);
  CHECK(c.robot_radius == defaults.robot_radius);
  CHECK(c.trajectory_rate == defaults.trajectory_rate);
  CHECK_THAT(error_of("dt: 0\n"), Contains("c.yaml:1:5: 'sim.dt': expected a number in [0.0001, 10] (s)") ||
                                      Contains("'sim.dt': expected a number in [1e-04, 10] (s)"));
  CHECK_THAT(error_of("trajectory_rate: -1\n"), Contains("(Hz)"));
  CHECK_THAT(error_of("dt: fast\n"), Contains("'sim.dt'"));
  CHECK_THAT(error_of("tdt: 0.1\n"), Contains("did you mean 'dt'"));
  CHECK_THAT(error_of("collisions: 1\n"), Contains("'sim.collisions'"));
  // Every key the table declares is read (one place for names and ranges).
  for (const auto& k : sim::io::sim_number_keys()) {
    INFO(k.key);
    const double value = k.range.min > 0 ? k.range.min : 0.5 * (k.range.min + std::min(k.range.max, 1.0));
    const sim::SimConfig r = read_sim(std::string(k.key) + ": " + std::to_string(value) + "\n");
    CHECK(r.*k.member == Approx(value));
  }
}

TEST_CASE("a log's config must hold every key", "[sim][io][config]") {
  const io::Document doc = io::parse_yaml("dt: 0.1\n", "log.jsonl");
  const io::Fields f(doc, doc.root, "config", sim::io::sim_config_keys());
  CHECK_THROWS_WITH(sim::io::logged_sim_config_from(f), Contains("missing required key"));
}

TEST_CASE("check settings: tolerances in [0, 10]", "[sim][io][config]") {
  auto read = [](const std::string& yaml) {
    const io::Document doc = io::parse_yaml(yaml, "c.yaml");
    return sim::io::check_tolerances_from(io::Fields(doc, doc.root, "check", sim::io::check_keys()));
  };
  const sim::CheckTolerances t = read("tol_distance: 0.02\ntol_makespan: 0.05\n");
  CHECK(t.fleet_distance == 0.02);
  CHECK(t.robot_distance == 0.02);
  REQUIRE(t.makespan.has_value());
  CHECK(*t.makespan == 0.05);
  // Absent: the default 1% (a plan whose times are a lie fails its run).
  REQUIRE(read("tol_distance: 0.02\n").makespan.has_value());
  CHECK(*read("tol_distance: 0.02\n").makespan == 0.01);
  CHECK_THROWS_WITH(read("tol_distance: -1\n"), Contains("'check.tol_distance'"));
  CHECK_THROWS_WITH(read("tol_distanse: 0.1\n"), Contains("did you mean 'tol_distance'"));
}
