#pragma once
// Renderer output (docs/design.md §6): RGB images, PNG files and browser-playable MP4 (H.264,
// yuv420p) encoded by the ffmpeg command line on a writer thread. Every file is written to a
// temporary name next to its destination and renamed on success, so a reader never sees half a
// file.

#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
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

/// How VideoWriter encodes (docs/renderer.md gives the measurements behind the defaults).
struct EncoderSettings {
  std::string preset = "veryfast";   // x264 preset, ultrafast .. placebo
  std::string tune = "zerolatency";  // x264 tune (animation, stillimage, ...), "" = none
  int crf = 23;                      // x264 constant rate factor, 0..51: lower = better, bigger
  int threads = 0;                   // x264 threads, 0 = x264's own choice
  int queue_frames = 3;              // frame buffers between write() and the writer thread, >= 1
  bool ssim = false;                 // x264 measures the luma SSIM (a little slower): ssim()
  std::string ffmpeg = "ffmpeg";     // the ffmpeg executable (looked up in PATH)
};

/// The yuv420p planes of an RGB image of even size: Y, then U and V at half resolution, BT.601
/// limited range like ffmpeg's own conversion of rgb24. `planes` holds width * height * 3 / 2
/// bytes.
void rgb_to_yuv420p(const Image& image, std::uint8_t* planes);

/// Encodes frames into an MP4: a writer thread converts each frame to yuv420p and pipes it to
/// `ffmpeg ... -c:v libx264 -pix_fmt yuv420p -movflags +faststart` while the caller draws the
/// next one. Usage: construct, write() or submit() every frame, finish().
class VideoWriter {
 public:
  /// Starts ffmpeg writing to a temporary file next to `path`, and the writer thread. Throws
  /// InputError for odd or non-positive sizes, fps <= 0 or bad settings, RenderError when ffmpeg
  /// cannot be started.
  VideoWriter(std::string path, int width, int height, double fps,
              const EncoderSettings& settings = {});
  /// An unfinished video is abandoned: the writer thread and ffmpeg are stopped and the
  /// temporary file removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Queues a copy of one frame (width x height) for encoding; blocks while the queue is full.
  /// Throws RenderError (and abandons the video) when the frame has the wrong size or ffmpeg has
  /// stopped reading.
  void write(const Image& frame);
  /// write() without the copy: takes the pixels of *frame and leaves it holding a recycled
  /// buffer of the same size (contents unspecified).
  void submit(Image* frame);
  /// Waits for the queued frames, closes the stream, waits for ffmpeg, checks that the file
  /// holds frames_written() H.264 yuv420p frames of the right size, and renames it to the
  /// destination. Throws RenderError (the temporary file is removed).
  void finish();
  int frames_written() const { return frames_; }
  /// With EncoderSettings::ssim, after finish(): x264's mean SSIM of the luma against the
  /// frames written (1 = identical); otherwise -1.
  double ssim() const { return ssim_; }

 private:
  void check_frame(const Image& frame);
  Image take_buffer();  // a free buffer once the queue has room; throws on a writer failure
  void enqueue(Image frame);
  void writer_loop();
  void abandon() noexcept;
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
  bool want_ssim_ = false;
  double ssim_ = -1.0;
  // Shared with the writer thread, under mutex_.
  std::mutex mutex_;
  std::condition_variable ready_;  // a frame was queued, or closing_ / stop_ set
  std::condition_variable room_;   // a buffer came back, or the writer failed
  std::deque<Image> queue_;        // frames waiting for the writer thread, oldest first
  std::vector<Image> free_;        // recycled frame buffers
  int buffers_ = 0;                // frame buffers in existence (at most queue_frames_)
  int queue_frames_ = 1;
  bool closing_ = false;  // no more frames: the thread ends once the queue is empty
  bool stop_ = false;     // abandon: the thread ends now
  std::string error_;     // why the writer thread stopped early, "" = it did not
  std::thread thread_;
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
