// relayfleet report OUT... -o REPORT: merge batch outputs (shards), then statistics, figures,
// report.md and report.html through the report script shipped in share/relayfleet/report/.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "planner/core/error.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"
#include "tools/relayfleet/commands.hpp"
#include "tools/relayfleet/resources.hpp"
#include "tools/study/results.hpp"

namespace relayfleet::cli {
namespace {

namespace fs = std::filesystem;

using study::ResultRow;
using study::merge_rows;
using study::read_journal;
using study::rows_to_csv;

std::string report_script() { return share_path("report/report.py"); }

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// batch.json without the parts shards may differ in: all folders must come from one study.
struct StudyOrder {
  std::map<std::string, std::size_t> world, method;
};

StudyOrder study_order(const std::vector<std::string>& dirs) {
  const std::string first = io::read_text_file((fs::path(dirs[0]) / "batch.json").string());
  for (const auto& d : dirs) {
    const std::string path = (fs::path(d) / "batch.json").string();
    if (io::read_text_file(path) != first) {
      throw InputError({path, 0, 0, ""}, "comes from a different batch than " + dirs[0] +
                                             "; only shards of one study merge");
    }
  }
  const io::Document doc = io::load_json_file((fs::path(dirs[0]) / "batch.json").string());
  io::check_format(doc, "relayfleet-batch", 1);
  const io::Fields f(doc, doc.root, "",
                     {"format", "version", "name", "trials", "seed", "simulate", "worlds", "methods"});
  StudyOrder order;
  const io::Value worlds = f.value("worlds");
  if (worlds.node().kind != io::DocKind::kArray) worlds.fail("expected a list of world labels");
  for (std::size_t i = 0; i < worlds.node().items.size(); ++i) order.world[worlds.item(i).text()] = i;
  const io::DocNode& methods = f.required("methods");
  if (methods.kind != io::DocKind::kArray) io::fail(doc, methods, "methods", "expected a list of methods");
  for (std::size_t i = 0; i < methods.items.size(); ++i) {
    const io::Fields m(doc, methods.items[i], io::index_key("methods", i), {"label", "method", "params"});
    order.method[m.text("label")] = i;
  }
  return order;
}

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool require_checks = false;  // exit 3 unless every run was simulated and passed its check
};

// What --require-checks asks of the rows, as one line; empty when every run was simulated and
// passed its check. A run whose method does not plan the scenario (unsupported) has no plan to
// simulate and is not counted.
std::string check_shortfall(const std::vector<ResultRow>& rows) {
  std::size_t failed = 0, unsimulated = 0;
  for (const auto& r : rows) {
    failed += r.check == "fail" ? 1 : 0;
    unsimulated += r.simulated || study::is_unsupported_row(r) ? 0 : 1;
  }
  if (failed == 0 && unsimulated == 0 && !rows.empty()) return "";
  std::string text = std::to_string(failed) + " of " + std::to_string(rows.size()) +
                     " runs failed their check (column 'check')";
  if (unsimulated > 0) text += ", " + std::to_string(unsimulated) + " were not simulated";
  return text;
}

int report_command(const ReportArgs& a) {
  std::vector<std::vector<ResultRow>> parts;
  for (const auto& d : a.dirs) parts.push_back(read_journal((fs::path(d) / "results.jsonl").string()));
  const StudyOrder order = study_order(a.dirs);
  std::vector<ResultRow> rows = merge_rows(parts, a.dirs);
  for (const auto& r : rows) {
    if (!order.world.count(r.world) || !order.method.count(r.method)) {
      throw InputError({a.dirs[0], 0, 0, ""}, "row names world '" + r.world + "' or method '" +
                                                   r.method + "' that batch.json does not list");
    }
  }
  std::sort(rows.begin(), rows.end(), [&](const ResultRow& x, const ResultRow& y) {
    return std::tuple(order.world.at(x.world), x.trial, order.method.at(x.method)) <
           std::tuple(order.world.at(y.world), y.trial, order.method.at(y.method));
  });
  // Build the whole report beside its destination, then swap it in.
  // Without a trailing '/', so that REPORT.partial is a sibling of REPORT, not inside it.
  fs::path final_dir = fs::path(a.out).lexically_normal();
  if (!final_dir.has_filename()) final_dir = final_dir.parent_path();
  const fs::path partial = final_dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  io::write_file((partial / "results.csv").string(), rows_to_csv(rows));
  std::string cmd = "/usr/bin/python3 " + quoted(report_script()) + " " +
                    quoted((partial / "results.csv").string()) + " --batch " +
                    quoted((fs::path(a.dirs[0]) / "batch.json").string()) + " -o " +
                    quoted(partial.string()) + " --sources";
  for (const auto& d : a.dirs) cmd += " " + quoted(d);
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove_all(partial);
    throw std::runtime_error("the report script failed: " + cmd);
  }
  fs::remove_all(final_dir);
  fs::rename(partial, final_dir);
  // Only final paths are printed: the script, which writes into the .partial folder, names none.
  std::cerr << "report: " << rows.size() << " rows from " << a.dirs.size() << " folder(s) -> "
            << (final_dir / "report.md").string() << ", " << (final_dir / "report.html").string()
            << "\n";
  if (a.require_checks) {
    const std::string shortfall = check_shortfall(rows);
    if (!shortfall.empty()) {
      std::cerr << "report: --require-checks: " << shortfall << "; see " << a.out
                << "/report.md, section Checks\n";
      return kExitCheckFailed;
    }
    std::cerr << "report: every one of the " << rows.size() << " runs passed its check\n";
  }
  return kExitOk;
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report", "merge batch outputs (shards) and write statistics, figures and report.md/html");
  sub->add_option("OUT", a->dirs, "batch output folders (several shards merge)")->required();
  sub->add_option("-o,--output", a->out, "report folder")->required();
  sub->add_flag("--require-checks", a->require_checks,
                "exit 3 (after writing the report) unless every run was simulated and passed its "
                "check");
  return {sub, [a] { return report_command(*a); }};
}

}  // namespace relayfleet::cli
