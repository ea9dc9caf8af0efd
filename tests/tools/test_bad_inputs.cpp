// The bad input catalog run end to end: every case of tests/tools/bad_input_cases.cpp through the
// relayfleet executable, and the docs table (docs/formats.md, "Bad input catalog") in step with it.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "tests/support/scenarios.hpp"
#include "tests/tools/bad_input_cases.hpp"

namespace fs = std::filesystem;
using relayfleet::testing::BadInputCase;

namespace {

std::string replaced(std::string s, const std::string& in, const std::string& out) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"{in}", in}, {"{out}", out}}) {
    for (std::size_t at = s.find(from); at != std::string::npos;
         at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

void write_case_file(const fs::path& path, const std::string& content) {
  const std::string sparse = "@sparse:";
  if (content.rfind(sparse, 0) == 0) {
    std::ofstream(path.string()).close();
    fs::resize_file(path, std::stoull(content.substr(sparse.size())));
    return;
  }
  std::ofstream f(path.string(), std::ios::binary);
  f << content;
}

// The ids in the first column of the docs table.
std::set<std::string> documented_ids() {
  std::ifstream docs(std::string(RELAYFLEET_SOURCE_DIR) + "/docs/formats.md");
  std::set<std::string> ids;
  bool in_catalog = false;
  for (std::string line; std::getline(docs, line);) {
    if (line.rfind("## ", 0) == 0) in_catalog = line == "## Bad input catalog";
    if (!in_catalog || line.rfind("| `", 0) != 0) continue;
    const std::size_t end = line.find('`', 3);
    ids.insert(line.substr(3, end - 3));
  }
  return ids;
}

// Generated once: Catch2 reruns the test case for each of its sections.
const std::vector<BadInputCase>& cases() {
  static const std::vector<BadInputCase> all = relayfleet::testing::bad_input_cases();
  return all;
}

struct Run {
  int exit_code = -1;
  std::string err;
  double milliseconds = 0.0;
};

Run run_case(const std::string& args, const fs::path& dir) {
  const std::string err = (dir / "stderr").string();
  const std::string cmd = std::string("cd '") + RELAYFLEET_SOURCE_DIR + "' && '" +
                          RELAYFLEET_BINARY + "' " + args + " >/dev/null 2>'" + err + "'";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const auto stop = std::chrono::steady_clock::now();
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = relayfleet::testing::read_file(err);
  r.milliseconds = std::chrono::duration<double, std::milli>(stop - start).count();
  return r;
}

}  // namespace

TEST_CASE("bad input catalog: every documented case has a test and every test is documented",
          "[tools][bad-input]") {
  std::set<std::string> tested;
  for (const BadInputCase& c : cases()) {
    INFO(c.id);
    CHECK(tested.insert(c.id).second);  // ids are unique
  }
  CHECK(documented_ids() == tested);
}

TEST_CASE("bad input catalog: each case exits 2, names file, position and key, writes nothing",
          "[tools][bad-input]") {
  const fs::path root = relayfleet::testing::temp_path("bad-inputs");
  fs::remove_all(root);
  for (const BadInputCase& c : cases()) {
    SECTION(c.id) {
      const fs::path in = root / c.id / "in";
      const fs::path out = root / c.id / "out";
      fs::create_directories(in);
      fs::create_directories(out);
      for (const auto& [name, content] : c.files) write_case_file(in / name, content);
      const Run r = run_case(replaced(c.args, in.string(), out.string()), root / c.id);
      INFO("relayfleet " << replaced(c.args, in.string(), out.string())
                         << "\nstderr: " << r.err.substr(0, 600));
      CHECK(r.exit_code == 2);
      std::string where = replaced(c.file, in.string(), out.string());
      if (c.line > 0) where += ":" + std::to_string(c.line);
      if (c.column > 0) where += ":" + std::to_string(c.column);
      where += ": ";
      if (!c.key.empty()) where += "'" + c.key + "': ";
      CHECK_THAT(r.err, Catch::Matchers::Contains(where));
      CHECK_THAT(r.err, Catch::Matchers::Contains(replaced(c.message, in.string(), out.string())));
      CHECK(fs::is_empty(out));
      if (std::getenv("RELAYFLEET_PRINT_CATALOG") != nullptr) {
        // The docs table's row: `id` | kind | the message, with the folder shortened to "in/".
        std::string message = r.err.substr(0, r.err.find('\n'));
        for (std::size_t at = message.find(in.string() + "/"); at != std::string::npos;
             at = message.find(in.string() + "/")) {
          message.replace(at, in.string().size() + 1, "");
        }
        if (message.size() > 220) message = message.substr(0, 200) + "...";
        std::cout << "| `" << c.id << "` | " << c.kind << " | `" << message << "` |\n";
      }
      if (c.resource) {
        char figure[160];
        std::snprintf(figure, sizeof figure,
                      "bad-input refusal: %-26s %8.1f ms (process start included)\n", c.id.c_str(),
                      r.milliseconds);
        std::cout << figure;
      }
      fs::remove_all(root / c.id);
    }
  }
}
