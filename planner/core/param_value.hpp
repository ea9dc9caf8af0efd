#pragma once
// A method parameter's value, typed as declared: a boolean, an integer, a number or a word.

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace relayfleet {

using ParamValue = std::variant<bool, long long, double, std::string>;
/// Parameters in declaration order: (key, value).
using ParamList = std::vector<std::pair<std::string, ParamValue>>;

/// How a value reads in a message or a table: true, 5000, 0.25, mst.
std::string param_text(const ParamValue& value);

}  // namespace relayfleet
