#include "planner/io/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "planner/io/json_doc.hpp"
#include "planner/io/yaml_doc.hpp"

namespace relayfleet::io {
namespace {

[[noreturn]] void fail_io(const std::string& path, const std::string& what, int error) {
  throw InputError(InputLocation{path, 0, 0, ""}, what + ": " + std::strerror(error));
}

// Writes all of `content`, retrying short writes and interrupted calls; false with errno set.
bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Creates a new temporary file next to `path` (so the rename stays on one file system) and
// returns its descriptor, or -1 with errno set.
int create_temporary(const std::string& path, std::string* temp_path) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    *temp_path = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    const int fd = ::open(temp_path->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

}  // namespace

std::string size_limit_message(std::uint64_t found, FileLimit limit, bool at_least) {
  const auto mib = [](std::uint64_t bytes) {
    return std::to_string((bytes + kMiB / 2) / kMiB) + " MiB";
  };
  return std::string("file is ") + (at_least ? "more than " : "") + std::to_string(found) +
         " bytes (" + mib(found) + "); " + limit.what + " is limited to " +
         std::to_string(limit.max_bytes) + " bytes (" + mib(limit.max_bytes) + ")";
}

std::string read_text_file(const std::string& path, FileLimit limit) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_io(path, "cannot read file", errno);
  std::string content;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && st.st_size > 0) {
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > limit.max_bytes) {
      ::close(fd);
      throw InputError(InputLocation{path, 0, 0, ""}, size_limit_message(size, limit));
    }
    content.reserve(static_cast<std::size_t>(st.st_size));
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      fail_io(path, "cannot read file", error);
    }
    content.append(buffer, static_cast<std::size_t>(n));
    if (content.size() > limit.max_bytes) {
      ::close(fd);
      throw InputError(InputLocation{path, 0, 0, ""},
                       size_limit_message(limit.max_bytes, limit, /*at_least=*/true));
    }
  }
  ::close(fd);
  return content;
}

namespace {

void create_parent(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      throw InputError({path, 0, 0, ""}, "cannot create folder " + parent.string() + ": " + ec.message());
    }
  }
}

constexpr std::size_t kWriteBuffer = 1 << 20;  // bytes gathered before each write

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFileWriter file(path, /*create_folders=*/false);
  file.write(content);
  file.commit();
}

void write_file(const std::string& path, const std::string& content) {
  create_parent(path);
  write_file_atomic(path, content);
}

AtomicFileWriter::AtomicFileWriter(std::string path, bool create_folders)
    : path_(std::move(path)) {
  if (create_folders) create_parent(path_);
  fd_ = create_temporary(path_, &temp_path_);
  if (fd_ < 0) fail_io(path_, "cannot write file", errno);
  // Keep the permissions of a file being replaced; a new file gets 0666 less the umask.
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::fchmod(fd_, st.st_mode & 07777);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temp_path_.c_str());
  }
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (buffer_.size() + bytes.size() < kWriteBuffer) {
    buffer_.append(bytes);
    return;
  }
  // Large pieces (a whole file at once) go straight to the file, not through the buffer.
  drain();
  if (!write_all(fd_, bytes)) fail(errno);
}

void AtomicFileWriter::drain() {
  if (!write_all(fd_, buffer_)) fail(errno);
  buffer_.clear();
}

void AtomicFileWriter::fail(int error) {
  ::close(fd_);
  fd_ = -1;
  ::unlink(temp_path_.c_str());
  fail_io(path_, "cannot write file", error);
}

void AtomicFileWriter::commit() {
  drain();
  if (::fsync(fd_) != 0) fail(errno);
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 || ::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp_path_.c_str());
    fail_io(path_, "cannot write file", error);
  }
}

Document load_json_file(const std::string& path, FileLimit limit) {
  return parse_json(read_text_file(path, limit), path);
}

Document load_yaml_file(const std::string& path, FileLimit limit) {
  return parse_yaml(read_text_file(path, limit), path);
}

}  // namespace relayfleet::io
