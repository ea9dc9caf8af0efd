#pragma once
// YAML text -> Document through yaml-cpp's event parser, recording the line and column of every
// value and key. Only this file's implementation sees yaml-cpp.

#include <string>

#include "planner/io/doc.hpp"

namespace relayfleet::io {

/// Parses one YAML document. Plain scalars become kString with quoted == false (the as_*
/// conversions read them as numbers or booleans); quoted and block scalars, and !!str, are quoted
/// strings; ~, null and empty values are kNull. Aliases are resolved and merge keys (<<) applied.
/// An empty text gives a kNull root at 1:1. Throws InputError naming `file`, line, column and key
/// path for syntax errors, duplicate keys, non-scalar keys and a second document, and (from a scan
/// of the text before yaml-cpp reads it) for nesting deeper than kMaxNestingDepth; aliases that
/// copy more than kMaxAliasNodes nodes in all and strings longer than kMaxStringBytes are refused.
Document parse_yaml(const std::string& text, const std::string& file);

}  // namespace relayfleet::io
