#include "render/text_painter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "render/text_metrics.hpp"

namespace relayfleet::render {

namespace {

// Strings kept; a replay shows a few hundred distinct ones (its clock and odometer change every
// frame), so the cache is simply emptied when it reaches this size.
constexpr std::size_t kMaxSprites = 4096;

// Blends `colour` into `image` with the coverage `mask` whose top-left corner lands at `at`.
void blend(cv::Mat& image, const cv::Mat& mask, cv::Point at, const cv::Vec3b& colour) {
  const cv::Rect area = cv::Rect(at, mask.size()) & cv::Rect(0, 0, image.cols, image.rows);
  for (int y = area.y; y < area.y + area.height; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y - at.y) + (area.x - at.x);
    std::uint8_t* d = image.ptr<std::uint8_t>(y) + 3 * area.x;
    for (int x = 0; x < area.width; ++x, d += 3) {
      const int a = m[x];
      if (a == 0) continue;
      if (a == 255) {
        d[0] = colour[0];
        d[1] = colour[1];
        d[2] = colour[2];
        continue;
      }
      for (int c = 0; c < 3; ++c)
        d[c] = static_cast<std::uint8_t>(
            d[c] + ((colour[c] - d[c]) * a + (colour[c] >= d[c] ? 127 : -127)) / 255);
    }
  }
}

cv::Vec3b to_rgb(Rgba c) {
  auto byte = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0F, 1.0F) * 255.0F));
  };
  return {byte(c.r), byte(c.g), byte(c.b)};
}

}  // namespace

const TextPainter::Sprite& TextPainter::sprite(const std::string& text, int font, double scale,
                                               int thickness, int halo) {
  char tag[64];
  std::snprintf(tag, sizeof tag, "|%d|%a|%d|%d", font, scale, thickness, halo);
  const std::string key = text + tag;
  if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
  if (cache_.size() >= kMaxSprites) cache_.clear();
  // Draw into masks with room to spare round the text box, then crop to what was drawn.
  int baseline = 0;
  const cv::Size box = cv::getTextSize(text, font, scale, std::max(thickness, halo), &baseline);
  const int margin = std::max(thickness, halo) + 4;
  const cv::Point origin(margin, margin + box.height);
  const cv::Size size(box.width + 2 * margin, box.height + baseline + 2 * margin);
  cv::Mat halo_mask = cv::Mat::zeros(size, CV_8UC1);
  cv::Mat ink_mask = cv::Mat::zeros(size, CV_8UC1);
  if (halo > 0) cv::putText(halo_mask, text, origin, font, scale, 255, halo, cv::LINE_AA);
  cv::putText(ink_mask, text, origin, font, scale, 255, thickness, cv::LINE_AA);
  cv::Rect used = cv::boundingRect(halo_mask | ink_mask);
  if (used.empty()) used = cv::Rect(0, 0, 1, 1);
  Sprite s;
  if (halo > 0) s.halo = halo_mask(used).clone();
  s.ink = ink_mask(used).clone();
  s.shift = used.tl() - origin;
  return cache_.emplace(key, std::move(s)).first->second;
}

// Regular text in Hershey Simplex, bold in Hershey Duplex with a heavier stroke (text_style);
// `size` is the capital height in pixels.
void TextPainter::draw(cv::Mat& image, const TextItem& item, Vec2 px, double size) {
  const TextStyle style = text_style(item, size);
  int baseline = 0;
  const cv::Size box =
      cv::getTextSize(item.text, style.font, style.scale, style.thickness, &baseline);
  double x = px.x;
  double y = px.y;
  if (item.h_align == HAlign::kCenter) x -= 0.5 * box.width;
  if (item.h_align == HAlign::kRight) x -= box.width;
  if (item.v_align == VAlign::kMiddle) y += 0.5 * box.height;
  if (item.v_align == VAlign::kTop) y += box.height;
  const cv::Point origin(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
  const Sprite& s = sprite(item.text, style.font, style.scale, style.thickness, style.halo);
  if (!s.halo.empty()) blend(image, s.halo, origin + s.shift, {255, 255, 255});
  blend(image, s.ink, origin + s.shift, to_rgb(item.color));
}

}  // namespace relayfleet::render
