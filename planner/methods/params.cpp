#include "planner/methods/params.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace relayfleet::methods {
namespace {

std::string range_text(const ParamSpec& s) {
  std::string r;
  if (std::isfinite(s.min)) r += " >= " + param_text(s.min);
  if (std::isfinite(s.max)) r += (r.empty() ? " <= " : " and <= ") + param_text(s.max);
  return r;
}

}  // namespace

ParamSpec bool_param(std::string name, bool default_value, std::string doc) {
  return {std::move(name), ParamType::kBool, default_value, std::move(doc), {}};
}

ParamSpec int_param(std::string name, long long default_value, double min, double max,
                    std::string doc) {
  return {std::move(name), ParamType::kInt, default_value, std::move(doc), {}, min, max};
}

ParamSpec double_param(std::string name, double default_value, double min, double max,
                       std::string doc) {
  return {std::move(name), ParamType::kDouble, default_value, std::move(doc), {}, min, max};
}

ParamSpec double_or_word_param(std::string name, ParamValue default_value, double min, double max,
                               std::vector<std::string> words, std::string doc) {
  return {std::move(name), ParamType::kDouble, std::move(default_value), std::move(doc),
          std::move(words), min, max};
}

ParamSpec choice_param(std::string name, std::string default_value,
                       std::vector<std::string> choices, std::string doc) {
  return {std::move(name), ParamType::kChoice, std::move(default_value), std::move(doc),
          std::move(choices)};
}

std::optional<std::string> check_param_value(const ParamSpec& spec, const ParamValue& value) {
  const std::string got = ", got " + param_text(value);
  switch (spec.type) {
    case ParamType::kBool:
      if (!std::holds_alternative<bool>(value)) return "expected true or false" + got;
      return std::nullopt;
    case ParamType::kInt: {
      const long long* i = std::get_if<long long>(&value);
      if (i == nullptr || static_cast<double>(*i) < spec.min ||
          static_cast<double>(*i) > spec.max) {
        return "expected an integer" + range_text(spec) + got;
      }
      return std::nullopt;
    }
    case ParamType::kDouble: {
      const std::string* word = std::get_if<std::string>(&value);
      if (word != nullptr &&
          std::find(spec.choices.begin(), spec.choices.end(), *word) != spec.choices.end()) {
        return std::nullopt;
      }
      const double* d = std::get_if<double>(&value);
      if (d == nullptr || !std::isfinite(*d) || *d < spec.min || *d > spec.max) {
        std::string words;
        for (const auto& c : spec.choices) words += " or " + c;
        return "expected a number" + range_text(spec) + words + got;
      }
      return std::nullopt;
    }
    case ParamType::kChoice: {
      const std::string* s = std::get_if<std::string>(&value);
      if (s != nullptr && std::find(spec.choices.begin(), spec.choices.end(), *s) != spec.choices.end()) {
        return std::nullopt;
      }
      std::string list;
      for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
      return "expected one of " + list + got;
    }
  }
  return std::nullopt;
}

const ParamValue& ParamValues::raw(const std::string& key) const {
  for (const auto& [k, v] : values_) {
    if (k == key) return v;
  }
  assert(false && "parameter not declared by the method");
  static const ParamValue kNone;
  return kNone;
}

bool ParamValues::get_bool(const std::string& key) const { return std::get<bool>(raw(key)); }

long long ParamValues::get_int(const std::string& key) const {
  return std::get<long long>(raw(key));
}

double ParamValues::get_double(const std::string& key) const { return std::get<double>(raw(key)); }

ParamValues ParamValues::with(const std::string& key, const ParamValue& value) const {
  ParamValues copy = *this;
  for (auto& [k, v] : copy.values_) {
    if (k == key) v = value;
  }
  return copy;
}

bool ParamValues::is_word(const std::string& key, const std::string& word) const {
  const std::string* s = std::get_if<std::string>(&raw(key));
  return s != nullptr && *s == word;
}

const std::string& ParamValues::get_string(const std::string& key) const {
  return std::get<std::string>(raw(key));
}

}  // namespace relayfleet::methods
