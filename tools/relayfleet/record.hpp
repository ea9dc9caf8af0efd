#pragma once
// Records of measured figures (docs/design.md §8): a Markdown file that starts with the exact
// command that wrote it, the date and the machine, so that a figure in docs/ always names where
// it comes from. `relayfleet bench ... --markdown FILE` writes one; the study scripts stamp their
// pages with machine_description() through `relayfleet bench machine`.

#include <chrono>
#include <string>

namespace relayfleet::cli {

/// The machine this process runs on, one Markdown list item ("- key: value") per line: CPU model
/// (/proc/cpuinfo), logical CPUs online and usable by this process, memory (/proc/meminfo), load
/// average now (/proc/loadavg), OS (uname, /etc/os-release), the compiler and build type of this
/// executable, and the relayfleet version with the git commit of its source tree when git can
/// tell it. A value that cannot be read is "unknown".
std::string machine_description();

/// This process's command line (/proc/self/cmdline), each argument that needs it quoted for a
/// POSIX shell; "relayfleet" when /proc cannot tell.
std::string process_command_line();

/// "2026-12-23 14:50:07 UTC".
std::string utc_timestamp(std::chrono::system_clock::time_point when);

/// What a record holds, beside the machine (read when the record is made).
struct RecordInfo {
  std::string title;         // the heading, e.g. "relayfleet bench cvrp"
  std::string command_line;  // the exact command that produced the figures
  std::chrono::system_clock::time_point started;
  std::chrono::system_clock::time_point finished;
  std::string body;  // the command's output (plain text tables), shown verbatim
};

/// The Markdown text of a record: heading, command, dates and duration, machine, then the body
/// in a text block.
std::string record_markdown(const RecordInfo& info);

/// Writes record_markdown(info) to `path` with io::write_file (atomically; parent folders
/// created). Throws InputError when the file cannot be written.
void write_record(const std::string& path, const RecordInfo& info);

}  // namespace relayfleet::cli
