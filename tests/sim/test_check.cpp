#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "sim/check.hpp"

using namespace relayfleet;

namespace {

// Two robots: robot 0 drives 100 m and delivers packages 0 and 1, robot 1 stays idle.
Plan two_robot_plan() {
  Plan p;
  p.method = "hand";
  Timeline t0;
  t0.robot = 0;
  Action deliver;
  deliver.kind = ActionKind::kDeliver;
  deliver.packages = {0, 1};
  t0.actions.push_back(deliver);
  Timeline t1;
  t1.robot = 1;
  p.timelines = {t0, t1};
  p.predicted.fleet_distance = 100.0;
  p.predicted.robot_distance = {100.0, 0.0};
  p.predicted.makespan = 200.0;
  return p;
}

sim::SimSummary matching_summary() {
  sim::SimSummary s;
  s.fleet_distance = 100.0;
  s.robot_distance = {100.0, 0.0};
  s.makespan = 200.0;
  s.delivered = 2;
  s.packages = 2;
  return s;
}

const sim::CheckRow& row(const sim::CheckReport& r, const std::string& quantity) {
  for (const auto& x : r.rows) {
    if (x.quantity == quantity) return x;
  }
  FAIL("no row " << quantity);
  return r.rows.front();
}

}  // namespace

TEST_CASE("sim: check passes a matching run and lists every quantity", "[sim][check]") {
  const auto report = sim::check_run(two_robot_plan(), matching_summary());
  CHECK(report.passed);
  CHECK(report.rows.size() == 6 + 2);  // fleet rows and one per robot
  CHECK(row(report, "fleet distance [m]").ok);
  CHECK(row(report, "robot 1 distance [m]").difference_pct == 0.0);
}

TEST_CASE("sim: check fails a fleet distance outside the relative tolerance", "[sim][check]") {
  auto s = matching_summary();
  s.fleet_distance = 100.9;
  s.robot_distance = {100.9, 0.0};
  CHECK(sim::check_run(two_robot_plan(), s).passed);
  s.fleet_distance = 101.5;
  s.robot_distance = {101.5, 0.0};
  const auto report = sim::check_run(two_robot_plan(), s);
  CHECK_FALSE(report.passed);
  CHECK(row(report, "fleet distance [m]").difference_pct == Approx(1.5));
  CHECK_FALSE(row(report, "fleet distance [m]").ok);
  // A looser tolerance lets it pass.
  sim::CheckTolerances loose;
  loose.fleet_distance = 0.02;
  loose.robot_distance = 0.02;
  CHECK(sim::check_run(two_robot_plan(), s, loose).passed);
}

TEST_CASE("sim: an idle robot's distance is compared against 1 m", "[sim][check]") {
  auto s = matching_summary();
  s.robot_distance = {100.0, 0.005};  // 0.5% of 1 m
  s.fleet_distance = 100.005;
  CHECK(sim::check_run(two_robot_plan(), s).passed);
  s.robot_distance = {100.0, 0.5};
  s.fleet_distance = 100.5;
  const auto report = sim::check_run(two_robot_plan(), s);
  CHECK_FALSE(report.passed);
  CHECK(row(report, "robot 1 distance [m]").difference_pct == Approx(50.0));
  CHECK(row(report, "fleet distance [m]").ok);  // 0.5% of the fleet's 100 m
}

TEST_CASE("sim: makespan fails outside 1% by default, the tolerance is configurable",
          "[sim][check]") {
  auto s = matching_summary();
  s.makespan = 201.9;  // 0.95%
  CHECK(sim::check_run(two_robot_plan(), s).passed);
  s.makespan = 260.0;
  const auto report = sim::check_run(two_robot_plan(), s);
  CHECK_FALSE(report.passed);
  CHECK_FALSE(row(report, "makespan [s]").ok);
  CHECK(row(report, "makespan [s]").difference_pct == Approx(30.0));
  CHECK(row(report, "makespan [s]").limit == "1.00%");
  s.makespan = 140.0;  // early is as wrong as late
  CHECK_FALSE(sim::check_run(two_robot_plan(), s).passed);
  s.makespan = 260.0;
  sim::CheckTolerances t;
  t.makespan = 0.1;
  CHECK_FALSE(sim::check_run(two_robot_plan(), s, t).passed);
  t.makespan = 0.5;
  CHECK(sim::check_run(two_robot_plan(), s, t).passed);
  // Unset: reported, never failed.
  t.makespan.reset();
  CHECK(sim::check_run(two_robot_plan(), s, t).passed);
  CHECK(row(sim::check_run(two_robot_plan(), s, t), "makespan [s]").limit == "report only");
}

TEST_CASE("sim: count mismatches and violations fail the check", "[sim][check]") {
  SECTION("robot count") {
    auto s = matching_summary();
    s.robot_distance = {100.0};
    const auto report = sim::check_run(two_robot_plan(), s);
    CHECK_FALSE(report.passed);
    CHECK_FALSE(row(report, "robots").ok);
  }
  SECTION("package count") {
    auto s = matching_summary();
    s.packages = 3;
    CHECK_FALSE(sim::check_run(two_robot_plan(), s).passed);
  }
  SECTION("deliveries") {
    auto s = matching_summary();
    s.delivered = 1;
    CHECK_FALSE(row(sim::check_run(two_robot_plan(), s), "delivered").ok);
  }
  SECTION("violations") {
    auto s = matching_summary();
    s.violations = 1;
    s.violation_kinds["off-location"] = 1;
    const auto report = sim::check_run(two_robot_plan(), s);
    CHECK_FALSE(report.passed);
    CHECK(row(report, "violations").simulated == 1.0);
  }
}

TEST_CASE("sim: the check report is a fixed-width table", "[sim][check]") {
  auto s = matching_summary();
  s.fleet_distance = 110.0;
  const std::string text = sim::format_check_report(sim::check_run(two_robot_plan(), s));
  std::istringstream lines(text);
  std::string header;
  std::getline(lines, header);
  CHECK(header.find("quantity") == 0);
  CHECK(header.find("planned") != std::string::npos);
  std::string line;
  std::size_t width = 0;
  int rows = 0;
  while (std::getline(lines, line) && line.rfind("check", 0) != 0) {
    // Every row has its "ok"/"FAIL" column at the same place.
    const std::size_t ok =
        line.find("  ok") != std::string::npos ? line.find("  ok") : line.find("  FAIL");
    REQUIRE(ok != std::string::npos);
    if (width == 0) width = ok;
    CHECK(ok == width);
    ++rows;
  }
  CHECK(rows == 8);
  CHECK(line.find("check FAILED: 1 of 8") == 0);
  CHECK(text.find("+10.000%") != std::string::npos);
  CHECK(sim::format_check_report(sim::check_run(two_robot_plan(), matching_summary()))
            .find("check passed") != std::string::npos);
}
