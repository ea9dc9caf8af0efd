// Records of measured figures (tools/relayfleet/record.hpp): command, date, machine, atomically.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/scenarios.hpp"
#include "tools/relayfleet/record.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using relayfleet::testing::read_file;
namespace fs = std::filesystem;
namespace cli = relayfleet::cli;

TEST_CASE("record: machine description names CPU, cores, memory, OS, compiler, build, version",
          "[record]") {
  const std::string m = cli::machine_description();
  for (const char* key : {"- CPU: ", "- cores: ", "- memory: ", "- load average: ", "- OS: ",
                          "- compiler: ", "- build: ", "- relayfleet: "}) {
    CHECK_THAT(m, Contains(key));
  }
  // On Linux the CPU model and the memory are read from /proc, not left unknown.
  CHECK_THAT(m, !Contains("- CPU: unknown"));
  CHECK(std::regex_search(m, std::regex("- memory: [0-9]+\\.[0-9] GiB")));
  CHECK(std::regex_search(m, std::regex("- cores: [1-9][0-9]* logical CPUs online")));
}

TEST_CASE("record: the text starts with the command, then the dates, the machine and the body",
          "[record]") {
  using namespace std::chrono;
  const system_clock::time_point start = sys_days{year{2026} / 12 / 23} + hours{14} + minutes{5};
  const cli::RecordInfo info{"relayfleet bench cvrp", "build/relayfleet bench cvrp --quick", start,
                             start + seconds{75}, "instance  gap_pct\nX-n101  0.000\n"};
  const std::string text = cli::record_markdown(info);
  CHECK_THAT(text, StartsWith("# relayfleet bench cvrp\n"));
  const auto command = text.find("```sh\nbuild/relayfleet bench cvrp --quick\n```");
  const auto date =
      text.find("Started 2026-12-23 14:05:00 UTC, finished 2026-12-23 14:06:15 UTC (75 s)");
  const auto machine = text.find("- CPU: ");
  const auto body = text.find("```text\ninstance  gap_pct\nX-n101  0.000\n```\n");
  REQUIRE(command != std::string::npos);
  REQUIRE(date != std::string::npos);
  REQUIRE(machine != std::string::npos);
  REQUIRE(body != std::string::npos);
  CHECK(command < date);
  CHECK(date < machine);
  CHECK(machine < body);
}

TEST_CASE("record: write_record replaces the file atomically, as a new file", "[record]") {
  const fs::path dir = relayfleet::testing::temp_path("record-dir");
  fs::create_directories(dir / "old");
  const fs::path path = dir / "bench.md";
  std::ofstream(path) << "old figures\n";
  // A hard link keeps the old file: a writer that truncated and rewrote it in place would change
  // what the link shows, one that renames a new file over the path does not.
  fs::create_hard_link(path, dir / "old" / "bench.md");
  const auto now = std::chrono::system_clock::now();
  cli::write_record(path.string(), {"relayfleet bench sim", "relayfleet bench sim --quick", now,
                                    now, "new figures\n"});
  CHECK(read_file((dir / "old" / "bench.md").string()) == "old figures\n");
  CHECK_THAT(read_file(path.string()), Contains("new figures"));
  CHECK_THAT(read_file(path.string()), Contains("relayfleet bench sim --quick"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 2);  // bench.md and old/: no temporary left behind
  // Parent folders are created.
  cli::write_record((dir / "a" / "b" / "c.md").string(), {"t", "c", now, now, ""});
  CHECK(fs::is_regular_file(dir / "a" / "b" / "c.md"));
}

TEST_CASE("record: bench --markdown writes the exact command line it was run with",
          "[record][e2e]") {
  const std::string file = relayfleet::testing::temp_path("machine record.md");
  const std::string out = relayfleet::testing::temp_path("machine-stdout");
  const std::string cmd = std::string("cd '") + RELAYFLEET_SOURCE_DIR + "' && '" +
                          RELAYFLEET_BINARY + "' bench machine --markdown '" + file + "' >'" + out +
                          "' 2>/dev/null";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const std::string text = read_file(file);
  CHECK_THAT(text, StartsWith("# relayfleet bench machine\n"));
  // The file's name has a space: the command line quotes it so that it can be pasted back.
  CHECK_THAT(text, Contains(" bench machine --markdown '" + file + "'\n```"));
  CHECK(std::regex_search(text, std::regex("Started 20[0-9]{2}-[0-9]{2}-[0-9]{2} [0-9:]{8} UTC")));
  // What the command printed is the record's body, and it is the machine description.
  CHECK_THAT(text, Contains("```text\n" + read_file(out) + "```"));
  CHECK_THAT(read_file(out), Contains("- CPU: "));
}
