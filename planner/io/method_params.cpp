#include "planner/io/method_params.hpp"

#include <algorithm>
#include <cstdlib>

#include "planner/io/fields.hpp"

namespace relayfleet::io {
namespace {

ParamValue read_value(const methods::ParamSpec& spec, const Value& value) {
  const DocNode& node = value.node();
  switch (spec.type) {
    case methods::ParamType::kBool:
      return value.boolean();
    case methods::ParamType::kInt: {
      constexpr double kLimit = 9.2e18;  // within the long long range
      return value.integer(static_cast<long long>(std::max(spec.min, -kLimit)),
                           static_cast<long long>(std::min(spec.max, kLimit)));
    }
    case methods::ParamType::kDouble:
      if (!spec.choices.empty() && node.kind == DocKind::kString) {
        // A word the parameter takes beside numbers (e.g. "auto"), or a number written as text.
        if (std::find(spec.choices.begin(), spec.choices.end(), node.text) != spec.choices.end()) {
          return node.text;
        }
        char* end = nullptr;
        std::strtod(node.text.c_str(), &end);
        if (node.text.empty() || *end != '\0') {
          value.fail(*methods::check_param_value(spec, ParamValue(std::string(node.text))));
        }
      }
      return value.number({spec.min, spec.max});
    case methods::ParamType::kChoice:
      if (node.kind == DocKind::kObject || node.kind == DocKind::kArray) {
        value.fail("expected a word, got " + describe_value(node));
      }
      return value.text();
  }
  return {};
}

}  // namespace

methods::ParamValues read_method_params(const methods::MethodInfo& method, const Document& doc,
                                        const DocNode* node, const std::string& path,
                                        const ParamList& shared) {
  ParamList given;
  for (const auto& [key, value] : shared) {
    if (methods::find_param(method, key) != nullptr) given.emplace_back(key, value);
  }
  if (node != nullptr) {
    const Fields f = Fields::any_keys(doc, *node, path);
    for (const auto& member : node->members) {
      const std::string& key = member.first;
      const methods::ParamSpec* spec = methods::find_param(method, key);
      if (spec == nullptr) throw InputError(f.key_location(key), methods::unknown_param_message(method, key));
      const Value field = f.value(key);
      ParamValue v = read_value(*spec, field);
      if (auto why = methods::check_param_value(*spec, v)) field.fail(*why);
      given.emplace_back(key, std::move(v));
    }
  }
  std::vector<methods::ParamProblem> problems;
  methods::ParamValues values = methods::resolve_params(method, given, &problems);
  if (!problems.empty()) fail(doc, node != nullptr ? *node : doc.root, path, problems.front().message);
  return values;
}

ParamValue read_time_limit(const Document& doc, const DocNode& node, const std::string& path) {
  const methods::ParamSpec& spec = methods::time_limit_spec();
  const Value value(doc, node, path);
  ParamValue v = read_value(spec, value);
  if (auto why = methods::check_param_value(spec, v)) value.fail(*why);
  return v;
}

Document assignments_document(const std::vector<std::string>& assignments,
                              const std::string& file) {
  Document doc;
  doc.file = file;
  doc.root.kind = DocKind::kObject;
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError({file, 0, 0, ""}, "expected key=value, got \"" + a + "\"");
    }
    const std::string key = a.substr(0, eq);
    DocNode value;
    value.kind = DocKind::kString;  // a YAML plain scalar: read as a number or boolean on demand
    value.text = a.substr(eq + 1);
    bool replaced = false;
    for (auto& [k, v] : doc.root.members) {
      if (k == key) {
        v = value;
        replaced = true;
      }
    }
    if (!replaced) doc.root.members.emplace_back(key, std::move(value));
  }
  return doc;
}

}  // namespace relayfleet::io
