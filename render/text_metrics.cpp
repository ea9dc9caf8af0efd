#include "render/text_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace relayfleet::render {

namespace {

// Hershey glyphs in font units (1 unit = fontScale px): capitals rise 21 above the baseline, the
// dots of i and j 22, brackets, slashes and $ 25; descenders reach 7 below it (4 for , ; $, 2
// for Q: 7 is taken for all of them). Measured from cv::putText's own strokes.
constexpr double kCapUnits = 21.0;
constexpr double kTallUnits = 25.0;
constexpr double kDotUnits = 22.0;
constexpr double kDescentUnits = 7.0;
constexpr const char* kTall = "$()/[\\]{|}";
constexpr const char* kDescending = "#$(),/;Q[\\]gjpqy{|}";

int font_of(bool bold) { return bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX; }

// getTextSize's height of "H" at fontScale 1: capital rise plus half a stroke, px per unit of
// size; computed once per font (every label's box asks for it).
double unit_height(int font) {
  static const double simplex = [] {
    int baseline = 0;
    return cv::getTextSize("H", cv::FONT_HERSHEY_SIMPLEX, 1.0, 1, &baseline).height;
  }();
  static const double duplex = [] {
    int baseline = 0;
    return cv::getTextSize("H", cv::FONT_HERSHEY_DUPLEX, 1.0, 1, &baseline).height;
  }();
  return font == cv::FONT_HERSHEY_DUPLEX ? duplex : simplex;
}

// Advance of `text` in font units (getTextSize's width at scale 1 less its one-pixel stroke).
double advance_units(const std::string& text, int font) {
  if (text.empty()) return 0.0;
  int baseline = 0;
  return cv::getTextSize(text, font, 1.0, 1, &baseline).width - 1.0;
}

bool has_any(const std::string& text, const char* set) {
  return text.find_first_of(set) != std::string::npos;
}

// The largest ink stroke (px) of text at capitals size_px tall: its thickness, or its halo.
struct Strokes {
  double ink = 1.0;
  double widest = 1.0;
};
Strokes strokes(double size_px, bool bold, bool halo) {
  // Upper bounds of text_style's rounded values.
  Strokes s;
  s.ink = std::max(1.0, size_px / (bold ? 10.0 : 14.0) + 0.5);
  s.widest = halo ? s.ink + 2.0 * std::max(1.0, size_px / 8.0 + 0.5) : s.ink;
  return s;
}

}  // namespace

TextStyle text_style(const TextItem& item, double size_px) {
  TextStyle s;
  s.font = font_of(item.bold);
  s.scale = size_px / unit_height(s.font);
  s.thickness = std::max(1, static_cast<int>(std::lround(size_px / (item.bold ? 10 : 14))));
  if (item.halo) s.halo = s.thickness + 2 * std::max(1, static_cast<int>(std::lround(size_px / 8)));
  return s;
}

double text_width(const std::string& text, double size, bool bold) {
  const int font = font_of(bold);
  return advance_units(text, font) * size / unit_height(font);
}

ScreenBox text_box(const TextItem& item, const ViewFit& fit) {
  const Vec2 p = item.space == Space::kWorld ? fit.to_frame(item.pos) : item.pos;
  const int font = font_of(item.bold);
  const double unit = item.size / unit_height(font);  // frame units per font unit
  const double h = kMinTextFrameHeight;
  const Strokes st = strokes(item.size * h, item.bold, item.halo);
  // Half the widest stroke, a pixel of anti-aliasing and half a pixel of rounding the origin.
  const double edge = (0.5 * st.widest + 1.5) / h;
  // The painter aligns by getTextSize's box, which adds a stroke to the advance and half a
  // stroke to the height (both rounded): how far that moves the origin is allowed for here.
  const double advance = advance_units(item.text, font) * unit;
  double x = p.x;
  double slack_x = 0.0;
  if (item.h_align == HAlign::kCenter) {
    x -= 0.5 * advance;
    slack_x = 0.5 * (st.ink + 1.0) / h;
  } else if (item.h_align == HAlign::kRight) {
    x -= advance;
    slack_x = (st.ink + 1.0) / h;
  }
  double base = p.y;
  const double rise = kCapUnits * unit;
  double slack_y = 0.0;
  if (item.v_align == VAlign::kMiddle) {
    base += 0.5 * rise;
    slack_y = 0.5 * (0.5 * st.ink + 1.5) / h;
  } else if (item.v_align == VAlign::kTop) {
    base += rise;
    slack_y = (0.5 * st.ink + 1.5) / h;
  }
  const double ascent = has_any(item.text, kTall)  ? kTallUnits
                        : has_any(item.text, "ij") ? kDotUnits
                                                   : kCapUnits;
  const double descent = has_any(item.text, kDescending) ? kDescentUnits : 0.0;
  return {x - edge - slack_x, base - ascent * unit - edge - slack_y, x + advance + edge + slack_x,
          base + descent * unit + edge + slack_y};
}

double fit_text_size(const std::string& text, double size, bool bold, bool halo, double room) {
  TextItem item{.text = text, .pos = {}, .size = size, .color = {}, .halo = halo, .bold = bold};
  for (int i = 0; i < 12; ++i) {
    const ScreenBox b = text_box(item, ViewFit{});
    const double w = b.x1 - b.x0;
    if (w <= room || item.size <= 1e-4) break;
    item.size *= 0.995 * room / w;
  }
  return item.size;
}

}  // namespace relayfleet::render
