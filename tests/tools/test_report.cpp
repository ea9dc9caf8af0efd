// The report script's sections for operating limits and the relay planner, on hand-made results
// tables whose figures are worked out by hand; and `relayfleet report --require-checks`.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/support/scenarios.hpp"
#include "tests/tools/report_support.hpp"
#include "tools/study/results.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

using relayfleet::study::ResultRow;
using relayfleet::testing::num;
using relayfleet::testing::read_file;
using relayfleet::testing::read_table;
using relayfleet::testing::report_on;

int sh(const std::string& cmd) { return relayfleet::testing::sh_in_source(cmd); }

// One run of world "w" (report_row).
ResultRow row(int trial, const std::string& method, const std::string& status, double distance,
              int delivered, double range_use, const std::string& check = "pass") {
  return relayfleet::testing::report_row("w", trial, method, status, distance, delivered, range_use,
                                         check);
}

// The hand-made study. cvrp: ok, infeasible, ok, infeasible, delivering 4, 1, 4, 3 of 4
// packages (delivered share (1 + 0.25 + 1 + 0.75) / 4 = 0.75), range use 0.5, 1.2, 0.7, 0.9
// (mean 0.825, largest 1.2, over ok plans 0.6). relay: status ok, 90, 80, 60, 100 m against
// cvrp's 100, 50, 80, 120 m, but its check fails in trial 3, so its plan there is not ok; both
// ok in trials 0 and 2, with reductions 0.1 and 0.25.
std::vector<ResultRow> limits_rows() {
  std::vector<ResultRow> rows;
  const double hb[] = {120, 100, 90, 130}, cv[] = {100, 50, 80, 120}, rl[] = {90, 80, 60, 100};
  const bool cv_ok[] = {true, false, true, false};
  const int cv_delivered[] = {4, 1, 4, 3};
  const double cv_use[] = {0.5, 1.2, 0.7, 0.9};
  for (int t = 0; t < 4; ++t) {
    rows.push_back(row(t, "hungarian-batched", "ok", hb[t], 4, 0.0));
    rows.push_back(
        row(t, "cvrp", cv_ok[t] ? "ok" : "infeasible", cv[t], cv_delivered[t], cv_use[t]));
    rows.push_back(row(t, "relay", "ok", rl[t], 4, 0.8, t == 3 ? "fail" : "pass"));
  }
  return rows;
}

std::vector<ResultRow> plain_rows() {
  std::vector<ResultRow> rows;
  for (int t = 0; t < 3; ++t) {
    rows.push_back(row(t, "hungarian", "ok", 200.0 + t, 4, 0.0));
    rows.push_back(row(t, "cvrp", "ok", 100.0 + 2 * t, 4, 0.0));
  }
  return rows;
}

}  // namespace

TEST_CASE(
    "report: delivered share, plans not ok, range use and relay comparisons of a hand-made "
    "table",
    "[report]") {
  const std::string out = report_on("report-limits", limits_rows());
  const auto lim = read_table(out + "/limits.csv", 2);
  const auto& cvrp = lim.at("w/cvrp");
  CHECK(num(cvrp, "n") == 4);
  CHECK(num(cvrp, "ok") == 2);
  CHECK(num(cvrp, "not_ok") == 2);
  CHECK(num(cvrp, "delivered_share_mean") == Approx(0.75));
  CHECK(num(cvrp, "range_use_mean") == Approx(0.825));
  CHECK(num(cvrp, "range_use_max") == Approx(1.2));
  CHECK(num(cvrp, "ok_range_use_mean") == Approx(0.6));
  CHECK(num(cvrp, "ok_fleet_distance_mean") == Approx(0.09));  // km, trials 0 and 2
  CHECK(num(lim.at("w/relay"), "delivered_share_mean") == Approx(1.0));
  CHECK(lim.at("w/hungarian-batched").at("range_use_mean") == "nan");  // no range in use

  const std::string md = read_file(out + "/report.md");
  CHECK_THAT(md, Contains("| cvrp | 4 | 2 | 2 | infeasible (range) 2, not all delivered 2 | 0.750 | "
                          "0.825 / 1.200 | 0.600 | 0.09 ± 0.01 |"));
  CHECK_THAT(md, Contains("| relay | 4 | 3 | 1 | failed check 1 | 1.000 |"));
  CHECK_THAT(md,
             Contains("![Fleet distance versus makespan: w](figures/distance_vs_makespan_w.png)"));
  CHECK(fs::exists(out + "/figures/distance_vs_makespan_w.svg"));
  // The relay's failed check in trial 3 is counted, as a failure of a plan whose status is ok.
  CHECK_THAT(md, Contains("**1 of 12 runs failed their check**"));
  CHECK_THAT(md, Contains("| relay | 4 | 4 | 1 | 1 | 0 |"));
  // The baselines' reductions pair only trials where both plans are ok.
  const auto sum = read_table(out + "/summary.csv", 2);
  CHECK(num(sum.at("w/relay"), "reduction_vs_cvrp") == Approx(0.175));

  // Relay against each method over the trials where both plans are ok.
  const auto rel = read_table(out + "/relay.csv", 3);
  REQUIRE(rel.size() == 2);  // against hungarian-batched and cvrp
  const auto& vs_cvrp = rel.at("w/relay/cvrp");
  CHECK(num(vs_cvrp, "both_ok") == 2);
  CHECK(num(vs_cvrp, "only_relay_ok") == 1);  // trial 1; in trial 3 neither is ok
  CHECK(num(vs_cvrp, "only_method_ok") == 0);
  CHECK(num(vs_cvrp, "reduction") == Approx(0.175));  // mean of 1 - 90/100 and 1 - 60/80
  // 95 % t interval on two pairs: 0.175 -/+ t(0.975, 1) * std(0.1, 0.25) / sqrt(2).
  CHECK(num(vs_cvrp, "ci_low") == Approx(0.175 - 12.7062047 * 0.075).epsilon(1e-4));
  CHECK(num(vs_cvrp, "ci_high") == Approx(0.175 + 12.7062047 * 0.075).epsilon(1e-4));
  // Paired t-test on the distances: differences -10 and -20 m, t = -3 with 1 degree of freedom.
  CHECK(num(vs_cvrp, "p_t") == Approx(0.204833).epsilon(1e-4));
  const auto& vs_hb = rel.at("w/relay/hungarian-batched");
  CHECK(num(vs_hb, "both_ok") == 3);  // not trial 3, where relay failed its check
  CHECK(num(vs_hb, "reduction") == Approx((1 - 90.0 / 120 + 1 - 80.0 / 100 + 1 - 60.0 / 90) / 3));
  CHECK_THAT(md, Contains("| cvrp | 2 | 1 | 0 | +17.5% (-77.8 to 112.8 %) |"));
}

TEST_CASE("report: a study without limits or relay has none of their sections", "[report]") {
  const std::string out = report_on("report-plain", plain_rows());
  const std::string md = read_file(out + "/report.md");
  CHECK_THAT(md, !Contains("Operating limits"));
  CHECK_THAT(md, !Contains("## Checks"));
  CHECK_THAT(md, !Contains("Relay planner"));
  CHECK_FALSE(fs::exists(out + "/limits.csv"));
  CHECK_FALSE(fs::exists(out + "/relay.csv"));
  CHECK_FALSE(fs::exists(out + "/figures/distance_vs_makespan_w.png"));
  CHECK(fs::exists(out + "/figures/distance_vs_makespan.png"));
}

TEST_CASE("report: --require-checks exits 3 after writing the report when a run failed",
          "[report][e2e][slow]") {
  const std::string dir = relayfleet::testing::temp_path("report-require");
  fs::remove_all(dir);
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/out/batch.json")
      << R"({"format": "relayfleet-batch", "version": 1, "name": "t", "trials": 4, "seed": 1,)"
      << R"( "simulate": true, "worlds": ["w"], "methods": [)"
      << R"({"label": "hungarian-batched", "method": "hungarian-batched", "params": {}},)"
      << R"( {"label": "cvrp", "method": "cvrp", "params": {}},)"
      << R"( {"label": "relay", "method": "relay", "params": {}}]})";
  std::vector<ResultRow> rows = limits_rows();
  auto write_journal = [&] {
    std::ofstream journal(dir + "/out/results.jsonl");
    for (const auto& r : rows) journal << relayfleet::study::row_to_jsonl(r);
  };
  write_journal();
  const std::string bin = RELAYFLEET_BINARY;
  const std::string cmd = bin + " report " + dir + "/out -o " + dir + "/report";
  CHECK(sh(cmd + " >/dev/null 2>&1") == 0);
  REQUIRE(sh(cmd + " --require-checks >/dev/null 2>" + dir + "/err.txt") == 3);
  CHECK_THAT(read_file(dir + "/err.txt"), Contains("1 of 12 runs failed their check"));
  CHECK(fs::exists(dir + "/report/report.md"));
  rows.back().check = "pass";
  rows.back().gap = (rows.back().fleet_distance - 40.0) / 40.0;  // ok now, so it has a gap
  write_journal();
  CHECK(sh(cmd + " --require-checks >/dev/null 2>&1") == 0);
  // A run whose method does not plan the scenario has nothing to simulate: not a shortfall.
  ResultRow unsupported = rows.front();
  unsupported.trial = 4;
  unsupported.status = "unsupported";
  unsupported.simulated = false;
  unsupported.check = "";
  rows.push_back(unsupported);
  write_journal();
  CHECK(sh(cmd + " --require-checks >/dev/null 2>&1") == 0);
  rows.back().status = "ok";
  write_journal();
  CHECK(sh(cmd + " --require-checks >/dev/null 2>&1") == 3);
}

TEST_CASE("report: the section Record holds the batch folder's machine.md, or says it is missing",
          "[report]") {
  const std::string dir = relayfleet::testing::temp_path("report-record");
  fs::remove_all(dir);
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/out/batch.json")
      << R"({"name": "t", "worlds": ["w"], "methods": [{"label": "hungarian"}, {"label": "cvrp"}]})";
  std::ofstream(dir + "/results.csv") << relayfleet::study::rows_to_csv(plain_rows());
  const std::string report = "/usr/bin/python3 tools/report/report.py " + dir +
                             "/results.csv --batch " + dir + "/out/batch.json -o " + dir +
                             "/report >/dev/null 2>&1";
  REQUIRE(sh(report) == 0);
  std::string md = read_file(dir + "/report/report.md");
  CHECK_THAT(md, Contains("## Record\n\nThis report was written 20"));
  CHECK_THAT(md, Contains("from the batch in `" + dir + "/out`."));
  CHECK_THAT(md, Contains("no machine.md"));

  // The study scripts' stamp, twice (a run and a resume), as tools/paper.sh writes it.
  const std::string stamp = std::string("RELAYFLEET='") + RELAYFLEET_BINARY +
                            "' tools/machine_stamp.sh " + dir + "/out tools/paper.sh --threads 2";
  REQUIRE(sh(stamp + " && " + stamp) == 0);
  const std::string machine = read_file(dir + "/out/machine.md");
  CHECK_THAT(machine, StartsWith("The batch was run (or resumed) by `tools/paper.sh --threads 2` "
                                 "from 20"));
  CHECK_THAT(machine, Contains("- CPU: "));
  CHECK(machine.find("The batch was run", 1) != std::string::npos);  // appended, not replaced
  REQUIRE(sh(report) == 0);
  md = read_file(dir + "/report/report.md");
  CHECK_THAT(md, Contains(machine.substr(0, machine.size() - 2)));
  CHECK_THAT(md, !Contains("no machine.md"));
  CHECK(md.rfind("## Record") > md.rfind("## Figures"));
}
