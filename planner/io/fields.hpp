#pragma once
// Reads one mapping of a document: required and optional keys, and unknown keys reported with a
// did-you-mean suggestion.

#include <string>
#include <vector>

#include "planner/io/doc.hpp"

namespace relayfleet::io {

/// A view of one mapping in `doc`. The document must outlive it.
class Fields {
 public:
  /// Throws InputError "expected a mapping" unless `node` is an object. `path` is the key path of
  /// the node ("" for the root); `known_keys` lists every key the caller reads. An empty list makes
  /// the mapping open: any key may be read and reject_unknown() accepts every key (versioned JSON
  /// readers accept extra keys, docs/design.md §8).
  Fields(const Document& doc, const DocNode& node, std::string path,
         std::vector<std::string> known_keys);

  /// The value of `key`, or nullptr when absent. `key` must be a known key (unless open).
  const DocNode* optional(const std::string& key) const;
  /// The value of `key`; when absent, throws "missing required key 'key'" at the mapping.
  const DocNode& required(const std::string& key) const;
  /// The key path of a member: "robots.count", or "count" at the root.
  std::string path_of(const std::string& key) const;
  /// Where `key` itself is written (the mapping's position when absent), naming its path.
  InputLocation key_location(const std::string& key) const;

  /// Throws at the first member (in file order) whose key is not known: "unknown key 'cpacity'
  /// (did you mean 'capacity'?); expected one of: a, b, c". Does nothing for an open mapping.
  void reject_unknown() const;
  /// If `key` is present, throws at that key with `why` as the message.
  void forbid(const std::string& key, const std::string& why) const;

  const Document& doc() const { return *doc_; }
  const DocNode& node() const { return *node_; }
  const std::string& path() const { return path_; }

 private:
  bool is_open() const { return known_keys_.empty(); }
  bool is_known(const std::string& key) const;

  const Document* doc_;
  const DocNode* node_;
  std::string path_;
  std::vector<std::string> known_keys_;
};

}  // namespace relayfleet::io
