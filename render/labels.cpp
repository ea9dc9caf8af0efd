#include "render/labels.hpp"

#include <algorithm>

namespace relayfleet::render {

bool overlaps(const ScreenBox& a, const ScreenBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

bool contains(const ScreenBox& outer, const ScreenBox& inner) {
  return inner.x0 >= outer.x0 && inner.x1 <= outer.x1 && inner.y0 >= outer.y0 &&
         inner.y1 <= outer.y1;
}

ScreenBox merged(const ScreenBox& a, const ScreenBox& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

bool LabelPlacer::hits(const std::vector<ScreenBox>& boxes, const ScreenBox& box) const {
  return std::any_of(boxes.begin(), boxes.end(),
                     [&](const ScreenBox& b) { return overlaps(b, box); });
}

int LabelPlacer::place(const std::vector<ScreenBox>& candidates) {
  int fallback = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const ScreenBox& c = candidates[i];
    if (!contains(bounds_, c) || hits(placed_, c)) continue;
    if (!hits(markers_, c)) {
      fallback = static_cast<int>(i);
      break;
    }
    if (fallback < 0) fallback = static_cast<int>(i);
  }
  if (fallback >= 0) placed_.push_back(candidates[fallback]);
  return fallback;
}

std::vector<ScreenBox> candidates_around(const ScreenBox& a, double w, double h, double gap) {
  const double right = a.x1 + gap;
  const double left = a.x0 - gap - w;
  const double mid_x = 0.5 * (a.x0 + a.x1) - 0.5 * w;
  const double mid_y = 0.5 * (a.y0 + a.y1) - 0.5 * h;
  // Corners sit diagonally off the box, sharing no more than a corner with it.
  const double up = a.y0 - gap - h + 0.35 * h;
  const double down = a.y1 + gap - 0.35 * h;
  auto box = [&](double x, double y) { return ScreenBox{x, y, x + w, y + h}; };
  return {box(right, mid_y), box(right, up),  box(right, down),           box(left, mid_y),
          box(left, up),     box(left, down), box(mid_x, a.y0 - gap - h), box(mid_x, a.y1 + gap)};
}

}  // namespace relayfleet::render
