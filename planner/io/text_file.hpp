#pragma once
// Whole-file reads and atomic writes, and the load helpers that read and parse a document.

#include <string>
#include <string_view>

#include "planner/io/doc.hpp"
#include "planner/io/input_limits.hpp"

namespace relayfleet::io {

/// The bytes of the file at `path`. Throws InputError{file = path} "cannot read file: <reason>",
/// and refuses a file larger than `limit` from its size before reading it (and one that grows
/// past the limit while it is read: a pipe or a file being written).
std::string read_text_file(const std::string& path, FileLimit limit = kAnyFileLimit);

/// "file is 1073741824 bytes (1024 MiB); a world file is limited to 16777216 bytes (16 MiB)".
std::string size_limit_message(std::uint64_t found, FileLimit limit, bool at_least = false);

/// Replaces the file at `path` with `content`: writes a temporary file in the same directory,
/// flushes it to disk, then renames it over `path`, so readers see the old or the new content and
/// never a partial file. An existing file keeps its permissions. On failure the temporary is
/// removed and InputError{file = path} "cannot write file: <reason>" is thrown.
void write_file_atomic(const std::string& path, const std::string& content);

/// write_file_atomic, creating the parent folders first when needed.
void write_file(const std::string& path, const std::string& content);

/// A file written piece by piece and then put in place at once: the pieces go to a temporary file
/// next to `path` (buffered), commit() flushes it to disk and renames it over `path` (a file
/// replaced keeps its permissions); a writer destroyed uncommitted removes the temporary, so
/// `path` never holds a partial file. Failures throw InputError{file = path} "cannot write
/// file: <reason>" (the temporary removed). write_file_atomic is one write and a commit.
class AtomicFileWriter {
 public:
  /// Opens the temporary file, creating the parent folders first when `create_folders`.
  explicit AtomicFileWriter(std::string path, bool create_folders = true);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view bytes);
  void commit();
  const std::string& path() const { return path_; }
  /// Where the bytes go until commit().
  const std::string& temp_path() const { return temp_path_; }

 private:
  void drain();
  [[noreturn]] void fail(int error);

  std::string path_;
  std::string temp_path_;
  int fd_ = -1;
  std::string buffer_;
};

/// read_text_file + parse_json.
Document load_json_file(const std::string& path, FileLimit limit = kAnyFileLimit);
/// read_text_file + parse_yaml.
Document load_yaml_file(const std::string& path, FileLimit limit = kAnyFileLimit);

}  // namespace relayfleet::io
