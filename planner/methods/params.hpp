#pragma once
// Method parameters: declared with type, default, range and meaning; read typed from a config
// file or the command line by the I/O layer (planner/io/method_params.hpp), read back typed by
// the method.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/param_value.hpp"

namespace relayfleet::methods {

enum class ParamType { kBool, kInt, kDouble, kChoice };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value;          // of the declared type (kChoice: a std::string)
  std::string doc;                   // one line with units
  std::vector<std::string> choices;  // kChoice: the words; kDouble: words taken beside numbers
  double min = -std::numeric_limits<double>::infinity();  // inclusive, kInt/kDouble
  double max = std::numeric_limits<double>::infinity();   // inclusive, kInt/kDouble
};

ParamSpec bool_param(std::string name, bool default_value, std::string doc);
ParamSpec int_param(std::string name, long long default_value, double min, double max,
                    std::string doc);
ParamSpec double_param(std::string name, double default_value, double min, double max,
                       std::string doc);
/// A number or one of `words` (e.g. a time limit that is "auto" or seconds).
ParamSpec double_or_word_param(std::string name, ParamValue default_value, double min, double max,
                               std::vector<std::string> words, std::string doc);
ParamSpec choice_param(std::string name, std::string default_value,
                       std::vector<std::string> choices, std::string doc);

/// Why `value` is not acceptable for `spec` (wrong type, out of range, not a choice), or
/// nullopt. The reader converts text and document values to the declared type first.
std::optional<std::string> check_param_value(const ParamSpec& spec, const ParamValue& value);

/// Resolved, validated parameters of one method: every declared key has a value of its type.
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(ParamList values) : values_(std::move(values)) {}
  bool get_bool(const std::string& key) const;
  long long get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  /// True when `key` holds the word `word` (a double_or_word_param given a word).
  bool is_word(const std::string& key, const std::string& word) const;
  const ParamList& list() const { return values_; }
  /// These values with `key` set to `value` (already checked against its spec); unchanged when
  /// the method has no parameter `key`.
  ParamValues with(const std::string& key, const ParamValue& value) const;

 private:
  const ParamValue& raw(const std::string& key) const;
  ParamList values_;
};

}  // namespace relayfleet::methods
