#pragma once
// Internal to render/: how big a string of the frame's text is, before it is drawn. The scene
// builder measures labels to place them without overlaps and HUD text to fit it in its panel
// (docs/renderer.md); TextPainter draws with the same style, so the two agree.

#include <string>

#include "render/scene.hpp"

namespace relayfleet::render {

/// The Hershey font, scale and strokes TextPainter uses for `item` at capitals `size_px` tall.
struct TextStyle {
  int font = 0;        // cv::HersheyFonts
  double scale = 1.0;  // cv::putText's fontScale
  int thickness = 1;   // px, the ink's stroke
  int halo = 0;        // px, the halo's stroke, 0 = none
};
TextStyle text_style(const TextItem& item, double size_px);

/// Frame heights, px, for which text_box is guaranteed to hold the ink (720, the default, and
/// up): in smaller frames a pixel of stroke or anti-aliasing is a larger share of the frame
/// than text_box allows for, and text may reach a pixel or two beyond it.
constexpr double kMinTextFrameHeight = 720.0;

/// Advance width of `text` in frame units at capital height `size` (frame units): the width
/// without strokes, proportional to size.
double text_width(const std::string& text, double size, bool bold);

/// The box (frame units) that holds every pixel of `item`'s ink and halo at `pos` with its
/// alignment, in any frame at least kMinTextFrameHeight px tall; world items are mapped by `fit`.
ScreenBox text_box(const TextItem& item, const ViewFit& fit);

/// The capital height (frame units, at most `size`) at which `text` is at most `room` wide
/// (text_box's width, strokes and halo included).
double fit_text_size(const std::string& text, double size, bool bold, bool halo, double room);

}  // namespace relayfleet::render
