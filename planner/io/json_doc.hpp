#pragma once
// JSON text -> Document, recording the line and column of every value and key.

#include <string>

#include "planner/io/doc.hpp"
#include "planner/io/input_limits.hpp"

namespace relayfleet::io {

/// Maximum nesting of arrays and objects accepted by parse_json; deeper input is refused at the
/// first bracket beyond it, before the parser recurses further.
inline constexpr int kMaxJsonDepth = kMaxNestingDepth;

/// Parses RFC 8259 JSON (UTF-8, an optional byte order mark is skipped). Throws InputError naming
/// `file`, line, column and key path on a syntax error, a duplicate key, invalid UTF-8, a number
/// that does not fit a double, nesting deeper than kMaxJsonDepth, a string longer than
/// kMaxStringBytes, or text after the value.
Document parse_json(const std::string& text, const std::string& file);

}  // namespace relayfleet::io
