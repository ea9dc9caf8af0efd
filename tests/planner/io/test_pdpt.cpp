// The PDPT reader (planner/io/pdpt.hpp): the bundled instances, the mapping of one small file,
// the errors of malformed files, and the results table.

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "planner/core/scenario.hpp"
#include "planner/io/pdpt.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/pdpt_data.hpp"

namespace relayfleet {
namespace {

using testing::input_error_of;

const std::string kSmall =
    "nr\tnv\tnt\tcapacity\n"
    "2\t2\t1\t100\n"
    "\n"
    "node\tx\ty\ta\tb\tload\n"
    "p0\t10\t20\t0\t999\t30\n"
    "p1\t40\t50\t0\t999\t70\n"
    "d0\t60\t70\t0\t999\t-30\n"
    "d1\t60\t70\t0\t999\t-70\n"
    "o0\t0\t0\t0\t999\t0\n"
    "o1\t100\t0\t0\t999\t0\n"
    "e0\t0\t100\t0\t999\t0\n"
    "e1\t100\t100\t0\t999\t0\n"
    "t0\t50\t50\t0\t999\t0\n";

TEST_CASE("pdpt: a file maps to a scenario of origins, sizes, ends and transfer points",
          "[pdpt][io]") {
  const io::PdptInstance inst = io::parse_pdpt_instance(kSmall, "dir/small.txt");
  const Scenario& s = inst.scenario;
  CHECK(inst.name == "small.txt");
  CHECK_FALSE(s.has_depot);
  REQUIRE(s.packages() == 2);
  REQUIRE(s.fleet_size() == 2);
  CHECK(s.origin_of(1) == Vec2{40, 50});
  CHECK(s.goals[0] == Vec2{60, 70});
  CHECK(s.goals[1] == Vec2{60, 70});  // coincident goals are two packages
  CHECK(s.size_of(0) == 30);
  CHECK(s.size_of(1) == 70);
  CHECK(s.robots[1] == Vec2{100, 0});
  CHECK(s.end_of(0) == Vec2{0, 100});
  CHECK(s.capacity_of(1) == 100);
  CHECK(s.speed_of(0) == 1.0);
  CHECK(s.service_time == 0.0);
  REQUIRE(s.transfer_points.size() == 1);
  CHECK(s.transfer_points[0] == Vec2{50, 50});
  // The bounding box (0, 0)-(100, 100) with a margin of 5 % of its side.
  REQUIRE(s.workspace.size() == 4);
  CHECK(s.workspace[0] == Vec2{-5, -5});
  CHECK(s.workspace[2] == Vec2{105, 105});
  CHECK(find_scenario_problems(s).empty());
}

TEST_CASE("pdpt: every bundled instance loads as a usable scenario of its class", "[pdpt][io]") {
  const auto files = testing::pdpt_instance_files();
  REQUIRE(files.size() == 168);
  for (const std::string& path : files) {
    INFO(path);
    const io::PdptInstance inst = io::read_pdpt_instance(path);
    const testing::PdptClass c = testing::pdpt_class(inst.name);
    CHECK(inst.scenario.packages() == c.requests);
    CHECK(inst.scenario.fleet_size() == c.vehicles);
    CHECK(static_cast<int>(inst.scenario.transfer_points.size()) == c.stations);
    CHECK(find_scenario_problems(inst.scenario).empty());
  }
}

TEST_CASE("pdpt: malformed files are refused at their line with what was expected", "[pdpt][io]") {
  const auto error_for = [](const std::string& from, const std::string& to) {
    std::string text = kSmall;
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return input_error_of([&] { io::parse_pdpt_instance(text, "bad.txt"); });
  };
  struct Case {
    std::string from, to;
    int line;
    std::string key, message;
  };
  const Case cases[] = {
      {"nr\tnv", "n\tnv", 1, "nr", "expected the header 'nr nv nt capacity'"},
      {"2\t2\t1\t100", "2\t2\t0\t100", 2, "nt", "handoffs anywhere"},
      {"2\t2\t1\t100", "2\tx\t1\t100", 2, "nv", "expected an integer from 1"},
      {"p1\t40\t50\t0\t999\t70", "p1\t40\tfifty\t0\t999\t70", 6, "p1", "expected a number"},
      {"p1\t40\t50\t0\t999\t70", "p1\t40\t50\t0\t99\t70", 6, "p1", "time windows are not"},
      {"p1\t40\t50\t0\t999\t70", "p1\t40\t50\t0\t999\t170", 6, "p1", "to the capacity 100"},
      {"p1\t40\t50\t0\t999\t70", "p0\t40\t50\t0\t999\t70", 6, "p0", "node appears twice"},
      {"p1\t40\t50\t0\t999\t70", "p2\t40\t50\t0\t999\t70", 6, "p2", "expected a node p0..p1"},
      {"p1\t40\t50\t0\t999\t70", "p1\t40\t50\t0\t999", 6, "p1", "expected 'node x y a b load'"},
      {"d1\t60\t70\t0\t999\t-70", "d1\t60\t70\t0\t999\t-60", 8, "d1", "expected load -70"},
      {"t0\t50\t50\t0\t999\t0", "t0\t50\t50\t0\t999\t5", 13, "t0", "expected load 0"},
      {"t0\t50\t50\t0\t999\t0\n", "", 12, "", "expected 9 node rows"},
      {"t0\t50\t50\t0\t999\t0\n", "t0\t50\t50\t0\t999\t0\nx 1\n", 14, "x",
       "expected the end of the file"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    const InputError e = error_for(c.from, c.to);
    CHECK(e.where().file == "bad.txt");
    CHECK(e.where().line == c.line);
    CHECK(e.where().key == c.key);
    CHECK_THAT(e.detail(), Catch::Contains(c.message));
  }
  CHECK_THROWS_AS(io::read_pdpt_instance("/nonexistent/x.txt"), InputError);
}

TEST_CASE("pdpt: the results table gives each instance's best published value", "[pdpt][io]") {
  const auto best = io::read_pdpt_results(testing::pdpt_results_file());
  REQUIRE(best.size() == 168);
  for (const std::string& path : testing::pdpt_instance_files()) {
    CHECK(best.count(std::filesystem::path(path).filename().string()) == 1);
  }
  // Both rows OPTIMAL.
  CHECK(best.at("PDPT-R5-K2-T1-Q100-0.txt").objective == Approx(512.7914791).margin(1e-9));
  CHECK(best.at("PDPT-R5-K2-T1-Q100-0.txt").proven);
  // One row FEASIBLE with a gap: not proven.
  const std::string text =
      "Instance\tStatus\tObjective\tGap\tTime\tModel\n"
      "# a comment\n"
      "a.txt\tFEASIBLE\t488.5\t0.2\t3600\tRais\n"
      "a.txt\tTIMEOUT\tinf\tinf\t3600\tLyu\n"
      "b.txt\tTIMEOUT\tinf\tinf\t3600\tLyu\n"
      "c.txt\tOPTIMAL\t10.5\t0\t1\tLyu\n"
      "c.txt\tFEASIBLE\t10.5\t0.1\t3600\tRais\n";
  const auto table = io::parse_pdpt_results(text, "r.tsv");
  CHECK(table.at("a.txt").objective == 488.5);
  CHECK_FALSE(table.at("a.txt").proven);
  CHECK(table.at("b.txt").objective == kUnlimited);
  CHECK_FALSE(table.at("b.txt").proven);
  CHECK(table.at("c.txt").proven);
  const InputError e = input_error_of([] {
    io::parse_pdpt_results("Instance\tStatus\tObjective\tGap\tTime\tModel\na\tDONE\t1\t0\t1\tL\n",
                           "r.tsv");
  });
  CHECK(e.where().line == 2);
  CHECK(e.where().key == "Status");
}

}  // namespace
}  // namespace relayfleet
