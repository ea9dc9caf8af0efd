#include "tools/study/text.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <system_error>

#include "planner/core/error.hpp"
#include "planner/io/text_file.hpp"

namespace relayfleet::study {

std::string format_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  auto numeric = [](const std::string& s) {
    return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+');
  };
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const std::string& cell = rows[r][c];
      const std::string pad(width[c] - cell.size(), ' ');
      if (c > 0) line += "  ";
      line += (r > 0 && numeric(cell)) ? pad + cell : cell + pad;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (r == 0) {
      std::size_t total = 0;
      for (std::size_t c = 0; c < width.size(); ++c) total += width[c] + (c > 0 ? 2 : 0);
      out += std::string(total, '-') + "\n";
    }
  }
  return out;
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string trimmed(double value, int decimals) {
  std::string s = fixed(value, decimals);
  if (s.find('.') == std::string::npos) return s;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace relayfleet::study

namespace relayfleet::study {

std::string format_violations(const std::vector<check::Violation>& violations, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < violations.size() && i < limit; ++i) {
    const auto& v = violations[i];
    std::string where;
    if (v.robot >= 0) where += "robot " + std::to_string(v.robot);
    if (v.action >= 0) where += (where.empty() ? "" : ", ") + std::string("action ") + std::to_string(v.action);
    if (v.package >= 0) where += (where.empty() ? "" : ", ") + std::string("package ") + std::to_string(v.package);
    out += (where.empty() ? "plan" : where) + ": " + v.kind + ": " + v.message + "\n";
  }
  if (violations.size() > limit) {
    out += "... and " + std::to_string(violations.size() - limit) + " more\n";
  }
  return out;
}

std::string package_list(const std::vector<int>& packages, std::size_t limit) {
  std::string out;
  const std::size_t shown = std::min(packages.size(), limit);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += (i + 1 == shown && shown == packages.size()) ? " and " : ", ";
    out += std::to_string(packages[i]);
  }
  if (packages.size() > shown) out += " ... and " + std::to_string(packages.size() - shown) + " more";
  return out;
}

std::string plan_problem_text(const std::string& label, const Plan& plan, std::size_t limit) {
  if (plan.status == PlanStatus::kOk && plan.unserved.empty()) return "";
  std::string out = label + ": " + to_string(plan.status);
  if (plan.reason_kind != ReasonKind::kNone)
    out += std::string(" (") + to_string(plan.reason_kind) + ")";
  if (!plan.unserved.empty()) out += ", " + std::to_string(plan.unserved.size()) + " unserved";
  if (!plan.reason.empty()) out += ": " + plan.reason;
  out += "\n";
  if (!plan.unserved.empty()) {
    out += label + ": unserved packages " + package_list(plan.unserved, limit) + "\n";
  }
  return out;
}

namespace {

// "8 range, 4 makespan": the counts, largest first (ties by name).
std::string counts_text(const std::map<std::string, std::size_t>& counts) {
  std::vector<std::pair<std::string, std::size_t>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (const auto& [name, n] : sorted) {
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  }
  return out;
}

}  // namespace

std::string batch_outcome_text(const std::vector<ResultRow>& rows) {
  const std::string total = std::to_string(rows.size());
  std::map<std::string, std::size_t> kinds;
  std::map<std::string, std::size_t> failures;
  std::map<std::string, std::size_t> unsupported;  // by method
  std::size_t not_ok = 0;
  std::size_t failed = 0;
  for (const ResultRow& r : rows) {
    // A method that does not plan the scenario is no failure of the run: counted apart.
    if (is_unsupported_row(r)) {
      ++unsupported[r.method];
      continue;
    }
    // Not ok by the rule the table and the report use (is_ok_row); a plan whose status is not
    // ok counts under its reason's kind, any other under what makes it no solution.
    if (!is_ok_row(r)) {
      ++not_ok;
      if (r.status != "ok") {
        ++kinds[r.reason_kind.empty() ? r.status : r.reason_kind];
      } else if (r.check == "fail") {
        ++kinds["failed check"];
      } else if (r.plan_violations > 0) {
        ++kinds["plan violations"];
      } else {
        ++kinds["not all delivered"];
      }
    }
    if (r.check != "fail") continue;
    ++failed;
    // What made it fail, from the row's own counts: the plan's static violations, the
    // simulation's, or neither (a row of the check out of its tolerance).
    const bool sim_violations = r.violations > r.plan_violations;
    if (r.plan_violations > 0) ++failures["with plan violations"];
    if (sim_violations) ++failures["with simulation violations"];
    if (r.plan_violations == 0 && !sim_violations) ++failures["out of tolerance"];
  }
  std::size_t refused = 0;
  for (const auto& [method, n] : unsupported) refused += n;
  // The runs a method planned: "not ok" is out of them.
  const std::string planned = std::to_string(rows.size() - refused);
  std::string out = not_ok == 0 ? "all " + planned + " runs ok\n"
                                : std::to_string(not_ok) + " of " + planned +
                                      " runs not ok: " + counts_text(kinds) + "\n";
  if (refused > 0) {
    out += std::to_string(refused) + " of " + total +
           " runs unsupported (the method does not plan the scenario): " +
           counts_text(unsupported) + "\n";
  }
  if (failed > 0) {
    out += std::to_string(failed) + " of " + total +
           " runs failed their check: " + counts_text(failures) + "\n";
  }
  return out;
}

}  // namespace relayfleet::study
