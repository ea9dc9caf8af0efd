#pragma once
// The command lines shown in the fenced code blocks of markdown pages, for the test that runs
// every command of README.md and docs/*.md (tests/tools/test_doc_commands.cpp).

#include <string>
#include <vector>

namespace relayfleet::testing {

/// What a logical line of a fenced block is to the doc test.
enum class DocLineKind {
  kCommand,   // its first word is relayfleet (`relayfleet`, `build/relayfleet`, ...), or it is
              // `parallel ...` running one
  kScript,    // its first word is a script of tools/ (`tools/run.sh ...`)
  kSetup,     // `NAME=value`, `export ...` or `set -...` in a block that shows a command
  kSynopsis,  // a relayfleet line of a ```synopsis block: usage notation, not an example
};

/// One logical line of a fenced block: physical lines ending in `\` are joined (in a synopsis
/// block, an indented line continues the one above).
struct DocLine {
  std::string page;  // as given to doc_lines, e.g. "docs/batch.md"
  int line = 0;      // 1-based number of its first physical line
  DocLineKind kind = DocLineKind::kCommand;
  std::string text;       // the shell text, trimmed, without its comment
  std::string comment;    // the trailing `# ...` comment without the '#', trimmed, or ""
  int expected_exit = 0;  // N from a comment that starts with `exit N`, else 0
};

/// The lines of `markdown`'s fenced blocks that are commands, scripts, setup or synopsis, in
/// page order; everything else (prose, YAML, printed output) is left out.
std::vector<DocLine> doc_lines(const std::string& page, const std::string& markdown);

/// The first whitespace-separated word of `text`.
std::string first_word(const std::string& text);

/// `text` without its leading and trailing blanks (spaces, tabs, carriage returns).
std::string trim(const std::string& text);

/// The fenced blocks of `markdown` whose info string is `info` (```yaml: "yaml"), each as its
/// non-blank lines, trimmed, in page order.
std::vector<std::vector<std::string>> fenced_blocks(const std::string& markdown,
                                                    const std::string& info);

}  // namespace relayfleet::testing
