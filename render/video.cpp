#include "render/video.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <png.h>
#include <sstream>
#include <system_error>

#include "planner/core/error.hpp"
#include "render/subprocess.hpp"

namespace relayfleet::render {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> temp_counter{0};

// An InputError location that names only the option at fault.
InputLocation at_key(const std::string& key) {
  InputLocation where;
  where.key = key;
  return where;
}

// "<dir>/.<name>.tmp-<pid>-<n><ext>": hidden, next to the destination so that the final rename
// stays on one file system (atomic), and unique across threads and processes. `ext` keeps the
// real extension last for tools that look at it.
std::string temp_name(const std::string& path, const std::string& ext) {
  const fs::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(temp_counter.fetch_add(1)) + ext;
  return (p.parent_path() / name).string();
}

void commit(const std::string& temp, const std::string& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw RenderError("cannot rename the finished file to '" + path + "': " + ec.message());
  }
}

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

// "... SSIM Mean Y:0.9876543 (19.08db)" in x264's summary; -1 when absent.
double parse_ssim(const std::string& log) {
  const std::string tag = "SSIM Mean Y:";
  const auto at = log.rfind(tag);
  return at == std::string::npos ? -1.0 : std::strtod(log.c_str() + at + tag.size(), nullptr);
}

}  // namespace

void rgb_to_yuv420p(const Image& image, std::uint8_t* planes) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat yuv(image.height * 3 / 2, image.width, CV_8UC1, planes);
  cv::cvtColor(rgb, yuv, cv::COLOR_RGB2YUV_I420);
}

void require_even_size(int width, int height, const std::string& key) {
  if (width > 0 && height > 0 && width % 2 == 0 && height % 2 == 0) return;
  throw InputError(at_key(key), "video size " + std::to_string(width) + "x" +
                                    std::to_string(height) +
                                    " must be positive and even (H.264 yuv420p needs even "
                                    "width and height)");
}

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3U) {
    throw RenderError("write_png: image buffer does not match its size");
  }
  // libpng's simplified writer: 8-bit RGB rows, top to bottom, as the image holds them.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const std::string temp = temp_name(path, ".png");
  const bool ok = png_image_write_to_file(&png, temp.c_str(), 0, image.rgb.data(),
                                          image.width * 3, nullptr) != 0;
  const std::string why = ok ? "" : std::string(": ") + png.message;
  png_image_free(&png);
  if (!ok) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw RenderError("cannot write PNG '" + path + "'" + why);
  }
  commit(temp, path);
}

VideoWriter::VideoWriter(std::string path, int width, int height, double fps,
                         const EncoderSettings& settings)
    : path_(std::move(path)), width_(width), height_(height) {
  require_even_size(width, height, "size");
  if (!(fps > 0.0)) throw InputError(at_key("fps"), "frames per second must be > 0");
  if (settings.crf < 0 || settings.crf > 51) throw InputError(at_key("crf"), "must be in 0..51");
  if (settings.threads < 0) throw InputError(at_key("threads"), "must be >= 0");
  if (settings.queue_frames < 1) throw InputError(at_key("queue_frames"), "must be >= 1");
  if (settings.preset.empty()) throw InputError(at_key("preset"), "an x264 preset is needed");
  queue_frames_ = settings.queue_frames;
  temp_path_ = temp_name(path_, ".mp4");
  log_fd_ = open_log_file();
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(log_fd_);
    throw RenderError("pipe failed");
  }
  // A bigger pipe (1 MiB, the default limit for users) means fewer wake-ups per frame; the
  // default 64 KiB works too.
  ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
  want_ssim_ = settings.ssim;
  // clang-format off
  std::vector<std::string> argv = {
      settings.ffmpeg, "-y",
      "-nostats",      "-loglevel",
      settings.ssim ? "info" : "error",
      "-f",            "rawvideo",
      "-pix_fmt",      "yuv420p",
      "-s",            std::to_string(width) + "x" + std::to_string(height),
      "-r",            format_fps(fps),
      "-i",            "-",
      "-c:v",          "libx264",
      "-preset",       settings.preset,
      "-crf",          std::to_string(settings.crf)};
  // clang-format on
  if (!settings.tune.empty()) argv.insert(argv.end(), {"-tune", settings.tune});
  if (settings.ssim) argv.insert(argv.end(), {"-x264-params", "ssim=1"});
  if (settings.threads > 0) argv.insert(argv.end(), {"-threads", std::to_string(settings.threads)});
  argv.insert(argv.end(),
              {"-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", temp_path_});
  try {
    pid_ = spawn(argv, fds[0], -1, log_fd_);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    ::close(log_fd_);
    throw;
  }
  ::close(fds[0]);
  pipe_fd_ = fds[1];
  try {
    thread_ = std::thread([this] { writer_loop(); });
  } catch (const std::system_error& e) {
    abandon();
    ::close(log_fd_);
    log_fd_ = -1;
    throw RenderError(std::string("cannot start the video writer thread: ") + e.what());
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) abandon();
  if (log_fd_ >= 0) ::close(log_fd_);
}

// The writer thread: converts each queued frame to yuv420p (BT.601, limited range, as ffmpeg's
// own conversion of rgb24) and pipes it to ffmpeg, then recycles the frame's buffer.
void VideoWriter::writer_loop() {
  std::vector<std::uint8_t> yuv(static_cast<std::size_t>(width_) * height_ * 3U / 2U);
  for (;;) {
    Image frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait(lock, [&] { return stop_ || closing_ || !queue_.empty(); });
      if (stop_ || queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    std::string error;
    try {
      rgb_to_yuv420p(frame, yuv.data());
      if (!write_all(pipe_fd_, yuv.data(), yuv.size())) error = "ffmpeg stopped reading frames";
    } catch (const std::exception& e) {
      error = std::string("cannot convert a frame to yuv420p: ") + e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(std::move(frame));
      if (!error.empty()) error_ = error;
    }
    room_.notify_all();
    if (!error.empty()) return;
  }
}

void VideoWriter::abandon() noexcept {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  ready_.notify_all();
  // A writer thread blocked on a full pipe gets EPIPE once ffmpeg is gone.
  if (pid_ > 0) ::kill(pid_, SIGKILL);
  if (thread_.joinable()) thread_.join();
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  pipe_fd_ = -1;
  if (pid_ > 0) wait_for(pid_);
  pid_ = -1;
  std::error_code ec;
  fs::remove(temp_path_, ec);
  finished_ = true;
}

void VideoWriter::fail(const std::string& what) {
  const std::string log = read_log(log_fd_);
  abandon();
  throw RenderError("video '" + path_ + "': " + what + (log.empty() ? "" : ": " + log));
}

void VideoWriter::check_frame(const Image& frame) {
  if (finished_) throw RenderError("video '" + path_ + "': write after finish");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3U) {
    fail("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
         ", expected " + std::to_string(width_) + "x" + std::to_string(height_));
  }
}

Image VideoWriter::take_buffer() {
  std::unique_lock<std::mutex> lock(mutex_);
  room_.wait(lock, [&] { return !error_.empty() || !free_.empty() || buffers_ < queue_frames_; });
  if (!error_.empty()) {
    const std::string error = error_;
    lock.unlock();
    fail(error);
  }
  if (free_.empty()) {
    ++buffers_;
    return Image{width_, height_,
                 std::vector<std::uint8_t>(static_cast<std::size_t>(width_) * height_ * 3U)};
  }
  Image buffer = std::move(free_.back());
  free_.pop_back();
  return buffer;
}

void VideoWriter::enqueue(Image frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(frame));
  }
  ready_.notify_one();
  ++frames_;
}

void VideoWriter::write(const Image& frame) {
  check_frame(frame);
  Image buffer = take_buffer();
  std::memcpy(buffer.rgb.data(), frame.rgb.data(), frame.rgb.size());
  enqueue(std::move(buffer));
}

void VideoWriter::submit(Image* frame) {
  check_frame(*frame);
  Image buffer = take_buffer();
  std::swap(buffer, *frame);
  enqueue(std::move(buffer));
}

void VideoWriter::finish() {
  if (finished_) throw RenderError("video '" + path_ + "': finish called twice");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  ready_.notify_all();
  thread_.join();
  if (!error_.empty()) fail(error_);
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  const int status = wait_for(pid_);
  pid_ = -1;
  if (status != 0) fail("ffmpeg exited with status " + std::to_string(status));
  VideoInfo info;
  try {
    info = probe_video(temp_path_, false);
  } catch (const RenderError& e) {
    fail(std::string("cannot probe the encoded file: ") + e.what());
  }
  if (info.codec != "h264" || info.pix_fmt != "yuv420p" || info.width != width_ ||
      info.height != height_ || info.frames != frames_) {
    std::ostringstream s;
    s << "encoded file holds " << info.frames << " " << info.codec << " " << info.pix_fmt
      << " frames of " << info.width << "x" << info.height << ", expected " << frames_
      << " h264 yuv420p frames of " << width_ << "x" << height_;
    fail(s.str());
  }
  if (want_ssim_) ssim_ = parse_ssim(read_log(log_fd_, 1 << 16));
  commit(temp_path_, path_);
  finished_ = true;
}

VideoInfo probe_video(const std::string& path, bool decode) {
  std::vector<std::string> argv = {"ffprobe", "-v", "error", "-select_streams", "v:0"};
  if (decode) argv.emplace_back("-count_frames");
  argv.insert(argv.end(),
              {"-show_entries", "stream=codec_name,pix_fmt,width,height,nb_frames,nb_read_frames",
               "-of", "default=noprint_wrappers=1", path});
  std::map<std::string, std::string> fields;
  std::istringstream lines(run_capture(argv));
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  if (fields.empty()) throw RenderError("ffprobe found no video stream in '" + path + "'");
  auto number = [&](const std::string& key) {
    const std::string& v = fields[key];
    return v.empty() || v == "N/A" ? -1L : std::strtol(v.c_str(), nullptr, 10);
  };
  VideoInfo info;
  info.codec = fields["codec_name"];
  info.pix_fmt = fields["pix_fmt"];
  info.width = static_cast<int>(number("width"));
  info.height = static_cast<int>(number("height"));
  info.frames = number(decode ? "nb_read_frames" : "nb_frames");
  return info;
}

}  // namespace relayfleet::render
