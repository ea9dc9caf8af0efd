#include "tests/support/doc_commands.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

namespace relayfleet::testing {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

namespace {

bool is_fence(const std::string& trimmed) {
  return trimmed.rfind("```", 0) == 0 || trimmed.rfind("~~~", 0) == 0;
}

// Splits off a shell comment: the first '#' outside quotes that starts a word.
void split_comment(const std::string& line, std::string* text, std::string* comment) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      *text = trim(line.substr(0, i));
      *comment = trim(line.substr(i + 1));
      return;
    }
  }
  *text = trim(line);
  comment->clear();
}

// `relayfleet`, `build/relayfleet`, `/opt/relayfleet/bin/relayfleet`, ...
bool is_relayfleet(const std::string& word) {
  const std::string name = "relayfleet";
  return word == name ||
         (word.size() > name.size() &&
          word.compare(word.size() - name.size() - 1, name.size() + 1, "/" + name) == 0);
}

bool runs_relayfleet(const std::string& text) {
  std::istringstream words(text);
  std::string word;
  words >> word;
  if (is_relayfleet(word)) return true;
  if (word != "parallel") return false;
  while (words >> word)
    if (is_relayfleet(word)) return true;
  return false;
}

bool is_setup(const std::string& text) {
  static const std::regex assignment(R"(^(export\s+)?[A-Za-z_][A-Za-z0-9_]*=.*|^set\s+-.*)");
  return std::regex_match(text, assignment);
}

int expected_exit_of(const std::string& comment) {
  static const std::regex marker(R"(^exit\s+([0-9]+)\b.*)");
  std::smatch m;
  return std::regex_match(comment, m, marker) ? std::stoi(m[1]) : 0;
}

// The lines of one fenced block, already joined, with their first physical line numbers.
struct BlockLine {
  int line;
  std::string raw;
};

void classify_block(const std::string& page, bool synopsis, const std::vector<BlockLine>& block,
                    std::vector<DocLine>* out) {
  std::vector<DocLine> lines;
  bool shows_command = false;
  for (const BlockLine& b : block) {
    DocLine d;
    d.page = page;
    d.line = b.line;
    split_comment(b.raw, &d.text, &d.comment);
    if (d.text.rfind("$ ", 0) == 0) d.text = trim(d.text.substr(2));  // a shell prompt
    if (d.text.empty()) continue;
    d.expected_exit = expected_exit_of(d.comment);
    static const std::regex script(R"(^tools/[^ ]*\.sh\b.*)");
    if (runs_relayfleet(d.text)) {
      d.kind = synopsis ? DocLineKind::kSynopsis : DocLineKind::kCommand;
    } else if (!synopsis && std::regex_match(d.text, script)) {
      d.kind = DocLineKind::kScript;
    } else if (!synopsis && is_setup(d.text)) {
      d.kind = DocLineKind::kSetup;
    } else {
      continue;
    }
    shows_command = shows_command || d.kind != DocLineKind::kSetup;
    lines.push_back(d);
  }
  for (DocLine& d : lines)
    if (shows_command || d.kind != DocLineKind::kSetup) out->push_back(std::move(d));
}

}  // namespace

std::vector<DocLine> doc_lines(const std::string& page, const std::string& markdown) {
  std::vector<DocLine> out;
  std::istringstream in(markdown);
  std::string physical;
  int number = 0;
  bool in_block = false, synopsis = false, continues = false;
  std::size_t first_indent = 0;  // of the block's first line
  std::vector<BlockLine> block;
  while (std::getline(in, physical)) {
    ++number;
    const std::string trimmed = trim(physical);
    if (is_fence(trimmed)) {
      if (in_block) classify_block(page, synopsis, block, &out);
      in_block = !in_block;
      synopsis = in_block && trim(trimmed.substr(3)) == "synopsis";
      block.clear();
      continues = false;
      continue;
    }
    if (!in_block) continue;
    // A continued line, or in a synopsis one indented deeper than the first, extends the line
    // above.
    const std::size_t indent = std::min(physical.find_first_not_of(" \t"), physical.size());
    if (block.empty()) first_indent = indent;
    const bool indented = indent > first_indent;
    std::string part = trimmed;
    const bool next_continues = !part.empty() && part.back() == '\\';
    if (next_continues) part = trim(part.substr(0, part.size() - 1));
    if (!block.empty() && (continues || (synopsis && indented)))
      block.back().raw += " " + part;
    else
      block.push_back({number, part});
    continues = next_continues;
  }
  return out;
}

std::vector<std::vector<std::string>> fenced_blocks(const std::string& markdown,
                                                    const std::string& info) {
  std::vector<std::vector<std::string>> blocks;
  std::istringstream in(markdown);
  bool in_block = false, wanted = false;
  for (std::string physical; std::getline(in, physical);) {
    const std::string trimmed = trim(physical);
    if (is_fence(trimmed)) {
      in_block = !in_block;
      wanted = in_block && trim(trimmed.substr(3)) == info;
      if (wanted) blocks.emplace_back();
    } else if (wanted && !trimmed.empty()) {
      blocks.back().push_back(trimmed);
    }
  }
  return blocks;
}

std::string first_word(const std::string& text) {
  std::istringstream words(text);
  std::string word;
  words >> word;
  return word;
}

}  // namespace relayfleet::testing
