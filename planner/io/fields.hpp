#pragma once
// Reads one mapping of a document: its known keys (an unknown key is an error with a
// did-you-mean suggestion, in every file kind), required and optional values, and typed readers
// that keep the range, the unit and the error message of a field in one call (Value's readers,
// planner/io/doc.hpp, applied to a member). Every loader reads its values through these.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planner/io/doc.hpp"

namespace relayfleet::io {

/// A view of one mapping in `doc`. The document must outlive it.
class Fields {
 public:
  /// Throws InputError "expected a mapping" unless `node` is an object, and "unknown key 'cpacity'
  /// (did you mean 'capacity'?); expected one of: ..." at the first member (in file order) whose
  /// key is not in `known_keys`. `path` is the key path of the node ("" for the root).
  Fields(const Document& doc, const DocNode& node, std::string path,
         std::vector<std::string> known_keys);

  /// A mapping whose keys are data, not a schema (method parameters, violation counts): every
  /// key may be read. Still throws unless `node` is an object.
  static Fields any_keys(const Document& doc, const DocNode& node, std::string path);

  /// The value of `key`, or nullptr when absent. `key` must be a known key.
  const DocNode* optional(const std::string& key) const;
  /// The value of `key`; when absent, throws "missing required key 'key'" at the mapping.
  const DocNode& required(const std::string& key) const;
  /// The value of `key` for Value's readers; when absent, throws as required() does.
  Value value(const std::string& key) const;
  /// The value of `key`, or nothing when absent.
  std::optional<Value> find(const std::string& key) const;
  /// The key path of a member: "robots.count", or "count" at the root.
  std::string path_of(const std::string& key) const;
  /// Where `key` itself is written (the mapping's position when absent), naming its path.
  InputLocation key_location(const std::string& key) const;
  /// If `key` is present, throws at that key with `why` as the message.
  void forbid(const std::string& key, const std::string& why) const;
  /// Throws at `key` (or at the mapping when absent) with `message`.
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const;

  // Typed readers. The required forms throw when the key is absent; the optional forms
  // (`read`) leave *out as it is when the key is absent and return whether it was present.
  // Every error names the file, line, column, key path and what was expected.

  /// A finite number within `range`.
  double number(const std::string& key, Range range = {}) const;
  bool read(const std::string& key, double* out, Range range = {}) const;
  /// An integral value within [min, max] (3, 3.0 and 3e2 are fine; 1.5 is not).
  long long integer(const std::string& key, long long min = std::numeric_limits<long long>::min(),
                    long long max = std::numeric_limits<long long>::max()) const;
  bool read(const std::string& key, int* out, long long min = std::numeric_limits<int>::min(),
            long long max = std::numeric_limits<int>::max()) const;
  /// An unsigned 64-bit integer (seeds, hashes), exact over the full range.
  std::uint64_t uint64(const std::string& key) const;
  bool read(const std::string& key, std::uint64_t* out) const;
  /// true or false.
  bool boolean(const std::string& key) const;
  bool read(const std::string& key, bool* out) const;
  /// The text of a scalar.
  std::string text(const std::string& key) const;
  bool read(const std::string& key, std::string* out) const;
  /// One of `choices`; the message lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  /// [x, y] and [[x, y], ...], m.
  Vec2 point(const std::string& key) const;
  std::vector<Vec2> points(const std::string& key) const;
  /// A list of numbers, of integers that fit in int.
  std::vector<double> numbers(const std::string& key) const;
  std::vector<int> integers(const std::string& key) const;

  const Document& doc() const { return *doc_; }
  const DocNode& node() const { return *node_; }
  const std::string& path() const { return path_; }

 private:
  // The any_keys form (a pointer, so that `{}` as known_keys stays unambiguous).
  Fields(const Document* doc, const DocNode& node, std::string path);
  void reject_unknown() const;
  bool is_known(const std::string& key) const;

  const Document* doc_;
  const DocNode* node_;
  std::string path_;
  std::vector<std::string> known_keys_;
  bool any_keys_ = false;
};

}  // namespace relayfleet::io
