#pragma once
// Lower bounds as JSON (docs/design.md §8 bound keys).

#include <string>

#include "planner/bounds/lower_bound.hpp"

namespace relayfleet::io {

std::string bounds_to_json(const bounds::LowerBounds& b);

}  // namespace relayfleet::io
