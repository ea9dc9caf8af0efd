#pragma once
// How a problem's message names a point.

#include <cstdio>
#include <string>

#include "planner/geometry/vec2.hpp"

namespace relayfleet {

/// "(x, y)" with up to 10 significant digits, m.
inline std::string point_text(Vec2 p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.10g, %.10g)", p.x, p.y);
  return buffer;
}

}  // namespace relayfleet
