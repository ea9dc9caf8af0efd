// Batch studies under faults (docs/batch.md): SIGINT/SIGTERM stop after the runs in progress, a
// full disk or a read-only folder stops with the file and the reason, a second batch on a folder
// is refused; each time the same command resumes to the uninterrupted table.

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "tests/support/process.hpp"
#include "tests/support/scenarios.hpp"
#include "tools/study/batch.hpp"
#include "tools/study/config.hpp"
#include "tools/study/results.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;
namespace study = relayfleet::study;

namespace {

using relayfleet::testing::read_file;
using relayfleet::testing::spawn;
using relayfleet::testing::temp_path;
using relayfleet::testing::wait_exit;
using relayfleet::testing::wait_until;

const std::string kBin = RELAYFLEET_BINARY;
const std::string kQuick = "configs/quick.yaml";  // 40 runs, relative to the source folder

int sh(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The batch's argument list for the quick study into `out` with two threads.
std::vector<std::string> quick_args(const std::string& out) {
  return {kBin, "batch", kQuick, "-o", out, "--threads", "2"};
}

int lines_of(const std::string& path) {
  const std::string text = read_file(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// results.csv without planner_seconds, the one wall-clock column.
std::string table_of(const std::string& out) {
  std::istringstream in(read_file(out + "/results.csv"));
  std::string line, table;
  int drop = -1;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (int i = 0; std::getline(cells, cell, ','); ++i) {
      if (drop < 0 && cell == "planner_seconds") drop = i;
      if (i != drop) table += cell + ",";
    }
    table += "\n";
  }
  return table;
}

// The quick study's table, run once uninterrupted.
const std::string& reference_table() {
  static const std::string table = [] {
    const std::string out = temp_path("reference");
    REQUIRE(sh(kBin + " batch " + kQuick + " -o " + out + " --threads 2 2>/dev/null") == 0);
    return table_of(out);
  }();
  return table;
}

// The journal holds whole rows only, each run once, and every line reads back.
void check_whole_rows(const std::string& out) {
  const std::string text = read_file(out + "/results.jsonl");
  INFO(out);
  CHECK((text.empty() || text.back() == '\n'));
  CHECK(study::read_journal(out + "/results.jsonl").size() ==
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')));
}

// Resumes with the same command and expects the uninterrupted table, every run once.
void check_resume_exact(const std::string& out) {
  REQUIRE(sh(kBin + " batch " + kQuick + " -o " + out + " --threads 2 2>/dev/null") == 0);
  CHECK(table_of(out) == reference_table());
  CHECK(lines_of(out + "/results.jsonl") == 40);
}

}  // namespace

TEST_CASE("batch: SIGTERM and SIGINT stop after the runs in progress and print the resume command",
          "[batch][slow]") {
  for (const int sig : {SIGTERM, SIGINT}) {
    const std::string name = sig == SIGTERM ? "SIGTERM" : "SIGINT";
    INFO(name);
    const std::string out = temp_path("stop"), err = out + ".err";
    const pid_t pid = spawn(quick_args(out), err);
    wait_until([&] { return lines_of(out + "/results.jsonl") >= 3; });
    ::kill(pid, sig);
    CHECK(wait_exit(pid) == 128 + sig);
    const std::string message = read_file(err);
    INFO(message);
    CHECK_THAT(message, Contains(name + " received: no new run starts"));
    CHECK_THAT(message, Contains("batch: stopped by " + name));
    const std::string resume = kBin + " batch " + kQuick + " -o " + out + " --threads 2";
    CHECK_THAT(message, Contains("resume with: " + resume + "\n"));
    check_whole_rows(out);
    const int rows = lines_of(out + "/results.jsonl");
    CHECK(rows < 40);
    CHECK(lines_of(out + "/results.csv") == rows + 1);  // the rows done, with the header
    // The command printed resumes to the uninterrupted table.
    REQUIRE(sh(resume + " 2>/dev/null") == 0);
    CHECK(table_of(out) == reference_table());
    CHECK(lines_of(out + "/results.jsonl") == 40);
  }
}

// A study whose runs take about a second each (the large warehouse, simulated with 1,000 pose
// samples per simulated second), so that a second signal comes while runs are in progress and
// not after they have ended: 5 methods x 2 trials.
std::string slow_config() {
  const std::string path = temp_path("slow.yaml");
  std::ofstream(path) << "name: slow\n"
                         "worlds: [" RELAYFLEET_SOURCE_DIR "/worlds/large-warehouse.yaml]\n"
                         "methods: [hungarian, hungarian-batched, vcst-geo, vcst-rcp, gmm-lloyd]\n"
                         "trials: 2\n"
                         "seed: 1000\n"
                         "simulate: true\n"
                         "sim: {dt: 0.1, trajectory_rate: 1000}\n";
  return path;
}

TEST_CASE("batch: a second SIGTERM stops at once, leaving whole rows only", "[batch][slow]") {
  const std::string config = slow_config();
  const std::string out = temp_path("twice"), err = out + ".err";
  const pid_t pid = spawn({kBin, "batch", config, "-o", out, "--threads", "2"}, err);
  wait_until([&] { return lines_of(out + "/results.jsonl") >= 2; });
  ::kill(pid, SIGTERM);
  wait_until([&] { return read_file(err).find("SIGTERM received") != std::string::npos; });
  ::kill(pid, SIGTERM);
  CHECK(wait_exit(pid) == 128 + SIGTERM);
  INFO(read_file(err));
  CHECK_THAT(read_file(err), Contains("SIGTERM again: stopped at once"));
  check_whole_rows(out);
  const int rows = lines_of(out + "/results.jsonl");
  CHECK(rows < 10);
  // The same command finishes the study, each run once.
  REQUIRE(sh(kBin + " batch " + config + " -o " + out + " --threads 2 2>/dev/null") == 0);
  check_whole_rows(out);
  CHECK(lines_of(out + "/results.jsonl") == 10);
}

TEST_CASE("batch: a stop lets every run in progress finish and journal its row", "[batch][slow]") {
  const study::BatchConfig config = study::load_batch_config(RELAYFLEET_SOURCE_DIR "/" + kQuick);
  // With two threads the other thread is often in a run when the stop comes; that run must be
  // journalled. Runs of the quick study take milliseconds, so try until this case is seen.
  int with_one_running = 0;
  for (int attempt = 0; attempt < 100 && with_one_running < 2; ++attempt) {
    const std::string out = temp_path("control");
    study::BatchControl control;
    std::size_t in_progress = 0;
    study::BatchHooks hooks;
    hooks.control = &control;
    hooks.progress = [&](const study::BatchProgress& p) {
      if (p.done == 3) in_progress = control.request_stop();
    };
    const study::BatchSummary s = study::run_batch(config, out, 2, {}, hooks);
    CHECK(s.stopped);
    CHECK(in_progress <= 1);
    CHECK(s.ran == 3 + in_progress);
    CHECK(study::read_journal(out + "/results.jsonl").size() == 3 + in_progress);
    CHECK(lines_of(out + "/results.csv") == static_cast<int>(4 + in_progress));
    with_one_running += in_progress == 1 ? 1 : 0;
  }
  CHECK(with_one_running > 0);
}

TEST_CASE("batch: a full disk (ulimit -f) stops with the file and the reason, and resumes exactly",
          "[batch][slow]") {
  const std::string out = temp_path("full"), err = out + ".err";
  constexpr rlim_t kLimit = 10000;  // bytes: the journal of the quick study is about 21 kB
  const pid_t pid = spawn(quick_args(out), err, [] {
    const rlimit limit{kLimit, kLimit};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  CHECK(wait_exit(pid) == 1);
  const std::string message = read_file(err);
  INFO(message);
  CHECK_THAT(message,
             Contains("error: cannot append to " + out + "/results.jsonl: File too large"));
  CHECK_THAT(message, Contains("resume with: " + kBin + " batch " + kQuick + " -o " + out));
  // The row that did not fit was cut off: whole rows only, within the limit.
  CHECK(fs::file_size(out + "/results.jsonl") <= kLimit);
  CHECK(lines_of(out + "/results.jsonl") > 0);
  check_whole_rows(out);
  CHECK_FALSE(fs::exists(out + "/results.csv"));
  check_resume_exact(out);
}

TEST_CASE("journal: after a failed append every later append reports the first cause",
          "[batch]") {
  // With two threads, the thread that meets the full disk and the one that tries next race to
  // report; either way the user must read the cause, not "an earlier append failed".
  const std::string path = temp_path("journal-limit") + ".jsonl";
  study::ResultRow row;
  row.world = "w";
  row.method = "m";
  row.status = "ok";
  rlimit saved{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  std::string first, second;
  {
    study::Journal journal(path);
    const rlimit small{2000, saved.rlim_max};
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    for (int k = 0; k < 1000 && first.empty(); ++k) {
      row.trial = k;
      try {
        journal.append(row);
      } catch (const study::OutputError& e) {
        first = e.what();
      }
    }
    try {
      journal.append(row);
    } catch (const study::OutputError& e) {
      second = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
  }
  ::signal(SIGXFSZ, old_handler);
  CHECK_THAT(first, Contains("cannot append to " + path + ": File too large"));
  CHECK(second == first);
  // Whole rows only, within the limit.
  const std::string text = read_file(path);
  CHECK(text.size() <= 2000);
  CHECK((!text.empty() && text.back() == '\n'));
  CHECK(study::read_journal(path).size() ==
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')));
}

TEST_CASE("batch: a partial last row left in the journal is cut off and redone", "[batch][slow]") {
  const std::string whole = temp_path("whole");
  REQUIRE(sh(kBin + " batch " + kQuick + " -o " + whole + " --threads 2 2>/dev/null") == 0);
  const std::string journal = read_file(whole + "/results.jsonl");
  std::size_t cut = 0;
  for (int row = 0; row < 7; ++row) cut = journal.find('\n', cut) + 1;
  cut += 40;  // into the eighth row
  std::ofstream(whole + "/results.jsonl", std::ios::binary | std::ios::trunc)
      << journal.substr(0, cut);
  fs::remove(whole + "/results.csv");
  check_resume_exact(whole);
}

TEST_CASE("batch: a folder that turns read-only stops with the file and the reason, then resumes",
          "[batch][slow]") {
  // Root ignores permissions: as root the batch runs as nobody (setpriv, util-linux).
  std::vector<std::string> as_user;
  if (::geteuid() == 0) {
    as_user = {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
    INFO("as root the batch must run as nobody: setpriv (util-linux, installed by "
         "tools/setup.sh), and the binary reachable by that user");
    REQUIRE(sh("setpriv --reuid=65534 --regid=65534 --clear-groups " + kBin +
               " --version >/dev/null 2>&1") == 0);
  }
  const std::string dir = temp_path("readonly");
  const std::string out = dir + "/out", err = dir + "/err";
  fs::create_directories(out);
  if (::geteuid() == 0) {
    REQUIRE(::chown(dir.c_str(), 65534, 65534) == 0);
    REQUIRE(::chown(out.c_str(), 65534, 65534) == 0);
  }
  auto batch = [&] {
    std::vector<std::string> argv = as_user;
    for (const std::string& a : quick_args(out)) argv.push_back(a);
    return spawn(argv, err);
  };
  // Read-only from the start: nothing can be created, the lock file first.
  REQUIRE(::chmod(out.c_str(), 0555) == 0);
  CHECK(wait_exit(batch()) == 1);
  INFO(read_file(err));
  CHECK_THAT(read_file(err),
             Contains("error: cannot create " + out + "/batch.lock: Permission denied"));
  CHECK_FALSE(fs::exists(out + "/results.jsonl"));
  // Read-only while it runs: the journal (open) takes every row, results.csv cannot be created.
  REQUIRE(::chmod(out.c_str(), 0755) == 0);
  const pid_t pid = batch();
  wait_until([&] { return lines_of(out + "/results.jsonl") >= 2; });
  REQUIRE(::chmod(out.c_str(), 0555) == 0);
  CHECK(wait_exit(pid) == 1);
  INFO(read_file(err));
  CHECK_THAT(read_file(err), Contains(out + "/results.csv: cannot write file: Permission denied"));
  CHECK_THAT(read_file(err), Contains("resume with: "));
  check_whole_rows(out);
  REQUIRE(::chmod(out.c_str(), 0755) == 0);
  // Writable again, the same command as the same user finishes the table.
  std::vector<std::string> argv = as_user;
  for (const std::string& a : quick_args(out)) argv.push_back(a);
  CHECK(wait_exit(spawn(argv, err)) == 0);
  CHECK(table_of(out) == reference_table());
  CHECK(lines_of(out + "/results.jsonl") == 40);
}

TEST_CASE("batch: a second batch on a folder in use is refused, naming the folder and the holder",
          "[batch][slow]") {
  const std::string out = temp_path("busy"), err = out + ".err";
  const pid_t first = spawn({kBin, "batch", kQuick, "-o", out, "--threads", "1"}, err);
  const std::string holder = "pid " + std::to_string(first) + " on ";
  wait_until([&] { return read_file(out + "/batch.lock").rfind(holder, 0) == 0; });
  const std::string second_err = out + ".second.err";
  CHECK(sh(kBin + " batch " + kQuick + " -o " + out + " 2>" + second_err) == 1);
  INFO(read_file(second_err));
  CHECK_THAT(read_file(second_err),
             Contains("error: " + out + " is in use by another batch (" + holder));
  // Another shard of the study in its own folder is not affected.
  CHECK(sh(kBin + " batch " + kQuick + " -o " + out + "-shard2 --shard 2/2 2>/dev/null") == 0);
  // A holder killed with SIGKILL leaves no stale lock: the same command resumes.
  ::kill(first, SIGKILL);
  wait_exit(first);
  check_whole_rows(out);
  check_resume_exact(out);
}

TEST_CASE("batch: the folder lock is exclusive while held and free once released", "[batch]") {
  const std::string dir = temp_path("lock");
  fs::create_directories(dir);
  {
    const study::FolderLock held(dir);
    // flock locks belong to the open file, so a second lock in this process is refused too.
    try {
      const study::FolderLock again(dir);
      FAIL("a second lock on a held folder was granted");
    } catch (const study::FolderBusyError& e) {
      CHECK_THAT(e.what(),
                 Contains(dir + " is in use by another batch (pid " + std::to_string(::getpid())));
    }
  }
  CHECK_NOTHROW(study::FolderLock(dir));
  // A folder where the lock file cannot be created is an output error with the reason.
  CHECK_THROWS_AS(study::FolderLock(dir + "/missing/folder"), study::OutputError);
}
