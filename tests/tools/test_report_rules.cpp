// The rules a report follows so that it does not mislead (docs/batch.md, "The report"): plans
// that are not ok are never ranked and have no gap, the tests and their n are named with a
// warning when n is too small, time units follow magnitude, report.html carries report.md's
// tables, replays have posters, and a report folder moved elsewhere keeps every link.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/support/scenarios.hpp"
#include "tests/tools/report_support.hpp"
#include "tools/study/results.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

using relayfleet::study::ResultRow;
using relayfleet::testing::num;
using relayfleet::testing::read_file;
using relayfleet::testing::read_table;
using relayfleet::testing::report_on;
using relayfleet::testing::report_row;
using relayfleet::testing::sh_in_source;

// The study a new user met: in world "w" the plans of hungarian-batched (1.4 km) and cvrp
// (1.2 km) are infeasible and serve part of the packages; relay's (2.6 km) is the only ok plan.
// In world "v" every plan is ok and the missions last about 4 h. `trials` paired trials each.
std::vector<ResultRow> misleading_rows(int trials) {
  std::vector<ResultRow> rows;
  for (int t = 0; t < trials; ++t) {
    rows.push_back(report_row("w", t, "hungarian-batched", "infeasible", 1400, 3, 0.9));
    rows.push_back(report_row("w", t, "cvrp", "infeasible", 1200, 2, 0.9));
    rows.push_back(report_row("w", t, "relay", "ok", 2600, 4, 0.9));
  }
  for (int t = 0; t < trials; ++t) {
    for (auto [method, distance] :
         {std::pair{"hungarian-batched", 300.0 + t}, std::pair{"cvrp", 200.0 + 2 * t},
          std::pair{"relay", 190.0 + t}}) {
      ResultRow r = report_row("v", t, method, "ok", distance, 4, 0.5);
      r.makespan = r.sim_makespan = 14400.0 + 60.0 * t;
      rows.push_back(r);
    }
  }
  return rows;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The text without its lines holding `what` (the report's time of writing).
std::string without_lines(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find(what) == std::string::npos) out += line + "\n";
  }
  return out;
}

// A link target with its %XX escapes decoded.
std::string decoded(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Every local link of report.html (src, href, poster) and report.md (](target)) in a folder.
std::vector<std::string> local_links(const std::string& folder) {
  std::vector<std::string> links;
  const std::regex html_link(R"((?:src|href|poster)=\"([^\"]+)\")"), md_link(R"(\]\(([^)]+)\))");
  for (const auto& [file, re] :
       {std::pair{"/report.html", html_link}, std::pair{"/report.md", md_link}}) {
    const std::string text = read_file(folder + file);
    for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
      const std::string target = (*it)[1];
      if (target.rfind("http", 0) != 0) links.push_back(decoded(target));
    }
  }
  return links;
}

}  // namespace

TEST_CASE(
    "report: plans that are not ok are marked, have no gap and are never ranked, and tests, n "
    "and units are named",
    "[report]") {
  const std::vector<ResultRow> rows = misleading_rows(5);
  const std::string out = report_on("report-not-ok", rows);
  // results.csv: the gap of a plan that is not ok is empty, and the script reads it back.
  const auto results = read_table(fs::path(out).parent_path().string() + "/results.csv", 4);
  CHECK(results.at("w/0/1/cvrp").at("gap").empty());
  CHECK(results.at("w/0/1/hungarian-batched").at("gap").empty());
  CHECK(num(results.at("w/0/1/relay"), "gap") == Approx(2560.0 / 40));

  // The chart data holds ok plans only: relay alone in world w.
  for (const char* chart : {"distance", "gap", "packages_per_km"}) {
    const auto bars = read_table(out + "/figures/" + chart + ".csv", 2);
    INFO(chart);
    CHECK(bars.count("w/relay") == 1);
    CHECK(bars.count("w/cvrp") == 0);
    CHECK(bars.count("w/hungarian-batched") == 0);
    CHECK(bars.count("v/cvrp") == 1);
  }
  CHECK(num(read_table(out + "/figures/distance.csv", 2).at("w/relay"), "mean") == Approx(2.6));
  const auto sum = read_table(out + "/summary.csv", 2);
  CHECK(num(sum.at("w/cvrp"), "ok") == 0);
  CHECK(sum.at("w/relay").at("reduction_vs_cvrp").empty());  // no pair where both are ok
  CHECK(num(sum.at("v/relay"), "n_vs_cvrp") == 5);

  const std::string md = read_file(out + "/report.md");
  CHECK_THAT(md, Contains("| cvrp | 0 / 5 | no ok plan | – | – | – |"));
  CHECK_THAT(md, Contains("| hungarian-batched | 0 / 5 | no ok plan |"));
  CHECK_THAT(md, Contains("| relay | 5 / 5 | 2.60 ± 0.00 |"));
  CHECK_THAT(md, Contains("| relay vs | n pairs (both ok) |"));
  // Why they are not ok, with the kind of the planner's reason.
  CHECK_THAT(md, Contains("| infeasible (range) 5, not all delivered 5 |"));
  CHECK_THAT(md, Contains("| cvrp | 0 | 5 | 0 | – | no ok pair |"));

  // The tests and n are named, with a warning: n = 5 pairs cannot reach p < 0.05.
  CHECK_THAT(md, Contains("the paired t-test (t) and the Wilcoxon signed-rank test (W)"));
  CHECK_THAT(md, Contains("The stars are those of the **larger** of the two p-values"));
  CHECK_THAT(md, Contains("**Warning: too few pairs for any significant result.**"));
  CHECK_THAT(md, Contains("with n = 5 the smallest p-value the Wilcoxon signed-rank test can give "
                          "is 0.0625"));
  // World v, relay against cvrp: five shorter plans, the t-test below 1e-3, Wilcoxon at 0.0625.
  CHECK_THAT(md, Contains("n.s.† (t "));
  CHECK_THAT(md, Contains(" / W 0.062, n = 5)"));

  // Time columns in s, min or h by magnitude. World w: makespans of 600 to 640 s, in minutes;
  // world v: about 4 h, in hours.
  const auto w = md.find("## w"), v = md.find("## v");
  REQUIRE(w != std::string::npos);
  REQUIRE(v != std::string::npos);
  const std::string world_w = md.substr(w, v - w), world_v = md.substr(v);
  CHECK_THAT(world_w, Contains("| makespan (min) |"));
  CHECK_THAT(world_w, Contains("| relay | 5 / 5 | 2.60 ± 0.00 | 1.54 ± 0.00 | 10.3 ± 0.3 |"));
  CHECK_THAT(world_w, Contains("makespan, ok plans (min)"));
  CHECK_THAT(world_v, Contains("| makespan (h) |"));
  CHECK_THAT(world_v, Contains("planner time, all runs (s)"));

  // report.html carries every table of report.md, the same cells.
  const std::string html = read_file(out + "/report.html");
  CHECK(count_of(md, "\n|---|") > 4);
  CHECK(count_of(html, "<table>") == count_of(md, "\n|---|"));
  CHECK_THAT(html, Contains("<td>cvrp</td><td>0 / 5</td><td>no ok plan</td>"));
  CHECK_THAT(html, Contains("<th>method</th><th>ok / n</th>"));
  CHECK_THAT(html, Contains("<strong>Which plans count.</strong>"));

  // The same inputs give the same report, but for the time it was written.
  const std::string again = report_on("report-not-ok-again", rows);
  CHECK(without_lines(read_file(again + "/report.md"), "This report was written") ==
        without_lines(md, "This report was written"));
  CHECK(without_lines(read_file(again + "/report.html"), "This report was written") ==
        without_lines(html, "This report was written"));
  CHECK(read_file(again + "/figures/distance.svg") == read_file(out + "/figures/distance.svg"));
}

TEST_CASE("report: with enough pairs there is no warning, and the stars follow both tests",
          "[report]") {
  const std::string big =
      read_file(report_on("report-large-n", misleading_rows(12)) + "/report.md");
  CHECK_THAT(big, !Contains("Warning: too few pairs"));
  CHECK_THAT(big, Contains("*** (t "));
  CHECK_THAT(big, Contains(" / W 4.9e-04, n = 12)"));  // 2 / 2^12
}

TEST_CASE(
    "results: the gap of a row that is not ok is empty in CSV and null in the journal, and "
    "reads back",
    "[report]") {
  const ResultRow bad = report_row("w", 0, "cvrp", "infeasible", 1200, 2, 0.9);
  const ResultRow good = report_row("w", 0, "relay", "ok", 2600, 4, 0.9);
  CHECK_FALSE(bad.gap.has_value());
  CHECK_THAT(relayfleet::study::row_to_jsonl(bad), Contains("\"gap\":null"));
  CHECK_THAT(relayfleet::study::row_to_csv(bad),
             Contains(",40.0,,0.0,"));  // lower bound, gap, time
  const auto back = relayfleet::study::journal_from_text(
      relayfleet::study::row_to_jsonl(bad) + relayfleet::study::row_to_jsonl(good), "j.jsonl");
  REQUIRE(back.size() == 2);
  CHECK_FALSE(back[0].gap.has_value());
  REQUIRE(back[1].gap.has_value());
  CHECK(*back[1].gap == Approx(2560.0 / 40));
  CHECK(relayfleet::study::row_to_csv(back[0]) == relayfleet::study::row_to_csv(bad));
  // A journal written before the rule gave such a row a gap; reading drops it.
  std::string old = relayfleet::study::row_to_jsonl(bad);
  old.replace(old.find("\"gap\":null"), 10, "\"gap\":29");
  CHECK_FALSE(relayfleet::study::journal_from_text(old, "old.jsonl")[0].gap.has_value());
}

TEST_CASE(
    "report: a batch's report moved elsewhere keeps every link, replays have posters, and "
    "only final paths are printed",
    "[report][gl]") {
  const std::string dir = relayfleet::testing::temp_path("report-moved");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/study.yaml")
      << "name: moved\nworlds:\n  - " RELAYFLEET_SOURCE_DIR "/worlds/tight-battery.yaml\n"
      << "  - " RELAYFLEET_SOURCE_DIR "/worlds/small-sparse.yaml\n"
      << "methods: [hungarian-batched]\ntrials: 1\nseed: 1\nsimulate: true\nsim: {dt: 0.5}\n"
      << "replays: first\nrender: {width: 320, height: 180, fps: 10, playback_speed: 100}\n";
  const std::string bin = RELAYFLEET_BINARY;
  REQUIRE(sh_in_source(bin + " batch " + dir + "/study.yaml -o " + dir + "/out 2>/dev/null") == 0);
  // tight-battery's plan is infeasible (packages left unserved): no gap, in the journal too.
  const auto results = read_table(dir + "/out/results.csv", 4);
  CHECK(results.at("tight-battery/0/1/hungarian-batched").at("status") == "infeasible");
  CHECK(results.at("tight-battery/0/1/hungarian-batched").at("gap").empty());
  CHECK_FALSE(results.at("small-sparse/0/1/hungarian-batched").at("gap").empty());
  CHECK_THAT(read_file(dir + "/out/results.jsonl"), Contains("\"gap\":null"));

  REQUIRE(sh_in_source(bin + " report " + dir + "/out -o " + dir + "/report/ >" + dir +
                       "/report.txt 2>&1") == 0);
  const std::string printed = read_file(dir + "/report.txt");
  CHECK_THAT(printed, !Contains(".partial"));
  CHECK_THAT(printed, Contains(dir + "/report/report.md, " + dir + "/report/report.html"));
  CHECK_FALSE(fs::exists(dir + "/report.partial"));

  const std::string html = read_file(dir + "/report/report.html");
  CHECK_THAT(html, Contains("poster=\"replays/tight-battery/hungarian-batched/poster.png\" "
                            "src=\"replays/tight-battery/hungarian-batched/replay.mp4\""));
  CHECK_THAT(html, Contains("tight-battery / hungarian-batched (not ok: infeasible, "));
  CHECK(count_of(html, "<video ") == 2);
  CHECK(count_of(html, "poster=\"") == 2);

  // Moved elsewhere, with the batch folder gone: every link still resolves.
  fs::create_directories(dir + "/elsewhere");
  fs::rename(dir + "/report", dir + "/elsewhere/moved");
  fs::remove_all(dir + "/out");
  const std::string moved = dir + "/elsewhere/moved";
  const std::vector<std::string> links = local_links(moved);
  CHECK(links.size() >= 20);  // six figures and two replays with posters, in both files
  for (const std::string& link : links) {
    INFO(link);
    CHECK(fs::is_regular_file(moved + "/" + link));
  }
}

TEST_CASE("report: a mixed fleet's rows get a table of what each robot kind does", "[tools]") {
  std::vector<ResultRow> rows;
  for (int t = 0; t < 2; ++t) {
    ResultRow r = report_row("campus", t, "hungarian", "ok", 1000.0, 4, 0.0, "pass");
    r.robot_kinds = "2@1;20@2";
    r.kind_distance = t == 0 ? "250;750" : "500;500";  // 25 % and 50 % of the distance
    r.kind_delivered = "1;3";
    rows.push_back(r);
  }
  // An infeasible plan's kinds are not counted.
  ResultRow bad = report_row("campus", 2, "hungarian", "infeasible", 900.0, 2, 0.0, "pass");
  bad.robot_kinds = "2@1;20@2";
  bad.kind_distance = "900;0";
  bad.kind_delivered = "2;0";
  rows.push_back(bad);
  rows.push_back(report_row("plain", 0, "hungarian", "ok", 800.0, 4, 0.0, "pass"));
  const std::string dir = report_on("report-kinds", rows);
  const std::string md = read_file(dir + "/report.md");
  CHECK_THAT(md, Contains("| hungarian | capacity 2, 1 m/s | 2 | 37.5 | 25.0 | 0.38 |"));
  CHECK_THAT(md, Contains("| hungarian | capacity 20, 2 m/s | 2 | 62.5 | 75.0 | 0.62 |"));
  const auto kinds = read_table(dir + "/kinds.csv", 3);
  REQUIRE(kinds.size() == 2);  // the world of one kind has none
  CHECK(num(kinds.at("campus/hungarian/2@1"), "distance_share_mean") == Approx(37.5));
}

TEST_CASE("report: a method that does not plan a world reads unsupported, not as a failure",
          "[tools]") {
  std::vector<ResultRow> rows;
  for (int t = 0; t < 2; ++t) {
    rows.push_back(report_row("shelves", t, "hungarian", "ok", 1000.0 + t, 4, 0.0, "pass"));
    ResultRow r = report_row("shelves", t, "vcst-rcp", "unsupported", 0.0, 0, 0.0, "");
    r.reason = "vcst-rcp needs one origin for every package: package 1 starts at (3, 4)";
    r.reason_kind.clear();
    r.packages_per_km = 0.0;  // an unsupported plan drives nothing
    r.simulated = false;
    rows.push_back(r);
  }
  const std::string md = read_file(report_on("report-unsupported", rows) + "/report.md");
  CHECK_THAT(md, Contains("| vcst-rcp | 0 / 2 | unsupported: the method does not plan this world |"));
  CHECK_THAT(md, Contains("| vcst-rcp | unsupported |"));
  // Unsupported rows alone show no operating limit at work.
  CHECK_THAT(md, !Contains("Operating limits"));
}
