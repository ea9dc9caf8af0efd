#pragma once
// Questions the render tests ask of a draw list: its items in one layer, and whether a text is
// drawn.

#include <algorithm>
#include <string>
#include <vector>

#include "render/scene.hpp"

namespace relayfleet::testing {

/// The items of `items` in `layer` (and, with ref >= -1, with that ref), in draw-list order.
template <typename T>
std::vector<const T*> in_layer(const std::vector<T>& items, int layer, int ref = -2) {
  std::vector<const T*> out;
  for (const T& item : items) {
    if (item.layer == layer && (ref == -2 || item.ref == ref)) out.push_back(&item);
  }
  return out;
}

/// Whether some text item of the scene reads exactly `text`.
inline bool has_text(const render::Scene& scene, const std::string& text) {
  return std::any_of(scene.texts.begin(), scene.texts.end(),
                     [&](const render::TextItem& t) { return t.text == text; });
}

}  // namespace relayfleet::testing
