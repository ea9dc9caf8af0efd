// Every command shown in the fenced code blocks of README.md and docs/*.md runs, as a reader would
// type it from the repository root, so that a page cannot drift from the program.
//
// What counts as a command (tests/support/doc_commands.hpp): a logical line (continuations
// ending in `\` joined) whose first word is relayfleet (`build/relayfleet`, `relayfleet`, ...) or
// that is `parallel ...` running it, and every `tools/*.sh` line. Lines of printed output that
// quote a command (`batch: resume with: build/relayfleet ...`) start with another word and are
// output, not commands. In a block that shows a command, `NAME=value`, `export` and `set -...`
// lines run too, in the same shell: later commands of the block use them (`T=$(mktemp -d)`).
//
// How a page runs: its commands and setup lines, in page order, in one bash shell whose working
// folder is a fresh temporary mirror of the repository root, so a command finds the files an
// earlier command of the same page wrote, and paths read exactly as in the docs. The mirror has
// worlds/, configs/, docs/, tests/data/ and tools/ as real folders of symlinked files (a command
// that rewrites a shipped file, such as renderer.md's `--still $D/still.png` into
// docs/figures/limits/, replaces the link by rename and leaves the source tree alone),
// `build/relayfleet` linked to the built executable, `build/` on PATH (a bare `relayfleet` is
// the installed one; here it is the built one) and TMPDIR inside the mirror.
//
// Notation: a bracketed optional part is run when it names no placeholder (`[--set tour=2opt]`,
// `[--require-checks]` are run with) and left out when it does (`[-o DIR]`, `[--threads T]`,
// `[more shard folders ...]`). A comment that starts with `exit N` (`... # exit 2: why`) says the
// command must exit with N; any other command must exit 0. A ```synopsis block is usage notation,
// not an example: for each of its lines, `relayfleet SUB --help` must exit 0 and list every
// option the line names.
//
// Small inputs: kRewrites below shorten a command's work, each with its reason; nothing else
// changes a command. kSkipped lists the commands not run here, each with its reason: no script
// of tools/ shown today is cheap (each sets up, builds, or runs a whole study or the suite), so
// none runs; any other command the test cannot run fails it, with its page and line.

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "tests/support/doc_commands.hpp"
#include "tests/support/process.hpp"
#include "tests/support/scenarios.hpp"

namespace fs = std::filesystem;
using relayfleet::testing::DocLine;
using relayfleet::testing::DocLineKind;
using relayfleet::testing::read_file;

namespace {

// How many commands, of them run here, and synopsis lines the pages show today: fewer means the
// extractor broke or a page lost its examples.
constexpr std::size_t kMinCommands = 36;
constexpr std::size_t kMinRun = 30;
constexpr std::size_t kMinSynopsis = 12;

struct Rewrite {
  const char* page;         // "" for every page
  const char* pattern;      // ECMAScript regex on the command
  const char* replacement;  // with $1, $2, ...
  const char* reason;
};

// Applied in order, to every command they match.
const Rewrite kRewrites[] = {
    {"", R"(--time-limit +[0-9.]+)", "--time-limit 0.2",
     "the searches (cvrp, relay, cvrplib) stop at their time limit; 0.2 s writes the same files"},
    {"", R"(^(\S*relayfleet\s+run\s(?!.*--time-limit).*)$)", "$1 --time-limit 0.2",
     "a run config's `auto` time limit is 5 s or more per searching method"},
    {"", R"(^(\S*relayfleet\s+run\s.*)$)", "$1 --no-render",
     "a run's replays are minutes of CPU (eight H.264 videos); README's `render` line runs one"},
    {"", R"(^(\S*relayfleet\s+bench\s+planner)\b.*)", "$1 --goals 200 --time-limit 0.2",
     "bench's smallest options: its figures are not checked here, only that it runs"},
    {"", R"(^(\S*relayfleet\s+bench\s+sim)\b.*)", "$1 --quick --robots 20", "as above"},
    {"", R"(^(\S*relayfleet\s+bench\s+render)\b.*)", "$1 --quick", "as above"},
    {"", R"(^(\S*relayfleet\s+bench\s+cvrp)\b.*)",
     "$1 --data tests/data/cvrplib/X-n101-k25.vrp --iterations 50", "as above"},
    {"", R"(^(\S*relayfleet\s+bench\s+pdp)\s+--vs-cvrp\b.*)", "$1 --vs-cvrp --time-limit 0.2",
     "as above"},
    {"", R"(^(\S*relayfleet\s+bench\s+pdp)\b(?!.*--vs-cvrp).*)", "$1 --time-limit 0.2",
     "as above: 1,000 x 50 only (without --large)"},
    {"", R"(^(\S*relayfleet\s+bench\s+pdpt\b.*)$)", "$1 --filter R5-",
     "as above: the 5-request instances only (the --time-limit rewrite applies first)"},
    {"docs/cluster.md", R"(configs/paper\.yaml)", "configs/quick.yaml",
     "the paper's study is 700 runs; the quick study has the same form in 40"},
};

// Shell lines run before a page's first command.
const std::map<std::string, std::string> kPageSetup = {
    {"docs/cluster.md", "export SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=2"},  // as in task 1
};

// From the line that reads so on, a page runs afresh in a new mirror: what follows is an
// alternative to the commands above it, not a sequel.
const std::map<std::string, std::string> kFreshFrom = {
    // GNU parallel instead of Slurm, into the same out/paper/shard-*; the block's first line.
    {"docs/cluster.md", "N=8"},
};

struct Skip {
  const char* first_word;
  const char* reason;
};

const Skip kSkipped[] = {
    {"tools/run.sh", "installs packages, builds and runs the full default study: minutes"},
    {"tools/test.sh", "runs the whole test suite, this test included"},
    {"/opt/relayfleet/bin/relayfleet",
     "the installed copy, which `cmake --install` puts in /opt (outside any test's reach); "
     "tests/tools/test_install.sh installs into a temporary prefix and runs the installed "
     "configs/default.yaml (--no-render) from there"},
};

const char* skip_reason(const DocLine& d) {
  for (const Skip& s : kSkipped)
    if (relayfleet::testing::first_word(d.text) == s.first_word) return s.reason;
  return nullptr;
}

bool runnable(const DocLine& d) {
  const std::string word = relayfleet::testing::first_word(d.text);
  return d.kind == DocLineKind::kCommand &&
         (word == "build/relayfleet" || word == "relayfleet" || word == "parallel");
}

// The bracket notation resolved as the header says.
std::string resolve_options(const std::string& text) {
  static const std::regex group(R"(\s*\[([^\[\]]*)\])");
  static const std::regex placeholder(R"(\b[A-Z][A-Z0-9_]*\b|\.\.\.)");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), group);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    out += text.substr(last, it->position() - last);
    const std::string inside = (*it)[1];
    if (!std::regex_search(inside, placeholder)) out += " " + inside;
    last = it->position() + it->length();
  }
  return out + text.substr(last);
}

std::string as_run(const DocLine& d) {
  std::string text = resolve_options(d.text);
  for (const Rewrite& r : kRewrites)
    if (*r.page == '\0' || d.page == r.page)
      text = std::regex_replace(text, std::regex(r.pattern), r.replacement);
  return text;
}

std::vector<DocLine> every_doc_line() {
  std::vector<std::string> pages = {"README.md"};
  std::vector<std::string> docs;
  for (const auto& e : fs::directory_iterator(fs::path(RELAYFLEET_SOURCE_DIR) / "docs"))
    if (e.path().extension() == ".md") docs.push_back("docs/" + e.path().filename().string());
  std::sort(docs.begin(), docs.end());
  pages.insert(pages.end(), docs.begin(), docs.end());
  std::vector<DocLine> all;
  for (const std::string& page : pages) {
    const std::string text = read_file(std::string(RELAYFLEET_SOURCE_DIR) + "/" + page);
    REQUIRE_FALSE(text.empty());
    for (DocLine& d : relayfleet::testing::doc_lines(page, text)) all.push_back(std::move(d));
  }
  return all;
}

std::string where(const DocLine& d) {
  return d.page + ":" + std::to_string(d.line) + ": " + d.text;
}

// Runs `argv` from `dir` with stdout into `out` and stderr into `err`; its exit code.
int run_in(const fs::path& dir, const std::vector<std::string>& argv, const std::string& out,
           const std::string& err) {
  const pid_t pid = relayfleet::testing::spawn(argv, err, [&] {
    if (::chdir(dir.c_str()) != 0 || std::freopen(out.c_str(), "w", stdout) == nullptr)
      ::_exit(126);
  });
  return relayfleet::testing::wait_exit(pid);
}

// A fresh mirror of the repository root, as the header describes.
fs::path make_mirror(const std::string& name) {
  const fs::path root = fs::path(relayfleet::testing::temp_path(name));
  const fs::path source(RELAYFLEET_SOURCE_DIR);
  for (const char* top : {"worlds", "configs", "docs", "tests/data", "tools"}) {
    fs::create_directories(root / top);
    for (const auto& e : fs::recursive_directory_iterator(source / top)) {
      const fs::path to = root / top / fs::relative(e.path(), source / top);
      if (e.is_directory())
        fs::create_directories(to);
      else
        fs::create_symlink(e.path(), to);
    }
  }
  fs::create_directories(root / "build");
  fs::create_symlink(RELAYFLEET_BINARY, root / "build" / "relayfleet");
  fs::create_directories(root / "tmp");
  fs::create_directories(root / ".doc-commands");
  return root;
}

std::string tail(const std::string& text, std::size_t n = 3000) {
  return text.size() <= n ? text : "..." + text.substr(text.size() - n);
}

}  // namespace

TEST_CASE("the doc-command extractor reads blocks, continuations, exit codes and synopses",
          "[docs]") {
  const std::string page =
      "Prose with `relayfleet plan` inline.\n"
      "```sh\n"
      "build/relayfleet sample w.yaml --seed 7 \\\n"
      "    -o s.json   # a comment\n"
      "relayfleet plan s.json -m nope -o p.json  # exit 2: an unknown method\n"
      "T=$(mktemp -d)\n"
      "tools/run.sh\n"
      "cmake --install build\n"
      "```\n"
      "```\n"
      "batch: resume with: build/relayfleet batch b.yaml -o out\n"
      "N=3\n"
      "```\n"
      "   ```synopsis\n"
      "   relayfleet bench  WHAT [--quick]\n"
      "                     [--seconds S]\n"
      "   ```\n";
  const std::vector<DocLine> lines = relayfleet::testing::doc_lines("p.md", page);
  REQUIRE(lines.size() == 5);
  CHECK(lines[0].line == 3);
  CHECK(lines[0].kind == DocLineKind::kCommand);
  CHECK(lines[0].text == "build/relayfleet sample w.yaml --seed 7 -o s.json");
  CHECK(lines[0].comment == "a comment");
  CHECK(lines[0].expected_exit == 0);
  CHECK(lines[1].expected_exit == 2);
  CHECK(lines[2].kind == DocLineKind::kSetup);
  CHECK(lines[3].kind == DocLineKind::kScript);
  CHECK(lines[4].kind == DocLineKind::kSynopsis);
  CHECK(lines[4].line == 15);
  CHECK(lines[4].text == "relayfleet bench  WHAT [--quick] [--seconds S]");
  CHECK(resolve_options("a [-o DIR] [--set tour=2opt] [more ...] [--require-checks]") ==
        "a --set tour=2opt --require-checks");
  DocLine bench;
  bench.page = "README.md";
  bench.text = "build/relayfleet bench    planner";  // aligned as in a table of commands
  CHECK(as_run(bench) == "build/relayfleet bench    planner --goals 200 --time-limit 0.2");
}

TEST_CASE("every command in README.md and docs/*.md is one the doc test can run", "[docs]") {
  const std::vector<DocLine> lines = every_doc_line();
  std::size_t commands = 0, synopsis = 0;
  for (const DocLine& d : lines) {
    INFO(where(d));
    if (d.kind == DocLineKind::kSynopsis) {
      ++synopsis;
      // The subcommand exists and its --help lists every option the line names.
      std::istringstream words(d.text);
      std::string program, sub;
      words >> program >> sub;
      const std::string out = relayfleet::testing::temp_path("help.txt");
      REQUIRE(run_in(RELAYFLEET_SOURCE_DIR, {RELAYFLEET_BINARY, sub, "--help"}, out,
                     out + ".err") == 0);
      const std::string help = read_file(out);
      static const std::regex option(R"((^|[\s\[|])(--?[a-z][a-z0-9-]*))");
      for (auto it = std::sregex_iterator(d.text.begin(), d.text.end(), option);
           it != std::sregex_iterator(); ++it)
        CHECK_THAT(help, Catch::Contains((*it)[2].str()));
    } else if (d.kind != DocLineKind::kSetup) {
      ++commands;
      if (!runnable(d) && skip_reason(d) == nullptr)
        FAIL("no way to run this command: make it runnable or add it to kSkipped with a reason");
    }
  }
  CHECK(commands >= kMinCommands);
  CHECK(synopsis >= kMinSynopsis);
  // Every entry of the tables still meets a command: a page that changed leaves none stale.
  for (const Rewrite& r : kRewrites) {
    INFO("rewrite " << r.pattern << " of page '" << r.page << "'");
    CHECK(std::any_of(lines.begin(), lines.end(), [&](const DocLine& d) {
      return runnable(d) && (*r.page == '\0' || d.page == r.page) &&
             std::regex_search(resolve_options(d.text), std::regex(r.pattern));
    }));
  }
  for (const auto& fresh : kFreshFrom) {
    // (clang 14 cannot capture a structured binding in a lambda.)
    const std::string& page = fresh.first;
    const std::string& text = fresh.second;
    INFO("fresh mirror from '" << text << "' of " << page);
    CHECK(std::any_of(lines.begin(), lines.end(),
                      [&](const DocLine& d) { return d.page == page && d.text == text; }));
  }
}

TEST_CASE("every command in README.md and docs/*.md runs from the repository root",
          "[docs][e2e][slow]") {
  const std::vector<DocLine> lines = every_doc_line();
  // One shell script per page (or per fresh block); each command's exit code into its own file.
  struct Script {
    std::string page;
    bool fresh = false;  // from its page's kFreshFrom line on
    fs::path dir;
    std::string text;
    std::vector<const DocLine*> commands;
  };
  std::vector<Script> scripts;
  for (const DocLine& d : lines) {
    if (d.kind == DocLineKind::kSynopsis || (!runnable(d) && d.kind != DocLineKind::kSetup)) {
      continue;  // checked, or listed as skipped, by the test case above
    }
    const auto from = kFreshFrom.find(d.page);
    const bool new_page = scripts.empty() || scripts.back().page != d.page;
    const bool fresh =
        !new_page && (scripts.back().fresh || (from != kFreshFrom.end() && d.text == from->second));
    if (new_page || scripts.back().fresh != fresh) {
      Script s{d.page,
               fresh,
               make_mirror("docs"),
               "export PATH=\"$PWD/build:$PATH\" TMPDIR=\"$PWD/tmp\"\n",
               {}};
      if (const auto setup = kPageSetup.find(d.page); setup != kPageSetup.end())
        s.text += setup->second + "\n";
      scripts.push_back(std::move(s));
    }
    Script& s = scripts.back();
    s.text += "# " + d.page + ":" + std::to_string(d.line) + "\n";
    if (d.kind == DocLineKind::kSetup) {
      s.text += d.text + "\n";
      continue;
    }
    const std::string id = ".doc-commands/" + std::to_string(d.line);
    // `if` keeps a failing command from ending the shell under a page's own `set -e`; the braces
    // give its redirections to the whole line.
    s.text += "if { " + as_run(d) + "; } >" + id + ".out 2>" + id +
              ".err </dev/null; then echo 0; else echo $?; fi >" + id + ".rc\n";
    s.commands.push_back(&d);
  }
  std::size_t ran = 0;
  for (const Script& s : scripts) {
    std::ofstream(s.dir / ".doc-commands" / "page.sh") << s.text;
    const std::string err = (s.dir / ".doc-commands" / "page.err").string();
    INFO(s.page << " in " << s.dir.string() << "\n" << s.text);
    REQUIRE(run_in(s.dir, {"bash", ".doc-commands/page.sh"}, "/dev/null", err) == 0);
    for (const DocLine* d : s.commands) {
      const std::string id = (s.dir / ".doc-commands" / std::to_string(d->line)).string();
      const std::string rc = read_file(id + ".rc");
      INFO(where(*d) << "\nas run: " << as_run(*d) << "\nstderr: " << tail(read_file(id + ".err")));
      REQUIRE_FALSE(rc.empty());
      CHECK(std::stoi(rc) == d->expected_exit);
      ++ran;
    }
  }
  CHECK(ran >= kMinRun);
}
