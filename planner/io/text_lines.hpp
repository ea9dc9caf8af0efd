#pragma once
// Line and token helpers of the whitespace-separated benchmark readers (CVRPLIB, PDPT), so that
// each reports a problem at the file's line and column the same way.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace relayfleet::io {

/// One whitespace-separated word of a line and its 1-based column.
struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

/// The words of one line (spaces and tabs separate them).
std::vector<Token> tokenize(std::string_view line);

/// The lines of `text` without their '\n' (or "\r\n"); views into `text`.
std::vector<std::string_view> split_lines(const std::string& text);

/// `s` without leading and trailing whitespace.
std::string_view trim(std::string_view s);

/// The whole of `s` as an integer, or nothing.
std::optional<long long> to_integer(std::string_view s);

/// The whole of `s` as a finite number, or nothing.
std::optional<double> to_number(std::string_view s);

}  // namespace relayfleet::io
