#pragma once
// Renderer output (docs/design.md §6): RGB images, PNG files and browser-playable MP4 (H.264, yuv420p)
// encoded by the ffmpeg command line. Every file is written to a temporary name next to its
// destination and renamed on success, so a reader never sees half a file.

#include <sys/types.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace relayfleet::render {

/// A failure of the rendering machinery itself (no GL context, ffmpeg missing or failing, a
/// file that cannot be written). Bad options are InputError (planner/core/error.hpp) instead.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An RGB24 image, top row first, no row padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3U;
  }
};

/// Writes `image` as a PNG at `path` (temporary file + rename). Throws RenderError.
void write_png(const std::string& path, const Image& image);

/// Throws InputError naming `key` unless width and height are positive and even (H.264 with
/// yuv420p subsamples chroma 2x2).
void require_even_size(int width, int height, const std::string& key);

/// Encodes frames into an MP4 by piping raw RGB24 to `ffmpeg ... -c:v libx264 -preset veryfast
/// -pix_fmt yuv420p -movflags +faststart`. Usage: construct, write() every frame, finish().
class VideoWriter {
 public:
  /// Starts ffmpeg writing to a temporary file next to `path`. Throws InputError for odd or
  /// non-positive sizes or fps <= 0, RenderError when ffmpeg cannot be started.
  VideoWriter(std::string path, int width, int height, double fps);
  /// An unfinished video is abandoned: ffmpeg is stopped and the temporary file removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame; it must be width x height. Throws RenderError when ffmpeg has failed.
  void write(const Image& frame);
  /// Closes the stream, waits for ffmpeg, checks that the file holds frames_written() H.264
  /// frames of the right size, and renames it to the destination. Throws RenderError (the
  /// temporary file is removed).
  void finish();
  int frames_written() const { return frames_; }

 private:
  void abandon();
  [[noreturn]] void fail(const std::string& what);  // abandon, then throw with ffmpeg's stderr

  std::string path_;
  std::string temp_path_;
  int log_fd_ = -1;  // unlinked temporary file holding ffmpeg's stderr, for error messages
  int width_ = 0;
  int height_ = 0;
  int frames_ = 0;
  int pipe_fd_ = -1;
  pid_t pid_ = -1;
  bool finished_ = false;
};

/// What ffprobe says about the first video stream of a file.
struct VideoInfo {
  std::string codec;    // e.g. "h264"
  std::string pix_fmt;  // e.g. "yuv420p"
  int width = 0;
  int height = 0;
  long frames = -1;  // decoded frames with decode = true, else the container's count
};

/// Runs ffprobe on `path`; with `decode` it decodes every frame to count them (slow, exact),
/// otherwise it reads the container's frame count. Throws RenderError.
VideoInfo probe_video(const std::string& path, bool decode);

}  // namespace relayfleet::render
