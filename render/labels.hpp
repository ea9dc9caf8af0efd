#pragma once
// Internal to render/: greedy placement of the map's labels (docs/renderer.md, "Labels"). Boxes
// are in frame units (scene.hpp). Deterministic: the result depends only on the order in which
// labels are offered and on their candidate boxes.

#include <vector>

#include "render/scene.hpp"

namespace relayfleet::render {

/// True when the boxes share interior area (boxes that only touch do not overlap).
bool overlaps(const ScreenBox& a, const ScreenBox& b);
/// True when `inner` lies inside `outer` (edges may touch).
bool contains(const ScreenBox& outer, const ScreenBox& inner);
/// The smallest box holding both.
ScreenBox merged(const ScreenBox& a, const ScreenBox& b);

/// Places labels one at a time, in the caller's order of priority. A label takes the first of
/// its candidates that lies inside the bounds and overlaps neither a label placed before it nor
/// a marker; failing that, the first inside the bounds that overlaps no label (it may cover a
/// marker); failing that, none: the label is left out. Cost: candidates x (labels + markers)
/// box tests per label.
class LabelPlacer {
 public:
  explicit LabelPlacer(const ScreenBox& bounds) : bounds_(bounds) {}

  /// Something on the map a label should rather not cover (a robot, the depot, a relay).
  void add_marker(const ScreenBox& box) { markers_.push_back(box); }
  /// A box already taken, wherever it lies (the scale bar's label): no label may overlap it.
  void reserve(const ScreenBox& box) { placed_.push_back(box); }
  /// Index of the candidate taken (now a placed label), -1 when the label is left out.
  int place(const std::vector<ScreenBox>& candidates);

  const std::vector<ScreenBox>& placed() const { return placed_; }

 private:
  bool hits(const std::vector<ScreenBox>& boxes, const ScreenBox& box) const;

  ScreenBox bounds_;
  std::vector<ScreenBox> markers_;
  std::vector<ScreenBox> placed_;
};

/// Candidate boxes w x h round the box `around`, `gap` away from it, in this order: right,
/// upper right, lower right, left, upper left, lower left, above, below.
std::vector<ScreenBox> candidates_around(const ScreenBox& around, double w, double h, double gap);

}  // namespace relayfleet::render
