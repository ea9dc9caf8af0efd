#pragma once
// JSON Lines (one JSON value per line) read line by line, every error naming the line of the file.

#include <cstddef>
#include <functional>
#include <string>

#include "planner/io/doc.hpp"

namespace relayfleet::io {

struct JsonLinesOptions {
  /// A last line without its '\n' is left unread (a writer was killed in the middle of it)
  /// instead of being parsed.
  bool skip_partial_tail = false;
};

/// Parses each non-blank line of `text` as its own document (positions are those of the file:
/// line L of the file is line L in every error) and hands it to `on_line` with its line
/// number. Returns the number of bytes of `text` that were read (all of it, unless a partial
/// last line was skipped). Throws InputError naming `file`, line, column and key.
std::size_t read_json_lines(const std::string& text, const std::string& file,
                            const std::function<void(const Document&, int line)>& on_line,
                            JsonLinesOptions options = {});

/// read_json_lines over the file at `path`, read as a stream: memory is one line (at most
/// kMaxJsonLineBytes; a longer line is refused naming its line number) plus a 64 KiB buffer,
/// whatever the size of the file. Returns the number of lines read.
int read_json_lines_file(const std::string& path,
                         const std::function<void(const Document&, int line)>& on_line);

}  // namespace relayfleet::io
