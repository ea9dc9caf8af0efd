#include "planner/io/jsonl.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "planner/io/input_limits.hpp"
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

int read_json_lines_file(const std::string& path,
                         const std::function<void(const Document&, int line)>& on_line) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError({path, 0, 0, ""}, std::string("cannot read file: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  std::string line;
  int line_no = 0;
  const auto take = [&]() {
    ++line_no;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      on_line(parse_line(line, path, line_no), line_no);
    line.clear();
  };
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError({path, 0, 0, ""}, std::string("cannot read file: ") + std::strerror(errno));
    if (n == 0) break;
    const char* p = buffer;
    const char* end = buffer + n;
    while (p < end) {
      const char* nl =
          static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      line.append(p, nl != nullptr ? nl : end);
      if (line.size() > kMaxJsonLineBytes) {
        throw InputError({path, line_no + 1, 0, ""},
                         "line longer than " + std::to_string(kMaxJsonLineBytes) +
                             " bytes (the limit for one JSON Lines line)");
      }
      if (nl == nullptr) break;
      take();
      p = nl + 1;
    }
  }
  if (!line.empty()) take();
  return line_no;
}

}  // namespace relayfleet::io
