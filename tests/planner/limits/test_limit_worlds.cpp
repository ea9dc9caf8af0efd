// The shipped worlds with operating limits (worlds/zoned-floors, long-haul, tight-battery,
// deadline-rush; docs/worlds.md §4): they sample cleanly, round-trip through scenario JSON
// version 2, and show the regimes their comments claim. Run with "[figures]" to print the
// direct-reach figures docs/worlds.md quotes.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "planner/io/json_doc.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/limits/certificate.hpp"
#include "planner/limits/zones.hpp"
#include "planner/world/world.hpp"
#include "tests/support/scenarios.hpp"

namespace relayfleet::limits {
namespace {

constexpr std::uint64_t kFirstSeed = 1;
constexpr std::uint64_t kLastSeed = 20;
// m: tight-battery's robots this close to the depot are its bay.
constexpr double kBayRadius = 60.0;

std::string stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The robots within kBayRadius of the depot.
std::vector<int> bay_robots(const Scenario& s) {
  std::vector<int> bay;
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (dist(s.robots[m], s.depot) <= kBayRadius) bay.push_back(m);
  }
  return bay;
}

// The scenario with only the robots farther than kBayRadius from the depot.
Scenario without_bay(const Scenario& s) {
  Scenario far = s;
  far.robots.clear();
  far.range.clear();
  for (int m = 0; m < s.fleet_size(); ++m) {
    if (dist(s.robots[m], s.depot) <= kBayRadius) continue;
    far.robots.push_back(s.robots[m]);
    if (!s.range.empty()) far.range.push_back(s.range[m]);
  }
  return far;
}

struct Figures {
  double mean = 0.0, lo = kUnlimited, hi = -kUnlimited;  // a share over the seeds
  void add(double share, int n) {
    mean += share / n;
    lo = std::min(lo, share);
    hi = std::max(hi, share);
  }
};

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
  return buf;
}

}  // namespace

TEST_CASE("limit worlds: four ship, each with its limit", "[limits][world]") {
  std::map<std::string, world::World> worlds;
  for (const std::string& file : testing::limit_world_files())
    worlds[stem(file)] = io::load_world_file(file);
  REQUIRE(worlds.size() == 4);
  CHECK(worlds.at("zoned-floors").zones.mode == world::ZoneMode::kPolygons);
  CHECK(worlds.at("zoned-floors").zones.polygons.size() == 5);
  CHECK(worlds.at("long-haul").range.min == worlds.at("long-haul").range.max);
  CHECK(worlds.at("tight-battery").range.min < worlds.at("tight-battery").range.max);
  CHECK(worlds.at("deadline-rush").deadline < kUnlimited);
}

TEST_CASE("limit worlds: seeds 1-20 sample cleanly and round-trip through scenario JSON 2",
          "[limits][world][sampler]") {
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      INFO(file << " seed " << seed);
      const Scenario s = world::sample_scenario(w, seed);
      REQUIRE(find_scenario_problems(s).empty());
      REQUIRE(s.has_limits());
      REQUIRE(zone_infeasibility(s).empty());  // every world is servable with handoffs
      if (s.has_zones()) {
        for (const Zone& z : s.zones) {
          CHECK(z.robots.size() >= 2);  // zoned-floors: 2-4 robots per zone
          CHECK(z.robots.size() <= 4);
        }
      }
      const std::string text = io::scenario_to_json(s);
      REQUIRE_THAT(text, Catch::Contains("\"version\": 2"));
      const Scenario back = io::scenario_from_doc(io::parse_json(text, "s.json"));
      CHECK(back.zones.size() == s.zones.size());
      for (std::size_t z = 0; z < s.zones.size(); ++z) {
        CHECK(back.zones[z].polygon == s.zones[z].polygon);
        CHECK(back.zones[z].robots == s.zones[z].robots);
      }
      CHECK(back.range == s.range);
      CHECK(back.deadline == s.deadline);
      CHECK(back.goals == s.goals);
      CHECK(back.robots == s.robots);
      CHECK(io::scenario_to_json(back) == text);
    }
  }
}

TEST_CASE("limit worlds: direct-reach figures over seeds 1-20", "[limits][world][figures]") {
  const int n = static_cast<int>(kLastSeed - kFirstSeed + 1);
  std::map<std::string, Figures> figures;
  Figures bay, far_reach;
  std::map<std::string, Figures> budget;  // the fleet's range budget share, worlds with ranges
  for (const std::string& file : testing::limit_world_files()) {
    const world::World w = io::load_world_file(file);
    Figures& f = figures[stem(file)];
    for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
      const Scenario s = world::sample_scenario(w, seed);
      const LimitCertificate c = certify_limits(s);
      f.add(c.handoff_share(), n);
      if (c.has_range) budget[stem(file)].add(c.range_budget.share(), n);
      if (w.name == "tight-battery") {
        bay.add(range_budget(s, bay_robots(s)).share(), n);
        far_reach.add(certify_limits(without_bay(s)).handoff_share(), n);
      }
    }
  }
  std::cout << "direct-reach share of packages needing a handoff, seeds " << kFirstSeed << "-"
            << kLastSeed << " (mean, min, max):\n";
  for (const auto& [name, f] : figures) {
    std::cout << "  " << name << ": " << percent(f.mean) << ", " << percent(f.lo) << ", "
              << percent(f.hi) << "\n";
  }
  std::cout
      << "range budget share of the fleet (carriable / needed; below 100 % no plan exists):\n";
  for (const auto& [name, f] : budget) {
    std::cout << "  " << name << ": " << percent(f.mean) << ", " << percent(f.lo) << ", "
              << percent(f.hi) << "\n";
  }
  std::cout << "  tight-battery, the robots at the depot's bay alone: " << percent(bay.mean) << ", "
            << percent(bay.lo) << ", " << percent(bay.hi) << "\n"
            << "  tight-battery: share needing a handoff with the far robots alone: "
            << percent(far_reach.mean) << ", " << percent(far_reach.lo) << ", "
            << percent(far_reach.hi) << "\n";

  // The claims of the worlds' header comments and docs/worlds.md.
  CHECK(figures.at("zoned-floors").lo > 0.8);
  CHECK(figures.at("long-haul").lo >= 0.30);
  CHECK(figures.at("tight-battery").hi == 0.0);
  CHECK(bay.hi < 0.5);
  for (const auto& [name, f] : budget) CHECK(f.lo > 1.2);  // no world is infeasible by its ranges
  CHECK(figures.at("deadline-rush").hi == 0.0);
}

}  // namespace relayfleet::limits
