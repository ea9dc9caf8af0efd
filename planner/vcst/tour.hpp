#pragma once
// Visiting orders for one batch (docs/design.md §3.7): MST-preorder, improved by 2-opt and Or-opt.

#include <optional>
#include <vector>

#include "planner/geometry/vec2.hpp"

namespace relayfleet::vcst {

/// Length (m) of start -> stops[order[0]] -> ... -> stops[order.back()] (-> end, if given).
double path_length(Vec2 start, const std::vector<Vec2>& stops, const std::vector<int>& order,
                   std::optional<Vec2> end);

/// Preorder of the Euclidean MST of {start} ∪ stops rooted at start, children visited
/// nearest first (ties by index): the paper's tour heuristic. Returns indices into stops.
std::vector<int> mst_preorder(Vec2 start, const std::vector<Vec2>& stops);

/// Improves `order` in place by 2-opt (segment reversal) and Or-opt (moving runs of 1 to 3
/// stops, either way round) until no move shortens the path by more than 1e-9 m. The start
/// is fixed; the end is fixed when given, free otherwise.
void improve_path(Vec2 start, const std::vector<Vec2>& stops, std::optional<Vec2> end,
                  std::vector<int>* order);

}  // namespace relayfleet::vcst
