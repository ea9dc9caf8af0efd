#include "planner/io/json_write.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace relayfleet::io {
namespace {

constexpr std::size_t kInlineWidth = 160;

bool is_leafy(const Json& v) {
  // An array or object whose elements are all scalars or arrays of scalars.
  if (!v.is_structured()) return true;
  for (const auto& e : v) {
    if (e.is_object()) return false;
    if (e.is_array()) {
      for (const auto& x : e) {
        if (x.is_structured()) return false;
      }
    }
  }
  return true;
}

void write(const Json& v, int indent, std::string* out) {
  // Scalars, arrays of numbers (any length) and short leafy values stay on one line.
  bool numbers_only = v.is_array();
  if (numbers_only) {
    for (const auto& e : v) numbers_only = numbers_only && e.is_number();
  }
  if (!v.is_structured() || v.empty() || numbers_only) {
    *out += v.dump();
    return;
  }
  if (is_leafy(v)) {
    std::string flat = v.dump();
    if (flat.size() <= kInlineWidth) {
      *out += flat;
      return;
    }
  }
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const bool obj = v.is_object();
  *out += obj ? "{\n" : "[\n";
  std::size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    *out += pad;
    if (obj) *out += Json(it.key()).dump() + ": ";
    write(*it, indent + 2, out);
    if (i + 1 < v.size()) *out += ",";
    *out += "\n";
  }
  *out += std::string(static_cast<std::size_t>(indent), ' ');
  *out += obj ? "}" : "]";
}

// Every number a writer produces must read back: JSON has no NaN or infinity (the library would
// print null), so one reaching a writer is a bug in what computed it.
void require_finite(const Json& v, const std::string& path) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    throw std::logic_error("relayfleet bug: a non-finite number (" +
                           std::to_string(v.get<double>()) + ") reached the JSON writer at '" +
                           path + "'");
  }
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      require_finite(*it, path.empty() ? it.key() : path + "." + it.key());
    }
  } else if (v.is_array()) {
    std::size_t i = 0;
    for (const auto& e : v) require_finite(e, path + "[" + std::to_string(i++) + "]");
  }
}

}  // namespace

std::string to_json_line(const Json& value) {
  require_finite(value, "");
  return value.dump();
}

std::string to_json_text(const Json& value) {
  require_finite(value, "");
  std::string out;
  write(value, 0, &out);
  out += "\n";
  return out;
}

Json point_json(Vec2 p) { return Json::array({p.x, p.y}); }

Json points_json(const std::vector<Vec2>& points) {
  Json a = Json::array();
  for (const Vec2& p : points) a.push_back(point_json(p));
  return a;
}

Json param_value_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

}  // namespace relayfleet::io
