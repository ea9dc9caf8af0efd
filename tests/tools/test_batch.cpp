// Batch studies end to end: kill -9 and resume, shards through GNU parallel, report merging.

#include <sys/wait.h>
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/process.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/general_checks.hpp"
#include "tools/study/pipeline.hpp"
#include "tools/study/results.hpp"
#include "tools/study/text.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

using relayfleet::testing::read_file;
using relayfleet::testing::drop_csv_columns;

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string bin() { return RELAYFLEET_BINARY; }

int rows_of(const std::string& out) {
  const std::string text = read_file(out + "/results.jsonl");
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Starts the batch in the background and kills it with SIGKILL once its journal holds `rows`
// rows (earlier runs' rows included), wherever it is then: the moments follow the batch's
// progress, not the clock, so the kills land at the same stages of the study on any machine.
void run_and_kill(const std::string& out, int rows) {
  const pid_t pid = relayfleet::testing::spawn(
      {bin(), "batch", "configs/quick.yaml", "-o", out, "--threads", "2"}, "/dev/null");
  relayfleet::testing::wait_until([&] { return rows_of(out) >= rows; });
  ::kill(pid, SIGKILL);
  relayfleet::testing::wait_exit(pid);
}

}  // namespace

TEST_CASE("batch: kill -9 at any moment, resume, and get the uninterrupted table", "[batch][slow]") {
  const std::string whole = relayfleet::testing::temp_path("whole");
  REQUIRE(sh(bin() + " batch configs/quick.yaml -o " + whole + " --threads 2 2>/dev/null") == 0);
  const std::string reference = drop_csv_columns(read_file(whole + "/results.csv"), {"planner_seconds"});
  CHECK(std::count(reference.begin(), reference.end(), '\n') == 1 + 2 * 4 * 5);

  const std::string resumed = relayfleet::testing::temp_path("resumed");
  // At the start, then after 3, 10, 19 and 31 of the 40 rows.
  for (int rows : {0, 3, 10, 19, 31}) run_and_kill(resumed, rows);
  INFO("rows journaled before the final resume: " << rows_of(resumed));
  REQUIRE(sh(bin() + " batch configs/quick.yaml -o " + resumed + " --threads 2 2>/dev/null") == 0);
  CHECK(drop_csv_columns(read_file(resumed + "/results.csv"), {"planner_seconds"}) == reference);
  const std::string rows = read_file(resumed + "/results.jsonl");
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 2 * 4 * 5);  // none lost, none twice

  // A second resume has nothing left to do and changes nothing.
  REQUIRE(sh(bin() + " batch configs/quick.yaml -o " + resumed + " 2>/dev/null") == 0);
  CHECK(drop_csv_columns(read_file(resumed + "/results.csv"), {"planner_seconds"}) == reference);
}

TEST_CASE("batch: three shards through GNU parallel merge into the single-run report",
          "[batch][slow]") {
  const std::string dir = relayfleet::testing::temp_path("shards");
  fs::create_directories(dir);
  REQUIRE(sh(bin() + " batch configs/quick.yaml -o " + dir + "/all 2>/dev/null") == 0);
  REQUIRE(sh(bin() + " report " + dir + "/all -o " + dir + "/report-all >/dev/null 2>&1") == 0);
  REQUIRE(sh("parallel --will-cite " + bin() + " batch configs/quick.yaml -o " + dir +
             "/s{} --shard {}/3 --threads 1 2>/dev/null ::: 1 2 3") == 0);
  REQUIRE(sh(bin() + " report " + dir + "/s1 " + dir + "/s2 " + dir + "/s3 -o " + dir +
             "/report-shards >/dev/null 2>&1") == 0);
  for (const char* file : {"results.csv", "summary.csv"}) {
    INFO(file);
    CHECK(drop_csv_columns(read_file(dir + "/report-shards/" + file), {"planner_seconds"}) ==
          drop_csv_columns(read_file(dir + "/report-all/" + file), {"planner_seconds"}));
  }
  CHECK(fs::exists(dir + "/report-shards/report.md"));
  CHECK(fs::exists(dir + "/report-shards/report.html"));
  CHECK(fs::exists(dir + "/report-shards/figures/distance_vs_makespan.svg"));
  CHECK(fs::exists(dir + "/report-shards/figures/ablation.png"));
  // Folders of different studies do not merge.
  const std::string other = dir + "/other.yaml";
  std::ofstream(other) << "worlds: [" RELAYFLEET_SOURCE_DIR "/worlds/small-sparse.yaml]\n"
                       << "methods: [hungarian]\ntrials: 1\n";
  REQUIRE(sh(bin() + " batch " + other + " -o " + dir + "/o 2>/dev/null") == 0);
  CHECK(sh(bin() + " report " + dir + "/s1 " + dir + "/o -o " + dir + "/bad >/dev/null 2>&1") == 2);
  CHECK_FALSE(fs::exists(dir + "/bad"));
}

TEST_CASE("batch: bad batch files fail before any run, naming file, line and key", "[batch]") {
  struct Case {
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"worlds: [../worlds/nope.yaml]\nmethods: [hungarian]\ntrials: 1\n", "nope.yaml"},
      {"worlds: [../worlds/small-dense.yaml]\nmethods: [hungarain]\ntrials: 1\n", "did you mean 'hungarian'"},
      {"worlds: [../worlds/small-dense.yaml]\nmethods:\n  - {method: vcst-rcp, params: {gmm_kk: 2}}\ntrials: 1\n",
       "did you mean 'gmm_k'"},
      {"worlds: [../worlds/small-dense.yaml]\nmethods: [hungarian]\ntrials: 0\n", ":3:"},
      {"worlds: [../worlds/small-dense.yaml]\nmethods: [hungarian]\ntrails: 2\n", "did you mean 'trials'"},
      {"worlds: [../worlds/small-dense.yaml]\nmethods: [hungarian]\ntrials: 1\nsim: {dt: 0.1}\n", "simulate"},
  };
  for (const Case& c : cases) {
    // Worlds by absolute path, so the batch file can live in a temporary folder.
    std::string yaml = c.yaml;
    for (std::size_t at; (at = yaml.find("../worlds/")) != std::string::npos;) {
      yaml.replace(at, 10, RELAYFLEET_SOURCE_DIR "/worlds/");
    }
    const std::string file = relayfleet::testing::temp_path("bad-batch.yaml");
    std::ofstream(file) << yaml;
    const std::string out = relayfleet::testing::temp_path("never");
    const std::string err = relayfleet::testing::temp_path("err");
    const int code = sh(bin() + " batch " + file + " -o " + out + " 2>" + err);
    INFO(yaml << "\n" << read_file(err));
    CHECK(code == 2);
    CHECK_THAT(read_file(err), Contains("bad-batch.yaml:"));
    CHECK_THAT(read_file(err), Contains(c.expect));
    CHECK_FALSE(fs::exists(out + "/results.jsonl"));
  }
  CHECK(sh(bin() + " batch configs/quick.yaml -o /tmp/x --shard 4/3 2>/dev/null") == 2);
}

TEST_CASE("batch: replays of the first trial when asked, linked from the report", "[batch][gl]") {
  const std::string dir = relayfleet::testing::temp_path("replays");
  fs::create_directories(dir);
  const std::string file = dir + "/replay-batch.yaml";
  std::ofstream(file) << "worlds: [" RELAYFLEET_SOURCE_DIR "/worlds/small-sparse.yaml]\n"
                      << "methods: [hungarian-batched]\ntrials: 2\nsimulate: true\nreplays: first\n"
                      << "render: {width: 320, height: 180, fps: 10, playback_speed: 100}\n";
  REQUIRE(sh(bin() + " batch " + file + " -o " + dir + "/out 2>/dev/null") == 0);
  const std::string run = dir + "/out/replays/small-sparse/hungarian-batched";
  CHECK(fs::exists(run + "/replay.mp4"));
  CHECK(fs::exists(run + "/still.png"));
  CHECK(fs::exists(run + "/log.jsonl"));
  // The replayed run keeps its poses (a batch drops them for every other run).
  CHECK_THAT(read_file(run + "/log.jsonl"), Contains("{\"type\":\"poses\""));
  REQUIRE(sh(bin() + " report " + dir + "/out -o " + dir + "/report >/dev/null 2>&1") == 0);
  CHECK_THAT(read_file(dir + "/report/report.html"), Contains("replay.mp4"));
}

TEST_CASE("batch: a world label with a comma and a quote round-trips through the CSV",
          "[batch][slow]") {
  const std::string dir = relayfleet::testing::temp_path("csv-label");
  fs::create_directories(dir);
  const std::string file = dir + "/label-batch.yaml";
  std::ofstream(file) << "worlds:\n  - {path: " RELAYFLEET_SOURCE_DIR "/worlds/small-sparse.yaml, "
                      << "label: 'sparse, \"small\"'}\nmethods: [hungarian, hungarian-batched]\n"
                      << "trials: 3\n";
  REQUIRE(sh(bin() + " batch " + file + " -o " + dir + "/out 2>/dev/null") == 0);
  const std::string results = read_file(dir + "/out/results.csv");
  CHECK_THAT(results, Contains("\n\"sparse, \"\"small\"\"\",0,"));
  // The report reads the table back with a CSV reader: one world, both methods, all trials.
  REQUIRE(sh(bin() + " report " + dir + "/out -o " + dir + "/report >/dev/null 2>&1") == 0);
  const std::string summary = read_file(dir + "/report/summary.csv");
  CHECK_THAT(summary, Contains("\"sparse, \"\"small\"\"\""));
  CHECK_THAT(read_file(dir + "/report/report.md"), Contains("sparse, \"small\""));
}

TEST_CASE("batch: one thread or two, the same table with limits and relay, and plans and logs repeat",
          "[batch][slow]") {
  const std::string dir = relayfleet::testing::temp_path("threads");
  fs::create_directories(dir);
  const std::string src = RELAYFLEET_SOURCE_DIR;
  {
    std::ofstream cfg(dir + "/study.yaml");
    cfg << "name: threads\n"
           "worlds:\n"
           "  - " << src << "/worlds/zoned-floors.yaml\n"
           "  - " << src << "/worlds/tight-battery.yaml\n"
           "  - " << src << "/worlds/deadline-rush.yaml\n"
           "  - {path: " << src << "/worlds/small-dense.yaml, label: small-dense-voronoi, zones: voronoi}\n"
           "methods:\n"
           "  - {method: cvrp, params: {iterations: 20}}\n"
           "  - vcst-rcp\n"
           "  - {method: relay, params: {iterations: 20}}\n"
           "trials: 2\n"
           "seed: 1\n"
           "simulate: true\n"
           "sim: {dt: 0.5, trajectory_rate: 0.05}\n"
           "replays: none\n";
  }
  for (const char* threads : {"1", "2"}) {
    REQUIRE(sh(bin() + " batch " + dir + "/study.yaml -o " + dir + "/t" + threads + " --threads " +
               threads + " 2>/dev/null") == 0);
  }
  const std::string one = read_file(dir + "/t1/results.csv");
  REQUIRE_FALSE(one.empty());
  CHECK(drop_csv_columns(one, {"planner_seconds"}) ==
        drop_csv_columns(read_file(dir + "/t2/results.csv"), {"planner_seconds"}));
  // The same scenario planned twice gives the same plan bytes but for its wall-clock time.
  for (const char* run : {"a", "b"}) {
    REQUIRE(sh(bin() + " plan worlds/zoned-floors.yaml --seed 3 --method relay --set iterations=20 -o " +
               dir + "/plan-" + run + ".json >/dev/null") == 0);
  }
  auto without_time = [](std::string text) {
    const auto at = text.find("\"planner_seconds\"");
    REQUIRE(at != std::string::npos);
    const auto end = text.find_first_of(",}", at);
    return text.erase(at, end - at);
  };
  CHECK(without_time(read_file(dir + "/plan-a.json")) == without_time(read_file(dir + "/plan-b.json")));
  // Simulated twice, the same log and summary bytes.
  const std::string scenario = dir + "/scenario.json";
  REQUIRE(sh(bin() + " sample worlds/zoned-floors.yaml --seed 3 -o " + scenario + " >/dev/null") == 0);
  for (const char* run : {"a", "b"}) {
    REQUIRE(sh(bin() + " sim " + scenario + " " + dir + "/plan-a.json -o " + dir + "/log-" + run +
               ".jsonl --summary " + dir + "/summary-" + run + ".json --dt 0.25 >/dev/null") == 0);
  }
  const std::string log = read_file(dir + "/log-a.jsonl");
  REQUIRE_FALSE(log.empty());
  CHECK(log == read_file(dir + "/log-b.jsonl"));
  CHECK(read_file(dir + "/summary-a.json") == read_file(dir + "/summary-b.json"));
}

TEST_CASE("batch: the outcome lines count runs not ok by reason kind and failed checks by cause",
          "[batch][text]") {
  using relayfleet::study::ResultRow;
  auto row = [](const std::string& status, const std::string& kind, const std::string& check,
                int plan_violations = 0, int violations = 0) {
    ResultRow r;
    r.status = status;
    r.reason_kind = kind;
    r.check = check;
    r.plan_violations = plan_violations;
    r.violations = violations;
    return r;
  };
  std::vector<ResultRow> rows = {row("ok", "", "pass"), row("ok", "", "")};
  CHECK(relayfleet::study::batch_outcome_text(rows) == "all 2 runs ok\n");
  rows.push_back(row("infeasible", "range", "pass"));
  rows.push_back(row("infeasible", "makespan", "pass"));
  rows.push_back(row("infeasible", "range", "pass"));
  rows.push_back(row("infeasible", "", ""));  // a journal from before kinds were recorded
  rows.push_back(row("ok", "", "fail", 0, 2));
  rows.push_back(row("ok", "", "fail", 1, 1));
  rows.push_back(row("ok", "", "fail"));
  CHECK(relayfleet::study::batch_outcome_text(rows) ==
        "7 of 9 runs not ok: 3 failed check, 2 range, 1 infeasible, 1 makespan\n"
        "3 of 9 runs failed their check: 1 out of tolerance, 1 with plan violations, "
        "1 with simulation violations\n");
  // A plan with status ok that leaves packages undelivered in the simulation is no solution.
  ResultRow partial = row("ok", "", "pass");
  partial.packages = 5;
  partial.delivered = 4;
  rows.push_back(partial);
  CHECK(relayfleet::study::batch_outcome_text(rows) ==
        "8 of 10 runs not ok: 3 failed check, 2 range, 1 infeasible, 1 makespan, 1 not all "
        "delivered\n"
        "3 of 10 runs failed their check: 1 out of tolerance, 1 with plan violations, "
        "1 with simulation violations\n");
}

TEST_CASE("batch: unsupported runs are counted apart from the runs not ok, by method",
          "[batch][text][general]") {
  using relayfleet::study::ResultRow;
  auto row = [](const std::string& status, const std::string& method) {
    ResultRow r;
    r.status = status;
    r.method = method;
    r.check = status == "unsupported" ? "" : "pass";
    r.packages = 3;
    r.delivered = status == "unsupported" ? 0 : 3;
    r.unserved = status == "unsupported" ? 3 : 0;
    return r;
  };
  std::vector<ResultRow> rows = {row("ok", "hungarian"), row("unsupported", "vcst-rcp"),
                                 row("unsupported", "vcst-rcp"), row("unsupported", "gmm-lloyd")};
  CHECK_FALSE(relayfleet::study::is_ok_row(rows[1]));
  CHECK(relayfleet::study::is_unsupported_row(rows[1]));
  CHECK_FALSE(relayfleet::study::is_unsupported_row(rows[0]));
  CHECK(relayfleet::study::batch_outcome_text(rows) ==
        "all 1 runs ok\n"
        "3 of 4 runs unsupported (the method does not plan the scenario): 2 vcst-rcp, 1 gmm-lloyd\n");
  ResultRow late = row("infeasible", "hungarian");
  late.reason_kind = "deadline";
  rows.push_back(late);
  CHECK(relayfleet::study::batch_outcome_text(rows) ==
        "1 of 2 runs not ok: 1 deadline\n"
        "3 of 5 runs unsupported (the method does not plan the scenario): 2 vcst-rcp, 1 gmm-lloyd\n");
}

TEST_CASE("batch: a method's unsupported plan is an unsupported row, not simulated",
          "[batch][general]") {
  using namespace relayfleet;
  const study::Trial trial = study::make_trial("general", 0, testing::general_scenario(3, true));
  study::PipelineOptions options;
  options.simulate = true;
  for (const char* name : {"vcst-rcp", "vcst-geo", "gmm-lloyd"}) {
    INFO(name);
    const study::MethodRun method{name, methods::find_method(name),
                                  methods::default_params(*methods::find_method(name))};
    const study::PipelineResult r = study::run_pipeline(trial, method, options);
    CHECK(r.plan.status == PlanStatus::kUnsupported);
    CHECK_FALSE(r.simulated);
    CHECK(r.passed());
    const study::ResultRow row = study::make_row(trial, method, r);
    CHECK(row.status == "unsupported");
    CHECK(row.reason == r.plan.reason);
    CHECK_FALSE(row.reason.empty());
    CHECK(row.check.empty());
    CHECK(study::is_unsupported_row(row));
    CHECK_FALSE(row.gap.has_value());
  }
}

TEST_CASE("batch: ends with the runs not ok by reason kind, recorded in the table", "[batch]") {
  const std::string dir = relayfleet::testing::temp_path("reason-kinds");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = dir + "/kinds.yaml";
  // hungarian cannot relay: on long-haul some goals lie beyond every robot's range.
  std::ofstream(file) << "name: kinds\nworlds: [" RELAYFLEET_SOURCE_DIR "/worlds/long-haul.yaml]\n"
                      << "methods: [hungarian, hungarian-batched]\ntrials: 2\n";
  REQUIRE(sh(bin() + " batch " + file + " -o " + dir + "/out --threads 1 2>" + dir + "/err.txt") ==
          0);
  const std::string err = read_file(dir + "/err.txt");
  INFO(err);
  // Every run of this table is infeasible for want of range, and says so.
  const std::vector<relayfleet::study::ResultRow> rows =
      relayfleet::study::read_journal(dir + "/out/results.jsonl");
  REQUIRE(rows.size() == 4);
  for (const auto& r : rows) {
    INFO(r.method << " trial " << r.trial << ": " << r.reason);
    CHECK(r.status == "infeasible");
    CHECK(r.reason_kind == "range");
  }
  CHECK_THAT(err, Contains("\nbatch: 4 of 4 runs not ok: 4 range\n"));
  const std::string csv = read_file(dir + "/out/results.csv");
  CHECK_THAT(csv.substr(0, csv.find('\n')), Catch::EndsWith(",reason,reason_kind,robot_kinds,kind_distance,kind_delivered"));
  CHECK_THAT(csv, Contains(",range,,,\n"));  // one robot kind: no kind columns
  // A resumed batch counts the rows it found as well.
  REQUIRE(sh(bin() + " batch " + file + " -o " + dir + "/out 2>" + dir + "/again.txt") == 0);
  CHECK_THAT(read_file(dir + "/again.txt"), Contains("batch: 4 of 4 runs not ok: 4 range\n"));
}

TEST_CASE("text: trimmed numbers drop trailing zeros, as in a time limit of 15.225 s",
          "[batch][text]") {
  using relayfleet::study::trimmed;
  CHECK(trimmed(15.225000000000001, 3) == "15.225");  // relay's auto limit at 30 requests
  CHECK(trimmed(0.25, 3) == "0.25");
  CHECK(trimmed(5.0, 3) == "5");
  CHECK(trimmed(150.0, 3) == "150");
  CHECK(trimmed(7.5, 1) == "7.5");
}
