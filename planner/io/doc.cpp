#include "planner/io/doc.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <numeric>
#include <string_view>
#include <type_traits>
#include <utility>

#include "planner/core/suggest.hpp"
#include "planner/io/input_limits.hpp"

namespace relayfleet::io {
namespace {

// How a scalar's text reads as a number under the YAML 1.2 core schema (which also covers every
// JSON number).
enum class NumberForm { kNone, kInteger, kFloat, kInf, kNan };

struct NumberText {
  NumberForm form = NumberForm::kNone;
  bool negative = false;
  bool signed_text = false;  // a leading '+' or '-' was written
  int base = 10;             // 16 for 0x..., 8 for 0o...
  std::string_view digits;   // kInteger: the digits without sign or base prefix
  std::string_view text;     // the whole text
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_base_digit(char c, int base) {
  if (base == 8) return c >= '0' && c <= '7';
  return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

std::size_t count_digits(std::string_view t, std::size_t from) {
  std::size_t i = from;
  while (i < t.size() && is_digit(t[i])) ++i;
  return i - from;
}

NumberText classify_number(std::string_view t) {
  NumberText r;
  r.text = t;
  if (t.empty()) return r;
  if (t == ".nan" || t == ".NaN" || t == ".NAN") {
    r.form = NumberForm::kNan;
    return r;
  }
  std::size_t i = 0;
  if (t[0] == '+' || t[0] == '-') {
    r.negative = t[0] == '-';
    r.signed_text = true;
    i = 1;
  }
  const std::string_view rest = t.substr(i);
  if (rest == ".inf" || rest == ".Inf" || rest == ".INF") {
    r.form = NumberForm::kInf;
    return r;
  }
  // The core schema has unsigned hexadecimal (0x1F) and octal (0o17) integers.
  if (i == 0 && t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'o')) {
    r.base = t[1] == 'x' ? 16 : 8;
    r.digits = t.substr(2);
    const bool all = std::all_of(r.digits.begin(), r.digits.end(),
                                 [&](char c) { return is_base_digit(c, r.base); });
    if (all) r.form = NumberForm::kInteger;
    return r;
  }
  const std::size_t int_digits = count_digits(t, i);
  std::size_t j = i + int_digits;
  if (j == t.size()) {
    if (int_digits > 0) {
      r.form = NumberForm::kInteger;
      r.digits = t.substr(i);
    }
    return r;
  }
  if (t[j] == '.') {
    const std::size_t frac_digits = count_digits(t, j + 1);
    if (int_digits == 0 && frac_digits == 0) return r;
    j += 1 + frac_digits;
  } else if (int_digits == 0) {
    return r;
  }
  if (j < t.size() && (t[j] == 'e' || t[j] == 'E')) {
    ++j;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
    const std::size_t exp_digits = count_digits(t, j);
    if (exp_digits == 0) return r;
    j += exp_digits;
  }
  if (j == t.size()) r.form = NumberForm::kFloat;
  return r;
}

// from_chars reports both overflow and underflow as out of range; underflow should read as zero.
// Estimates the decimal magnitude: digits before the point, or minus leading zeros after it.
bool is_underflow(std::string_view t) {
  std::size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  long long int_digits = 0;
  long long leading_frac_zeros = 0;
  bool nonzero = false;
  for (; i < t.size() && is_digit(t[i]); ++i) {
    if (t[i] != '0') nonzero = true;
    if (nonzero) ++int_digits;
  }
  if (i < t.size() && t[i] == '.') {
    for (++i; i < t.size() && is_digit(t[i]); ++i) {
      if (nonzero) continue;
      if (t[i] == '0') {
        ++leading_frac_zeros;
      } else {
        nonzero = true;
      }
    }
  }
  long long exponent = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    const bool negative = i < t.size() && t[i] == '-';
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const auto r = std::from_chars(t.data() + i, t.data() + t.size(), exponent);
    // Far beyond any double's range either way; clamped so that adding the digit counts (at
    // most the text's length) cannot overflow, also for an exponent that just fits (LLONG_MAX).
    if (r.ec == std::errc::result_out_of_range || exponent > LLONG_MAX / 4) {
      exponent = LLONG_MAX / 4;
    }
    if (negative) exponent = -exponent;
  }
  const long long magnitude =
      int_digits > 0 ? exponent + int_digits : exponent - leading_frac_zeros;
  return magnitude <= 0;
}

// Reads a kInteger or kFloat as a double; false when it does not fit.
bool to_double(const NumberText& n, double* out) {
  if (n.form == NumberForm::kInteger && n.base != 10) {
    std::uint64_t u = 0;
    const auto r = std::from_chars(n.digits.data(), n.digits.data() + n.digits.size(), u, n.base);
    *out = static_cast<double>(u);
    return r.ec == std::errc();
  }
  return parse_decimal(n.text, out);
}

std::string format_double(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// "an integer", "an integer >= 1", "an integer in [0, 10]" (and the same for numbers).
template <typename T>
std::string bounded(const std::string& noun, T min, T max, T no_min, T no_max) {
  auto show = [](T v) {
    if constexpr (std::is_floating_point_v<T>) {
      return format_double(v);
    } else {
      return std::to_string(v);
    }
  };
  if (min == no_min && max == no_max) return noun;
  if (max == no_max) return noun + " >= " + show(min);
  if (min == no_min) return noun + " <= " + show(max);
  return noun + " in [" + show(min) + ", " + show(max) + "]";
}

constexpr double kInf = std::numeric_limits<double>::infinity();

bool is_true_word(std::string_view t) { return t == "true" || t == "True" || t == "TRUE"; }
bool is_false_word(std::string_view t) { return t == "false" || t == "False" || t == "FALSE"; }

// A quoted "3" or "true" is a string; say so, since the value looks right to the reader.
std::string got(const DocNode& node) {
  std::string s = ", got " + describe_value(node);
  if (node.kind == DocKind::kString && node.quoted &&
      (classify_number(node.text).form != NumberForm::kNone || is_true_word(node.text) ||
       is_false_word(node.text))) {
    s += " (quoted, so a string; remove the quotes)";
  }
  return s;
}

[[noreturn]] void fail_expected(const Document& doc, const DocNode& node, const std::string& key,
                                const std::string& what, const std::string& note = "") {
  fail(doc, node, key, "expected " + what + got(node) + note);
}

// The node's number text; fails unless it is a number or a plain scalar that reads as one.
NumberText number_of(const Document& doc, const DocNode& node, const std::string& key,
                     const std::string& what) {
  if (node.kind == DocKind::kNumber || (node.kind == DocKind::kString && !node.quoted)) {
    NumberText n = classify_number(node.text);
    if (n.form != NumberForm::kNone) return n;
  }
  fail_expected(doc, node, key, what);
}

double read_finite(const Document& doc, const DocNode& node, const std::string& key,
                   const std::string& what) {
  // The JSON parser has already read the number and checked its range.
  if (node.kind == DocKind::kNumber) {
    if (!std::isfinite(node.number)) fail_expected(doc, node, key, what, " (not finite)");
    return node.number;
  }
  const NumberText n = number_of(doc, node, key, what);
  if (n.form == NumberForm::kInf || n.form == NumberForm::kNan) {
    fail_expected(doc, node, key, what, " (not finite)");
  }
  double v = 0.0;
  if (!to_double(n, &v)) fail_expected(doc, node, key, what, " (out of range)");
  return v;
}

long long read_integer(const Document& doc, const DocNode& node, const std::string& key,
                       const std::string& what) {
  constexpr double kTwo63 = 9223372036854775808.0;
  double d = 0.0;
  if (node.kind == DocKind::kNumber && node.text.empty()) {
    d = node.number;
  } else {
    const NumberText n = number_of(doc, node, key, what);
    if (n.form == NumberForm::kInteger) {
      long long v = 0;
      std::errc ec{};
      if (n.base == 10) {
        std::string_view t = n.text;
        if (t[0] == '+') t.remove_prefix(1);
        ec = std::from_chars(t.data(), t.data() + t.size(), v).ec;
      } else {
        std::uint64_t u = 0;
        ec = std::from_chars(n.digits.data(), n.digits.data() + n.digits.size(), u, n.base).ec;
        if (u > static_cast<std::uint64_t>(LLONG_MAX)) ec = std::errc::result_out_of_range;
        v = static_cast<long long>(u);
      }
      if (ec != std::errc()) fail_expected(doc, node, key, what, " (out of range)");
      return v;
    }
    if (n.form != NumberForm::kFloat || !to_double(n, &d)) fail_expected(doc, node, key, what);
  }
  // 3.0 and 3e2 are integral values, and accepted as such.
  if (d != std::floor(d) || d < -kTwo63 || d >= kTwo63) fail_expected(doc, node, key, what);
  return static_cast<long long>(d);
}

}  // namespace

bool parse_decimal(std::string_view text, double* value) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);  // from_chars takes '-' but not '+'
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), *value);
  if (r.ec == std::errc::result_out_of_range && is_underflow(text)) {
    *value = text[0] == '-' ? -0.0 : 0.0;
    return true;
  }
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

DocNode::DocNode() = default;
DocNode::DocNode(const DocNode&) = default;
DocNode::DocNode(DocNode&&) noexcept = default;
DocNode& DocNode::operator=(const DocNode&) = default;
DocNode& DocNode::operator=(DocNode&&) noexcept = default;
DocNode::~DocNode() = default;

const DocNode* DocNode::find(const std::string& key) const {
  for (const auto& [k, v] : members) {
    if (k == key) return &v;
  }
  return nullptr;
}

std::string join_key(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string index_key(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

InputLocation location(const Document& doc, const DocNode& node, const std::string& key_path) {
  return InputLocation{doc.file, node.line, node.column, key_path};
}

InputLocation locate(const Document& doc, const std::string& key_path) {
  const DocNode* at = &doc.root;
  std::size_t i = 0;
  while (i < key_path.size()) {
    const DocNode* next = nullptr;
    if (key_path[i] == '[') {
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos) break;
      std::size_t index = 0;
      const auto r = std::from_chars(key_path.data() + i + 1, key_path.data() + close, index);
      if (r.ec == std::errc() && at->kind == DocKind::kArray && index < at->items.size()) {
        next = &at->items[index];
      }
      i = close + 1;
    } else {
      if (key_path[i] == '.') ++i;
      const std::size_t end = std::min(key_path.find_first_of(".[", i), key_path.size());
      next = at->find(key_path.substr(i, end - i));
      i = end;
    }
    if (next == nullptr) break;
    at = next;
  }
  // The root of an empty path, or of a key the file does not have, is no place to point at.
  if (at == &doc.root) return InputLocation{doc.file, 0, 0, key_path};
  return location(doc, *at, key_path);
}

void fail(const Document& doc, const DocNode& node, const std::string& key_path,
          const std::string& expected) {
  throw InputError(location(doc, node, key_path), expected);
}

std::string describe(DocKind kind) {
  switch (kind) {
    case DocKind::kNull:
      return "null";
    case DocKind::kBool:
      return "a boolean";
    case DocKind::kNumber:
      return "a number";
    case DocKind::kString:
      return "a string";
    case DocKind::kArray:
      return "a list";
    case DocKind::kObject:
      return "a mapping";
  }
  return "a value";
}

std::string describe_value(const DocNode& node) {
  switch (node.kind) {
    case DocKind::kNull:
      return "null";
    case DocKind::kBool:
      return node.boolean ? "true" : "false";
    case DocKind::kNumber:
      return node.text.empty() ? format_double(node.number) : node.text;
    case DocKind::kArray:
      if (node.items.empty()) return "an empty list";
      return "a list of " + std::to_string(node.items.size()) +
             (node.items.size() == 1 ? " item" : " items");
    case DocKind::kObject:
      return node.members.empty() ? "an empty mapping" : "a mapping";
    case DocKind::kString:
      break;
  }
  // A YAML plain 0 or true reads as what it is; other strings are shown in quotes.
  if (!node.quoted && (classify_number(node.text).form != NumberForm::kNone ||
                       is_true_word(node.text) || is_false_word(node.text))) {
    return node.text;
  }
  // Long strings are cut (on a UTF-8 boundary) so the message stays on one line.
  constexpr std::size_t kMaxShown = 40;
  std::size_t end = node.text.size();
  if (end > kMaxShown) {
    end = kMaxShown;
    while (end > 0 && (static_cast<unsigned char>(node.text[end]) & 0xC0) == 0x80) --end;
  }
  std::string s = "\"";
  for (std::size_t i = 0; i < end; ++i) {
    const char c = node.text[i];
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (c == '\n') {
      s += "\\n";
    } else if (c == '\t') {
      s += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[(c >> 4) & 0xF];
      s += kHex[c & 0xF];
    } else {
      s += c;
    }
  }
  if (end < node.text.size()) s += "...";
  return s + "\"";
}

void require_count_at_most(const Document& doc, const DocNode& node, const std::string& key_path,
                           long long max, const std::string& noun) {
  if (node.kind != DocKind::kArray) return;
  const auto n = static_cast<long long>(node.items.size());
  if (n <= max) return;
  fail(doc, node, key_path,
       std::to_string(n) + " " + noun + ", more than the limit of " + std::to_string(max));
}

Value::Value(const Document& doc, const DocNode& node, std::string path)
    : doc_(&doc), node_(&node), path_(std::move(path)) {}

Value Value::item(std::size_t i) const {
  return Value(*doc_, node_->items[i], index_key(path_, i));
}

void Value::fail(const std::string& message) const { io::fail(*doc_, *node_, path_, message); }

bool Value::is_number() const {
  const DocNode& node = *node_;
  if (node.kind == DocKind::kNumber) return true;
  return node.kind == DocKind::kString && !node.quoted &&
         classify_number(node.text).form != NumberForm::kNone;
}

bool Value::is_bool() const {
  const DocNode& node = *node_;
  if (node.kind == DocKind::kBool) return true;
  return node.kind == DocKind::kString && !node.quoted &&
         (is_true_word(node.text) || is_false_word(node.text));
}

double Value::number(Range range) const {
  std::string what = bounded<double>("a number", range.min, range.max, -kInf, kInf);
  if (range.above_min) {
    what = range.max == kInf
               ? "a number > " + format_double(range.min)
               : "a number > " + format_double(range.min) + " and <= " + format_double(range.max);
  }
  if (range.unit[0] != '\0') what += std::string(" (") + range.unit + ")";
  const double v = read_finite(*doc_, *node_, path_, what);
  const bool low = range.above_min ? !(v > range.min) : v < range.min;
  if (low || v > range.max) fail_expected(*doc_, *node_, path_, what);
  return v;
}

long long Value::integer(long long min, long long max) const {
  const std::string what = bounded<long long>("an integer", min, max, LLONG_MIN, LLONG_MAX);
  const long long v = read_integer(*doc_, *node_, path_, what);
  if (v < min || v > max) fail_expected(*doc_, *node_, path_, what);
  return v;
}

std::uint64_t Value::uint64() const {
  constexpr double kTwo64 = 18446744073709551616.0;
  const std::string what = "an unsigned 64-bit integer";
  const DocNode& node = *node_;
  double d = 0.0;
  if (node.kind == DocKind::kNumber && node.text.empty()) {
    d = node.number;
  } else {
    const NumberText n = number_of(*doc_, node, path_, what);
    if (n.signed_text) fail_expected(*doc_, node, path_, what, " (no sign allowed)");
    if (n.form == NumberForm::kInteger) {
      std::uint64_t u = 0;
      const auto r = std::from_chars(n.digits.data(), n.digits.data() + n.digits.size(), u, n.base);
      if (r.ec != std::errc()) fail_expected(*doc_, node, path_, what, " (out of range)");
      return u;
    }
    if (n.form != NumberForm::kFloat || !to_double(n, &d)) fail_expected(*doc_, node, path_, what);
  }
  if (d != std::floor(d) || d < 0.0 || d >= kTwo64) fail_expected(*doc_, node, path_, what);
  return static_cast<std::uint64_t>(d);
}

bool Value::boolean() const {
  const DocNode& node = *node_;
  if (node.kind == DocKind::kBool) return node.boolean;
  if (node.kind == DocKind::kString && !node.quoted) {
    if (is_true_word(node.text)) return true;
    if (is_false_word(node.text)) return false;
  }
  fail_expected(*doc_, node, path_, "true or false");
}

std::string Value::text() const {
  const DocNode& node = *node_;
  switch (node.kind) {
    case DocKind::kString:
      return node.text;
    case DocKind::kNumber:
      return node.text.empty() ? format_double(node.number) : node.text;
    case DocKind::kBool:
      return node.boolean ? "true" : "false";
    default:
      fail_expected(*doc_, node, path_, "a string");
  }
}

std::string Value::choice(const std::vector<std::string>& choices) const {
  if (node_->kind == DocKind::kObject || node_->kind == DocKind::kArray) {
    fail_expected(*doc_, *node_, path_, "a word");
  }
  std::string word = text();
  if (std::find(choices.begin(), choices.end(), word) != choices.end()) return word;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  std::string message = "expected one of " + list + ", got " + describe_value(*node_);
  const std::string near = suggest(word, choices);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  fail(message);
}

Vec2 Value::point() const {
  if (node_->kind != DocKind::kArray || node_->items.size() != 2) {
    fail_expected(*doc_, *node_, path_, "a point [x, y]");
  }
  // A non-number keeps the plain "expected a number"; the bound has its own message.
  const auto coordinate = [&](std::size_t i) {
    const Value c = item(i);
    const double v = c.number();
    if (std::abs(v) > kMaxCoordinate) {
      fail_expected(*doc_, c.node(), c.path(), "a coordinate within +-1e7 m (the limit)");
    }
    return v;
  };
  return Vec2{coordinate(0), coordinate(1)};
}

std::vector<Vec2> Value::points() const {
  if (node_->kind != DocKind::kArray) {
    fail_expected(*doc_, *node_, path_, "a list of points [x, y]");
  }
  require_count_at_most(*doc_, *node_, path_, kMaxPointList, "points");
  std::vector<Vec2> points;
  points.reserve(node_->items.size());
  for (std::size_t i = 0; i < node_->items.size(); ++i) points.push_back(item(i).point());
  return points;
}

std::vector<int> Value::integers() const {
  if (node_->kind != DocKind::kArray) fail_expected(*doc_, *node_, path_, "a list of integers");
  std::vector<int> values;
  values.reserve(node_->items.size());
  for (std::size_t i = 0; i < node_->items.size(); ++i) {
    values.push_back(static_cast<int>(item(i).integer(INT_MIN, INT_MAX)));
  }
  return values;
}

std::vector<double> Value::numbers() const {
  if (node_->kind != DocKind::kArray) fail_expected(*doc_, *node_, path_, "a list of numbers");
  std::vector<double> values;
  values.reserve(node_->items.size());
  for (std::size_t i = 0; i < node_->items.size(); ++i) values.push_back(item(i).number());
  return values;
}

std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  return closest_match(word, candidates);
}

std::ptrdiff_t find_duplicate_member(const DocNode& object, std::ptrdiff_t* first) {
  const auto& m = object.members;
  const auto n = static_cast<std::ptrdiff_t>(m.size());
  // Small mappings (the common case) are checked pairwise; large ones through a sorted index.
  if (n <= 16) {
    for (std::ptrdiff_t i = 1; i < n; ++i) {
      for (std::ptrdiff_t j = 0; j < i; ++j) {
        if (m[i].first == m[j].first) {
          if (first != nullptr) *first = j;
          return i;
        }
      }
    }
    return -1;
  }
  std::vector<std::ptrdiff_t> order(m.size());
  std::iota(order.begin(), order.end(), std::ptrdiff_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::ptrdiff_t a, std::ptrdiff_t b) { return m[a].first < m[b].first; });
  std::ptrdiff_t dup = -1;
  std::ptrdiff_t dup_first = -1;
  for (std::ptrdiff_t k = 1; k < n; ++k) {
    const std::ptrdiff_t a = order[k - 1];
    const std::ptrdiff_t b = order[k];
    // Within a run of equal keys the earliest is first; the second in the run is its duplicate.
    const bool run_start = k == 1 || m[order[k - 2]].first != m[a].first;
    if (m[a].first == m[b].first && run_start && (dup < 0 || b < dup)) {
      dup = b;
      dup_first = a;
    }
  }
  if (dup >= 0 && first != nullptr) *first = dup_first;
  return dup;
}

void require_unique_keys(const std::string& file, const std::string& path, const DocNode& object) {
  std::ptrdiff_t first = -1;
  const std::ptrdiff_t dup = find_duplicate_member(object, &first);
  if (dup < 0) return;
  const std::string& key = object.members[dup].first;
  const auto [line, column] = object.key_marks[dup];
  const auto [first_line, first_column] = object.key_marks[first];
  throw InputError(InputLocation{file, line, column, join_key(path, key)},
                   "duplicate key '" + key + "' (first at line " + std::to_string(first_line) +
                       ", column " + std::to_string(first_column) + ")");
}

}  // namespace relayfleet::io
