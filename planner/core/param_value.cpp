#include "planner/core/param_value.hpp"

#include <charconv>

namespace relayfleet {

std::string param_text(const ParamValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const long long* i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), *d);
    return ec == std::errc() ? std::string(buffer, end) : std::to_string(*d);
  }
  return std::get<std::string>(value);
}

}  // namespace relayfleet
