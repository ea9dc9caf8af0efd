#include "sim/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace relayfleet::sim {
namespace {

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * fraction);
  return buf;
}

/// A row that compares relative to max(|planned|, floor).
CheckRow relative_row(std::string quantity, double planned, double simulated, double floor,
                      std::optional<double> tolerance) {
  CheckRow row;
  row.quantity = std::move(quantity);
  row.planned = planned;
  row.simulated = simulated;
  const double reference = std::max(std::abs(planned), floor);
  const double rel = (simulated - planned) / reference;
  row.difference_pct = 100.0 * rel;
  row.limit = tolerance ? percent(*tolerance) : "report only";
  row.ok = !tolerance || std::abs(rel) <= *tolerance;
  return row;
}

CheckRow exact_row(std::string quantity, double planned, double simulated) {
  CheckRow row;
  row.quantity = std::move(quantity);
  row.planned = planned;
  row.simulated = simulated;
  row.difference_pct = planned != 0.0 ? 100.0 * (simulated - planned) / std::abs(planned)
                                      : (simulated != 0.0 ? 100.0 : 0.0);
  row.limit = "exact";
  row.ok = planned == simulated;
  return row;
}

/// Packages the plan delivers (each counted once).
int planned_deliveries(const Plan& plan) {
  std::set<int> delivered;
  for (const Timeline& tl : plan.timelines) {
    for (const Action& a : tl.actions) {
      if (a.kind == ActionKind::kDeliver) delivered.insert(a.packages.begin(), a.packages.end());
    }
  }
  return static_cast<int>(delivered.size());
}

}  // namespace

CheckReport check_run(const Plan& plan, const SimSummary& summary,
                      const CheckTolerances& tolerances) {
  CheckReport report;
  auto& rows = report.rows;
  const Predictions& p = plan.predicted;
  rows.push_back(relative_row("fleet distance [m]", p.fleet_distance, summary.fleet_distance, 1.0,
                              tolerances.fleet_distance));
  rows.push_back(
      relative_row("makespan [s]", p.makespan, summary.makespan, 1.0, tolerances.makespan));
  const std::size_t planned_robots = std::max(p.robot_distance.size(), plan.timelines.size());
  rows.push_back(exact_row("robots", static_cast<double>(planned_robots),
                           static_cast<double>(summary.robot_distance.size())));
  // An infeasible plan delivers what it serves; the packages it lists as unserved stay.
  const int planned_packages = planned_deliveries(plan);
  const double unserved = static_cast<double>(plan.unserved.size());
  rows.push_back(exact_row("packages", planned_packages + unserved, summary.packages));
  rows.push_back(exact_row("delivered", planned_packages, summary.delivered));
  rows.push_back(exact_row("violations", 0.0, summary.violations));
  if (summary.limits || !plan.unserved.empty()) {
    rows.push_back(exact_row("late", 0.0, summary.late));
    rows.push_back(exact_row("undelivered", unserved, summary.undelivered));
  }
  const std::size_t n = std::min(p.robot_distance.size(), summary.robot_distance.size());
  for (std::size_t r = 0; r < n; ++r) {
    rows.push_back(relative_row("robot " + std::to_string(r) + " distance [m]", p.robot_distance[r],
                                summary.robot_distance[r], 1.0, tolerances.robot_distance));
  }
  for (const CheckRow& row : rows) report.passed = report.passed && row.ok;
  return report;
}

std::string format_check_report(const CheckReport& report) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-24s %14s %14s %10s %12s  %s\n", "quantity", "planned",
                "simulated", "diff %", "limit", "ok");
  out += line;
  int failed = 0;
  for (const CheckRow& r : report.rows) {
    std::snprintf(line, sizeof line, "%-24s %14.3f %14.3f %+9.3f%% %12s  %s\n", r.quantity.c_str(),
                  r.planned, r.simulated, r.difference_pct, r.limit.c_str(), r.ok ? "ok" : "FAIL");
    out += line;
    if (!r.ok) ++failed;
  }
  if (report.passed) {
    out += "check passed\n";
  } else {
    out += "check FAILED: " + std::to_string(failed) + " of " + std::to_string(report.rows.size()) +
           " rows out of tolerance\n";
  }
  return out;
}

}  // namespace relayfleet::sim
