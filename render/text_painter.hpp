#pragma once
// Internal to render/: the text of a frame (HUD, legend, labels) in OpenCV's Hershey fonts,
// anti-aliased, drawn on the read-back image (draw.cpp).
//
// cv::putText with anti-aliasing costs about a third of a 720p frame when it draws every string
// every frame, yet most strings repeat (legend, titles, load digits, relay counts). So each
// string is drawn once into coverage masks (its halo and its ink) and the masks are blended into
// every frame that shows it: the same pixels as drawing it there, up to rounding.

#include <opencv2/core.hpp>
#include <string>
#include <unordered_map>

#include "render/scene.hpp"

namespace relayfleet::render {

class TextPainter {
 public:
  /// Draws `item` with its anchor at pixel `px` and capitals `size` px tall into `image`
  /// (CV_8UC3, RGB).
  void draw(cv::Mat& image, const TextItem& item, Vec2 px, double size);

 private:
  struct Sprite {
    cv::Mat halo;     // CV_8UC1 coverage of the white halo, empty = none
    cv::Mat ink;      // CV_8UC1 coverage of the text
    cv::Point shift;  // where the masks' top-left corner lies from the text's origin
  };
  const Sprite& sprite(const std::string& text, int font, double scale, int thickness, int halo);

  std::unordered_map<std::string, Sprite> cache_;
};

}  // namespace relayfleet::render
