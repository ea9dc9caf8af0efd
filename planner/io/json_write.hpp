#pragma once
// JSON output for the writers: readable layout, shortest round-trip numbers. Internal to io/.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/core/param_value.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::io {

using Json = nlohmann::ordered_json;

/// Pretty JSON with small arrays and objects kept on one line (a point, an action), ending in
/// a newline. Deterministic: the same value gives the same bytes. A NaN or infinite number
/// anywhere in `value` throws std::logic_error naming its key (a bug upstream: JSON cannot hold
/// it), so no file ever holds one.
std::string to_json_text(const Json& value);
/// One line of JSON Lines (no newline), with the same check for non-finite numbers.
std::string to_json_line(const Json& value);

Json point_json(Vec2 p);
Json points_json(const std::vector<Vec2>& points);
/// A parameter value as JSON: a boolean, an integer, a number or a string, as typed.
Json param_value_json(const ParamValue& value);

}  // namespace relayfleet::io
