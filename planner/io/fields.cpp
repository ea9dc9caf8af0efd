#include "planner/io/fields.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace relayfleet::io {
namespace {

void require_mapping(const Document& doc, const DocNode& node, const std::string& path) {
  if (node.kind == DocKind::kObject) return;
  // An empty file reads as a null root; say that rather than "got null".
  const bool empty_file = &node == &doc.root && node.kind == DocKind::kNull;
  fail(doc, node, path,
       "expected a mapping, got " +
           (empty_file ? std::string("an empty document") : describe_value(node)));
}

std::string listed(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i > 0 ? ", " : "") + words[i];
  return out;
}

}  // namespace

Fields::Fields(const Document& doc, const DocNode& node, std::string path,
               std::vector<std::string> known_keys)
    : doc_(&doc), node_(&node), path_(std::move(path)), known_keys_(std::move(known_keys)) {
  require_mapping(doc, node, path_);
  reject_unknown();
}

Fields::Fields(const Document* doc, const DocNode& node, std::string path)
    : doc_(doc), node_(&node), path_(std::move(path)), any_keys_(true) {
  require_mapping(*doc, node, path_);
}

Fields Fields::any_keys(const Document& doc, const DocNode& node, std::string path) {
  return Fields(&doc, node, std::move(path));
}

bool Fields::is_known(const std::string& key) const {
  return any_keys_ || std::find(known_keys_.begin(), known_keys_.end(), key) != known_keys_.end();
}

const DocNode* Fields::optional(const std::string& key) const {
  // A key read but not listed would have been refused as unknown: a bug in the loader.
  assert(is_known(key) && "Fields: key missing from known_keys");
  return node_->find(key);
}

const DocNode& Fields::required(const std::string& key) const {
  const DocNode* value = optional(key);
  if (value == nullptr) fail(*doc_, *node_, path_of(key), "missing required key '" + key + "'");
  return *value;
}

std::string Fields::path_of(const std::string& key) const { return join_key(path_, key); }

InputLocation Fields::key_location(const std::string& key) const {
  const auto& members = node_->members;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (members[i].first != key) continue;
    if (i < node_->key_marks.size()) {
      const auto [line, column] = node_->key_marks[i];
      return InputLocation{doc_->file, line, column, path_of(key)};
    }
    return location(*doc_, members[i].second, path_of(key));
  }
  return location(*doc_, *node_, path_of(key));
}

void Fields::reject_unknown() const {
  for (const auto& [key, value] : node_->members) {
    if (is_known(key)) continue;
    std::string message = "unknown key '" + key + "'";
    const std::string guess = suggest(key, known_keys_);
    if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
    message += known_keys_.empty() ? "; this mapping takes no keys"
                                   : "; expected one of: " + listed(known_keys_);
    throw InputError(key_location(key), message);
  }
}

void Fields::forbid(const std::string& key, const std::string& why) const {
  if (node_->find(key) != nullptr) throw InputError(key_location(key), why);
}

void Fields::fail_at(const std::string& key, const std::string& message) const {
  if (const DocNode* v = node_->find(key)) fail(*doc_, *v, path_of(key), message);
  fail(*doc_, *node_, path_of(key), message);
}

Value Fields::value(const std::string& key) const {
  return Value(*doc_, required(key), path_of(key));
}

std::optional<Value> Fields::find(const std::string& key) const {
  const DocNode* v = optional(key);
  if (v == nullptr) return std::nullopt;
  return Value(*doc_, *v, path_of(key));
}

double Fields::number(const std::string& key, Range r) const { return value(key).number(r); }

bool Fields::read(const std::string& key, double* out, Range r) const {
  const auto v = find(key);
  if (v) *out = v->number(r);
  return v.has_value();
}

long long Fields::integer(const std::string& key, long long min, long long max) const {
  return value(key).integer(min, max);
}

bool Fields::read(const std::string& key, int* out, long long min, long long max) const {
  const auto v = find(key);
  if (v) {
    min = std::max<long long>(min, std::numeric_limits<int>::min());
    max = std::min<long long>(max, std::numeric_limits<int>::max());
    *out = static_cast<int>(v->integer(min, max));
  }
  return v.has_value();
}

std::uint64_t Fields::uint64(const std::string& key) const { return value(key).uint64(); }

bool Fields::read(const std::string& key, std::uint64_t* out) const {
  const auto v = find(key);
  if (v) *out = v->uint64();
  return v.has_value();
}

bool Fields::boolean(const std::string& key) const { return value(key).boolean(); }

bool Fields::read(const std::string& key, bool* out) const {
  const auto v = find(key);
  if (v) *out = v->boolean();
  return v.has_value();
}

std::string Fields::text(const std::string& key) const { return value(key).text(); }

bool Fields::read(const std::string& key, std::string* out) const {
  const auto v = find(key);
  if (v) *out = v->text();
  return v.has_value();
}

std::string Fields::choice(const std::string& key, const std::vector<std::string>& choices) const {
  return value(key).choice(choices);
}

Vec2 Fields::point(const std::string& key) const { return value(key).point(); }

std::vector<Vec2> Fields::points(const std::string& key) const { return value(key).points(); }

std::vector<double> Fields::numbers(const std::string& key) const { return value(key).numbers(); }

std::vector<int> Fields::integers(const std::string& key) const { return value(key).integers(); }

}  // namespace relayfleet::io
