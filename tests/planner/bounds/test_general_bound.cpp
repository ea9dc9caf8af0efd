// The lower bound in the general form (docs/bounds.md): never above an exact optimum, whether
// the optimum is the no-transfer one of the test oracle on random tiny scenarios or the
// published optimum with transfers of the PDPT benchmark.

#include <catch2/catch.hpp>
#include <random>

#include "planner/bounds/lower_bound.hpp"
#include "planner/io/pdpt.hpp"
#include "tests/support/pdp_oracle.hpp"
#include "tests/support/pdpt_data.hpp"

namespace relayfleet {
namespace {

// A tiny scenario with origins, sizes, ends on some robots and a mixed fleet, or (every fourth)
// one of the special case.
Scenario random_tiny_scenario(std::mt19937_64& rng, int trial) {
  const auto coordinate = [&] { return static_cast<double>(rng() % 1001) / 10.0; };
  const auto point = [&] { return Vec2{coordinate(), coordinate()}; };
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const int packages = 1 + static_cast<int>(rng() % 6);
  const int robots = 1 + static_cast<int>(rng() % 3);
  s.depot = point();
  for (int k = 0; k < packages; ++k) s.goals.push_back(point());
  for (int m = 0; m < robots; ++m) s.robots.push_back(point());
  s.capacity = 1 + static_cast<int>(rng() % 3);
  if (trial % 4 == 0) return s;
  s.has_depot = rng() % 2 == 0;
  for (int k = 0; k < packages; ++k)
    s.origins.push_back(rng() % 5 == 0 && s.has_depot ? s.depot : point());
  int largest = 0;
  for (int m = 0; m < robots; ++m) {
    s.capacities.push_back(1 + static_cast<int>(rng() % 5));
    largest = std::max(largest, s.capacities.back());
    s.speeds.push_back(0.5 + static_cast<double>(rng() % 4));
    s.ends.push_back(rng() % 3 == 0 ? std::nullopt : std::optional(point()));
  }
  for (int k = 0; k < packages; ++k) s.sizes.push_back(1 + static_cast<int>(rng() % largest));
  if (rng() % 2 == 0) s.transfer_points = {point()};
  return s;
}

TEST_CASE("general bound: never above the exact no-transfer optimum of tiny scenarios",
          "[bounds][general]") {
  std::mt19937_64 rng(2024);
  int general = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Scenario s = random_tiny_scenario(rng, trial);
    REQUIRE(find_scenario_problems(s).empty());
    const testing::PdpOptimum optimum = testing::exact_no_transfer_optimum(s);
    REQUIRE(optimum.feasible);
    const bounds::LowerBounds b = bounds::compute_lower_bounds(s);
    general += b.general ? 1 : 0;
    INFO("trial " << trial << ": optimum " << optimum.distance << ", steiner " << b.steiner
                  << ", capacity " << b.capacity << ", radial " << b.radial << ", drives "
                  << b.drives << ", package " << b.package << ", stops " << b.stops);
    REQUIRE(b.lower_bound <= optimum.distance * (1 + 1e-12) + 1e-9);
    REQUIRE(b.lower_bound > 0.0);
  }
  CHECK(general > 250);  // most trials use the general form
}

TEST_CASE("general bound: never above the best published value of any PDPT instance",
          "[bounds][general][pdpt]") {
  const auto best = io::read_pdpt_results(testing::pdpt_results_file());
  int compared = 0;
  for (const std::string& path : testing::pdpt_instance_files()) {
    const io::PdptInstance inst = io::read_pdpt_instance(path);
    const bounds::LowerBounds b = bounds::compute_lower_bounds(inst.scenario);
    INFO(inst.name << ": bound " << b.lower_bound);
    REQUIRE(b.general);
    CHECK(b.lower_bound > 0.0);
    const io::PdptBest published = best.at(inst.name);
    if (published.objective < kUnlimited) {
      CHECK(b.lower_bound <= published.objective);
      ++compared;
    }
  }
  CHECK(compared >= 128);  // the instances with a published value (40 have none)
}

TEST_CASE("general bound: hand cases of drives, the worst package and the flow terms",
          "[bounds][general]") {
  Scenario s;
  s.workspace = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  s.has_depot = false;
  s.robots = {{0, 0}, {0, 50}};
  s.ends = {Vec2{100, 0}, Vec2{0, 50}};  // the second robot ends where it starts
  s.origins = {{10, 0}};
  s.goals = {{10, 40}};
  s.sizes = {1};
  s.capacity = 1;
  const bounds::LowerBounds b = bounds::compute_lower_bounds(s);
  CHECK(b.general);
  CHECK(b.drives == Approx(100.0));
  // Nearest start (0, 0) to the origin 10, carried 40, then to the nearest end (0, 50): 10 + 40
  // + sqrt(10^2 + 10^2).
  CHECK(b.package == Approx(50.0 + std::sqrt(200.0)));
  CHECK(b.capacity == Approx(40.0));
  // The optimum: robot 0 serves the package and drives on to its end.
  const double optimum = testing::exact_no_transfer_optimum(s).distance;
  CHECK(optimum == Approx(10.0 + 40.0 + std::sqrt(90.0 * 90.0 + 40.0 * 40.0)));
  CHECK(b.lower_bound <= optimum);
  CHECK(b.stops == 0.0);  // handoffs anywhere: no graph of stops
  // With a transfer point, the stops' MST with the starts as one node: start (0, 0) to the origin
  // 10, start (0, 50) to the goal sqrt(200), the origin to end (100, 0) 90, end (0, 50) at a
  // start 0; the far transfer point is better left out.
  s.transfer_points = {{50, 100}};
  const bounds::LowerBounds with_point = bounds::compute_lower_bounds(s);
  CHECK(with_point.stops == Approx(10.0 + std::sqrt(200.0) + 90.0));
  CHECK(with_point.lower_bound <= optimum);
}

}  // namespace
}  // namespace relayfleet
