// The video writer's thread: frames reach the file complete and in order whichever way they are
// handed over, and an ffmpeg that dies mid-stream or fails at the end gives a RenderError and
// leaves no file.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "render/video.hpp"

using namespace relayfleet;
using namespace relayfleet::render;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("relayfleet-video-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// A frame of one grey level whose top-left 8x8 block is white or black by `bit`.
Image grey_frame(int width, int height, int level, bool bit) {
  Image image{width, height,
              std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3U,
                                        static_cast<std::uint8_t>(level))};
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      std::uint8_t* p = image.rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3U;
      p[0] = p[1] = p[2] = bit ? 255 : 0;
    }
  }
  return image;
}

// The luma plane of every frame of an MP4, decoded by the ffmpeg command line.
std::vector<std::vector<std::uint8_t>> decode_luma(const fs::path& mp4, int width, int height) {
  const std::string command =
      "ffmpeg -v error -i '" + mp4.string() + "' -f rawvideo -pix_fmt yuv420p -";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::vector<std::vector<std::uint8_t>> frames;
  std::vector<std::uint8_t> planes(static_cast<std::size_t>(width) * height * 3U / 2U);
  while (std::fread(planes.data(), 1, planes.size(), pipe) == planes.size()) {
    frames.emplace_back(planes.begin(), planes.begin() + static_cast<long>(width) * height);
  }
  REQUIRE(::pclose(pipe) == 0);
  return frames;
}

// The luma rgb_to_yuv420p gives a grey level: what the decoder should find, up to the codec.
int luma_of(int level) {
  const Image frame = grey_frame(16, 16, level, false);
  std::vector<std::uint8_t> planes(16 * 16 * 3 / 2);
  rgb_to_yuv420p(frame, planes.data());
  return planes[15 * 16 + 15];
}

// A stand-in for ffmpeg: creates its output file (the last argument), reads `bytes` of the
// frames and exits with `status`.
fs::path fake_ffmpeg(const fs::path& dir, long bytes, int status) {
  const fs::path script = dir / "fake-ffmpeg.sh";
  std::ofstream out(script);
  out << "#!/bin/sh\nfor last; do :; done\necho partial > \"$last\"\n"
      << "head -c " << bytes << " > /dev/null\nexit " << status << "\n";
  out.close();
  ::chmod(script.c_str(), 0755);
  return script;
}

}  // namespace

TEST_CASE("video: frames reach the file complete and in order", "[render][video]") {
  const fs::path dir = temp_dir("order");
  const int width = 96;
  const int height = 64;
  const int frames = 40;
  for (int queue : {1, 3}) {
    INFO("queue_frames " << queue);
    const fs::path mp4 = dir / ("order" + std::to_string(queue) + ".mp4");
    EncoderSettings settings;
    settings.queue_frames = queue;
    settings.crf = 10;  // near-lossless, so every grey level survives
    VideoWriter video(mp4.string(), width, height, 30.0, settings);
    for (int f = 0; f < frames; ++f) {
      Image frame = grey_frame(width, height, 20 + 5 * f, f % 2 == 1);
      if (f % 3 == 0) {
        video.write(frame);
      } else {
        video.submit(&frame);  // hands the buffer over and gets a recycled one back
        CHECK(frame.rgb.size() == static_cast<std::size_t>(width) * height * 3U);
      }
    }
    CHECK(video.frames_written() == frames);
    video.finish();
    const VideoInfo info = probe_video(mp4.string(), true);
    CHECK(info.frames == frames);
    CHECK(info.codec == "h264");
    CHECK(info.pix_fmt == "yuv420p");
    const auto luma = decode_luma(mp4, width, height);
    REQUIRE(luma.size() == static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f) {
      INFO("frame " << f);
      CHECK(std::abs(luma[f][32 * width + 48] - luma_of(20 + 5 * f)) <= 2);  // the grey level
      CHECK((luma[f][3 * width + 3] > 128) == (f % 2 == 1));                 // the block
    }
  }
  std::vector<std::string> names = names_in(dir);
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"order1.mp4", "order3.mp4"});
  fs::remove_all(dir);
}

TEST_CASE("video: ffmpeg dying mid-stream is a RenderError and leaves no file", "[render][video]") {
  const fs::path dir = temp_dir("dies");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const int width = 64;
  const int height = 64;
  EncoderSettings settings;
  settings.ffmpeg = fake_ffmpeg(dir, 100000, 1).string();  // about 16 frames, then gone
  int written = 0;
  auto encode = [&] {
    VideoWriter video((out / "dies.mp4").string(), width, height, 30.0, settings);
    Image frame = grey_frame(width, height, 128, false);
    // Far more than the pipe holds: a write must find ffmpeg gone.
    for (int f = 0; f < 2000; ++f) {
      video.submit(&frame);
      ++written;
    }
    video.finish();
  };
  CHECK_THROWS_AS(encode(), RenderError);
  CHECK(written < 2000);
  CHECK(names_in(out).empty());  // the fake's partial output is gone too
  // The message says what happened.
  try {
    encode();
  } catch (const RenderError& e) {
    CHECK_THAT(e.what(), Catch::Contains("dies.mp4") && Catch::Contains("ffmpeg stopped"));
  }
  CHECK(names_in(out).empty());
  fs::remove_all(dir);
}

TEST_CASE("video: ffmpeg failing after the last frame is a RenderError at finish",
          "[render][video]") {
  const fs::path dir = temp_dir("fails");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  EncoderSettings settings;
  settings.ffmpeg = fake_ffmpeg(dir, 1000000000, 3).string();  // reads all, then fails
  VideoWriter video((out / "fails.mp4").string(), 32, 32, 30.0, settings);
  const Image frame = grey_frame(32, 32, 90, true);
  for (int f = 0; f < 5; ++f) video.write(frame);
  CHECK_THROWS_WITH(video.finish(), Catch::Contains("status 3"));
  CHECK(names_in(out).empty());
  CHECK_THROWS_AS(video.write(frame), RenderError);  // the video is over
  fs::remove_all(dir);
}

TEST_CASE("video: an abandoned video leaves no file and bad settings are refused",
          "[render][video]") {
  const fs::path dir = temp_dir("abandon");
  {
    VideoWriter video((dir / "gone.mp4").string(), 32, 32, 30.0);
    const Image frame = grey_frame(32, 32, 60, false);
    for (int f = 0; f < 10; ++f) video.write(frame);
  }  // destroyed without finish()
  CHECK(names_in(dir).empty());
  EncoderSettings bad;
  bad.crf = 60;
  CHECK_THROWS_AS(VideoWriter((dir / "x.mp4").string(), 32, 32, 30.0, bad), InputError);
  bad = {};
  bad.queue_frames = 0;
  CHECK_THROWS_AS(VideoWriter((dir / "x.mp4").string(), 32, 32, 30.0, bad), InputError);
  bad = {};
  bad.ffmpeg = (dir / "no-such-program").string();
  CHECK_THROWS_AS(VideoWriter((dir / "x.mp4").string(), 32, 32, 30.0, bad), RenderError);
  // A frame of the wrong size abandons the video.
  VideoWriter video((dir / "size.mp4").string(), 32, 32, 30.0);
  CHECK_THROWS_AS(video.write(grey_frame(64, 32, 60, false)), RenderError);
  CHECK(names_in(dir).empty());
  fs::remove_all(dir);
}
