#pragma once
// Internal to render/: the child processes of video output (ffmpeg, ffprobe), started without a
// shell. POSIX only.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace relayfleet::render {

/// An unlinked temporary file for a child's stderr (no pipe that could fill up); throws
/// RenderError.
int open_log_file();
/// The last `limit` characters written to a file from open_log_file, trailing newlines dropped.
std::string read_log(int fd, std::size_t limit = 2000);
/// Starts argv[0] from PATH with the given descriptors as its stdin/stdout/stderr (-1 =
/// inherit); throws RenderError naming the program when it cannot be started.
pid_t spawn(const std::vector<std::string>& argv, int in_fd, int out_fd, int err_fd);
/// Exit status of the child, -1 when it was killed or could not be waited for.
int wait_for(pid_t pid);
/// Writes everything or returns false (a closed reader gives false, never SIGPIPE).
bool write_all(int fd, const std::uint8_t* data, std::size_t size);
/// Runs a command and returns its standard output; throws RenderError when it fails.
std::string run_capture(const std::vector<std::string>& argv);

}  // namespace relayfleet::render
