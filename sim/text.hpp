#pragma once
// Small text helpers for violation messages. Deterministic: the same value gives the same text.

#include <cstdio>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"

namespace relayfleet::sim {

/// A number with two decimals, as in "t = 31.50 s".
inline std::string format_number(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", value);
  return buf;
}

/// "3, 5, 8".
inline std::string format_ids(const std::vector<int>& ids) {
  std::string out;
  for (int id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return out;
}

/// "(x, y)" with two decimals.
inline std::string point_text(Vec2 p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

/// " during action 3 (travel to (x, y))", or "" without an action.
inline std::string action_text(int action, const Action* a) {
  if (a == nullptr) return "";
  std::string out = " during action " + std::to_string(action) + " (" + to_string(a->kind);
  out += a->kind == ActionKind::kTravel ? " to " : " at ";
  return out + point_text(a->to) + ")";
}

/// "nothing on board" or "package(s) 3, 5 on board".
inline std::string load_text(const std::vector<int>& load) {
  return load.empty() ? "nothing on board" : "package(s) " + format_ids(load) + " on board";
}

}  // namespace relayfleet::sim
