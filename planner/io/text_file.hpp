#pragma once
// Whole-file reads and atomic writes, and the load helpers that read and parse a document.

#include <string>

#include "planner/io/doc.hpp"

namespace relayfleet::io {

/// The bytes of the file at `path`. Throws InputError{file = path} "cannot read file: <reason>".
std::string read_text_file(const std::string& path);

/// Replaces the file at `path` with `content`: writes a temporary file in the same directory,
/// flushes it to disk, then renames it over `path`, so readers see the old or the new content and
/// never a partial file. An existing file keeps its permissions. On failure the temporary is
/// removed and InputError{file = path} "cannot write file: <reason>" is thrown.
void write_file_atomic(const std::string& path, const std::string& content);

/// write_file_atomic, creating the parent folders first when needed.
void write_file(const std::string& path, const std::string& content);

/// read_text_file + parse_json.
Document load_json_file(const std::string& path);
/// read_text_file + parse_yaml.
Document load_yaml_file(const std::string& path);

}  // namespace relayfleet::io
