// The exact no-transfer oracle (tests/support/pdp_oracle.hpp) against the published optima of
// the 5- and 7-request PDPT instances computed without transfers, and its routes against the
// rules it claims to keep.

#include <catch2/catch.hpp>

#include "planner/io/pdpt.hpp"
#include "tests/support/pdp_oracle.hpp"
#include "tests/support/pdpt_data.hpp"

namespace relayfleet::testing {
namespace {

// Each package picked up once, then delivered once, by one robot, never above its capacity.
void require_valid_routes(const Scenario& s, const PdpOptimum& optimum) {
  std::vector<int> picked_by(s.packages(), -1), delivered(s.packages(), 0);
  for (int m = 0; m < s.fleet_size(); ++m) {
    int load = 0;
    for (const OracleStop& stop : optimum.routes[m]) {
      if (stop.pickup) {
        REQUIRE(picked_by[stop.package] == -1);
        picked_by[stop.package] = m;
        load += s.size_of(stop.package);
        REQUIRE(load <= s.capacity_of(m));
      } else {
        REQUIRE(picked_by[stop.package] == m);
        REQUIRE(delivered[stop.package] == 0);
        delivered[stop.package] = 1;
        load -= s.size_of(stop.package);
      }
    }
  }
  for (int k = 0; k < s.packages(); ++k) REQUIRE(delivered[k] == 1);
  CHECK(routes_distance(s, optimum.routes) == Approx(optimum.distance).epsilon(1e-12));
}

TEST_CASE("oracle: the no-transfer optimum of every 5- and 7-request PDPT instance",
          "[pdpt][oracle]") {
  const std::map<std::string, double> optima = pdpt_no_transfer_optima();
  REQUIRE(optima.size() == 42);
  for (const auto& [name, expected] : optima) {
    INFO(name);
    const io::PdptInstance inst = io::read_pdpt_instance(pdpt_dir() + "/instances/" + name);
    const PdpOptimum optimum = exact_no_transfer_optimum(inst.scenario);
    REQUIRE(optimum.feasible);
    CHECK(std::abs(optimum.distance - expected) <= 1e-6);
    require_valid_routes(inst.scenario, optimum);
  }
}

TEST_CASE("oracle: hand cases of ends, capacity and a package no robot can carry",
          "[pdpt][oracle]") {
  Scenario s;
  s.workspace = {{-10, -10}, {110, -10}, {110, 110}, {-10, 110}};
  s.has_depot = false;
  s.robots = {{0, 0}};
  s.origins = {{10, 0}, {20, 0}};
  s.goals = {{30, 0}, {40, 0}};
  s.capacity = 2;
  // Both on board at once: 0 -> 10 -> 20 -> 30 -> 40, no end.
  CHECK(exact_no_transfer_optimum(s).distance == Approx(40.0));
  // Sizes 2 and 2 with capacity 2: one at a time, 0 -> 10 -> 30 -> 20 -> 40.
  s.sizes = {2, 2};
  CHECK(exact_no_transfer_optimum(s).distance == Approx(10 + 20 + 10 + 20));
  // An end back at the start adds the drive home.
  s.ends = {Vec2{0, 0}};
  CHECK(exact_no_transfer_optimum(s).distance == Approx(60.0 + 40.0));
  // A second robot that serves nothing still drives start -> end.
  s.robots.push_back({100, 100});
  s.ends.emplace_back(Vec2{100, 0});
  s.capacities = {2, 1};
  CHECK(exact_no_transfer_optimum(s).distance == Approx(100.0 + 100.0));
  s.sizes = {3, 2};
  CHECK_FALSE(exact_no_transfer_optimum(s).feasible);
}

}  // namespace
}  // namespace relayfleet::testing
