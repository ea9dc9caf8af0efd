#include "planner/io/jsonl.hpp"

#include "planner/io/json_doc.hpp"

namespace relayfleet::io {
namespace {

/// Moves every position in the tree down by `offset` lines.
void shift_lines(DocNode* node, int offset) {
  node->line += offset;
  for (auto& mark : node->key_marks) mark.first += offset;
  for (DocNode& item : node->items) shift_lines(&item, offset);
  for (auto& member : node->members) shift_lines(&member.second, offset);
}

Document parse_line(const std::string& text, const std::string& file, int line) {
  try {
    Document doc = parse_json(text, file);
    shift_lines(&doc.root, line - 1);
    return doc;
  } catch (const InputError& e) {
    InputLocation where = e.where();
    where.line = where.line > 0 ? where.line + line - 1 : line;
    throw InputError(where, e.detail());
  }
}

}  // namespace

std::size_t read_json_lines(const std::string& text, const std::string& file,
                            const std::function<void(const Document&, int line)>& on_line,
                            JsonLinesOptions options) {
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      if (options.skip_partial_tail) return pos;
      end = text.size();
    }
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const Document doc = parse_line(line, file, line_no);
    on_line(doc, line_no);
  }
  return text.size();
}

}  // namespace relayfleet::io
