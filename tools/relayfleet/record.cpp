// Records of measured figures: command, date, machine, then the figures.

#include "tools/relayfleet/record.hpp"

#include <sched.h>
#include <sys/utsname.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "planner/io/text_file.hpp"
#include "tools/relayfleet/version.hpp"
#include "tools/study/text.hpp"

#ifndef RELAYFLEET_BUILD_TYPE
#define RELAYFLEET_BUILD_TYPE ""
#endif
#ifndef RELAYFLEET_SOURCE_DIR
#define RELAYFLEET_SOURCE_DIR ""
#endif

namespace relayfleet::cli {
namespace {

// The value after "KEY" and ':' (or '=') on the first line of `path` that starts with KEY.
std::string field_of(const std::string& path, const std::string& key, char separator) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    const std::size_t at = line.find(separator, key.size());
    if (at == std::string::npos) continue;
    std::string value = line.substr(at + 1);
    const std::size_t first = value.find_first_not_of(" \t\"");
    const std::size_t last = value.find_last_not_of(" \t\"");
    return first == std::string::npos ? "" : value.substr(first, last - first + 1);
  }
  return "";
}

std::string or_unknown(const std::string& s) { return s.empty() ? "unknown" : s; }

// The first line `command` prints, "" when it fails.
std::string first_output_line(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = ::pclose(pipe);
  if (status != 0) return "";
  const std::size_t end = out.find('\n');
  return end == std::string::npos ? out : out.substr(0, end);
}

std::string shell_quote(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") == std::string::npos;
  if (plain) return arg;
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string memory() {
  const std::string kb = field_of("/proc/meminfo", "MemTotal", ':');
  if (kb.empty()) return "unknown";
  return study::fixed(std::stod(kb) / (1024.0 * 1024.0), 1) + " GiB";
}

std::string operating_system() {
  std::string os = field_of("/etc/os-release", "PRETTY_NAME", '=');
  utsname u{};
  if (::uname(&u) == 0) {
    os += (os.empty() ? "" : ", ") + std::string(u.sysname) + " " + u.release + " " + u.machine;
  }
  return or_unknown(os);
}

std::string compiler() {
#if defined(__clang__)
  return "Clang " __clang_version__;
#elif defined(__GNUC__)
  return "GCC " __VERSION__;
#else
  return "unknown";
#endif
}

std::string build_type() {
  std::string type = RELAYFLEET_BUILD_TYPE;
#ifdef NDEBUG
  type += type.empty() ? "assertions off" : " (assertions off)";
#else
  type += type.empty() ? "assertions on" : " (assertions on)";
#endif
  return type;
}

// The version, and the commit of the source tree this executable was built from when git finds
// it (an installed copy far from its sources has none).
std::string version() {
  std::string v = std::string(kVersion);
  const std::string dir = RELAYFLEET_SOURCE_DIR;
  if (dir.empty()) return v;
  const std::string git = "git -C " + shell_quote(dir) + " ";
  const std::string commit = first_output_line(git + "rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return v;
  const std::string changes =
      first_output_line(git + "status --porcelain --untracked-files=no 2>/dev/null");
  return v + ", commit " + commit + (changes.empty() ? "" : " with uncommitted changes");
}

std::string cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int usable = ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  return std::to_string(std::thread::hardware_concurrency()) + " logical CPUs online" +
         (usable > 0 ? ", " + std::to_string(usable) + " usable by this process" : "");
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " / " + five + " / " + fifteen + " (1 / 5 / 15 min, when written)";
}

}  // namespace

std::string machine_description() {
  std::ostringstream out;
  out << "- CPU: " << or_unknown(field_of("/proc/cpuinfo", "model name", ':')) << "\n"
      << "- cores: " << cpus() << "\n"
      << "- memory: " << memory() << "\n"
      << "- load average: " << load_average() << "\n"
      << "- OS: " << operating_system() << "\n"
      << "- compiler: " << compiler() << "\n"
      << "- build: " << build_type() << "\n"
      << "- relayfleet: " << version() << "\n";
  return out.str();
}

std::string process_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string line;
  for (std::string arg; std::getline(in, arg, '\0');) {
    line += (line.empty() ? "" : " ") + shell_quote(arg);
  }
  return line.empty() ? "relayfleet" : line;
}

std::string utc_timestamp(std::chrono::system_clock::time_point when) {
  const std::time_t t = std::chrono::system_clock::to_time_t(when);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

std::string record_markdown(const RecordInfo& info) {
  const double seconds = std::chrono::duration<double>(info.finished - info.started).count();
  std::ostringstream out;
  out << "# " << info.title << "\n\n"
      << "Written by this command (rerun it to refresh this file; do not edit it by hand):\n\n"
      << "```sh\n"
      << info.command_line << "\n```\n\n"
      << "Started " << utc_timestamp(info.started) << ", finished " << utc_timestamp(info.finished)
      << " (" << study::fixed(seconds, 0) << " s).\n\n"
      << "Machine:\n\n"
      << machine_description() << "\n"
      << "```text\n"
      << info.body << (info.body.empty() || info.body.back() == '\n' ? "" : "\n") << "```\n";
  return out.str();
}

void write_record(const std::string& path, const RecordInfo& info) {
  io::write_file(path, record_markdown(info));
}

}  // namespace relayfleet::cli
