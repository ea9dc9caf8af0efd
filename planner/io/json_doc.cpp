#include "planner/io/json_doc.hpp"

#include <cctype>
#include <cstring>
#include <iterator>
#include <utility>
#include <vector>

namespace relayfleet::io {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the valid UTF-8 sequence at p (1 to 4), or 0 when it is malformed, overlong, a
// surrogate or beyond U+10FFFF.
std::size_t utf8_length(const char* p, const char* end) {
  const auto c = static_cast<unsigned char>(p[0]);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  if (c >= 0xC2 && c < 0xE0) {
    n = 2;
  } else if (c >= 0xE0 && c < 0xF0) {
    n = 3;
  } else if (c >= 0xF0 && c < 0xF5) {
    n = 4;
  } else {
    return 0;
  }
  if (end - p < static_cast<std::ptrdiff_t>(n)) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((static_cast<unsigned char>(p[i]) & 0xC0) != 0x80) return 0;
  }
  const auto c1 = static_cast<unsigned char>(p[1]);
  if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0)) return 0;  // overlong, surrogate
  if ((c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90)) return 0;  // overlong, > U+10FFFF
  return n;
}

void append_utf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Recursive descent over the whole text in memory. Arrays and objects collect their children on
// shared stacks and move them into an exactly sized vector when they close, so a file of many
// small arrays costs one allocation per array.
class JsonParser {
 public:
  JsonParser(const std::string& text, std::string file)
      : p_(text.data()), end_(text.data() + text.size()), file_(std::move(file)) {
    // A UTF-8 byte order mark is not part of the content.
    if (text.size() >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
    line_start_ = p_;
    column_pos_ = p_;
  }

  Document parse() {
    Document doc{file_, DocNode{}};
    parse_value(doc.root, 0);
    skip_whitespace();
    if (p_ != end_) fail_at(p_, "unexpected " + shown(p_) + " after the JSON value");
    return doc;
  }

 private:
  // One open array or object, to name the key path in error messages.
  struct Frame {
    bool is_object = false;
    std::size_t index = 0;             // array: the item being parsed
    const std::string* key = nullptr;  // object: the key whose value is being parsed
  };

  void skip_whitespace() {
    while (p_ < end_) {
      const char c = *p_;
      if (c == ' ' || c == '\t' || c == '\r') {
        ++p_;
      } else if (c == '\n') {
        ++p_;
        ++line_;
        line_start_ = p_;
        column_pos_ = p_;
        column_ = 1;
      } else {
        break;
      }
    }
  }

  // Columns count characters; positions only move forward, so the count is cached.
  int column_at(const char* pos) {
    if (pos < column_pos_) {
      column_pos_ = line_start_;
      column_ = 1;
    }
    for (; column_pos_ < pos; ++column_pos_) {
      if ((static_cast<unsigned char>(*column_pos_) & 0xC0) != 0x80) ++column_;
    }
    return column_;
  }

  std::string path() const {
    std::string s;
    for (const Frame& f : frames_) {
      if (!f.is_object) {
        s = index_key(s, f.index);
      } else if (f.key != nullptr) {
        s = join_key(s, *f.key);
      }
    }
    return s;
  }

  // What the text at pos is, for "expected X, got Y".
  std::string shown(const char* pos) const {
    if (pos >= end_) return "end of file";
    const auto c = static_cast<unsigned char>(*pos);
    if (std::isalnum(c) != 0 || c == '_') {
      const char* q = pos;
      while (q < end_ && q - pos < 20 &&
             (std::isalnum(static_cast<unsigned char>(*q)) != 0 || *q == '_')) {
        ++q;
      }
      return "'" + std::string(pos, q) + "'";
    }
    if (c >= 0x20 && c < 0x7F) return "'" + std::string(1, *pos) + "'";
    constexpr char kHex[] = "0123456789ABCDEF";
    return std::string("byte 0x") + kHex[c >> 4] + kHex[c & 0xF];
  }

  [[noreturn]] void fail_at(const char* pos, const std::string& message) {
    throw InputError(InputLocation{file_, line_, column_at(pos), path()}, message);
  }

  void parse_value(DocNode& out, int depth) {
    skip_whitespace();
    if (p_ == end_) fail_at(p_, "expected a value, got end of file");
    out.line = line_;
    out.column = column_at(p_);
    switch (*p_) {
      case '{':
        return parse_object(out, depth);
      case '[':
        return parse_array(out, depth);
      case '"':
        out.kind = DocKind::kString;
        out.quoted = true;
        return parse_string(out.text);
      case 't':
        return parse_literal(out, "true", DocKind::kBool, true);
      case 'f':
        return parse_literal(out, "false", DocKind::kBool, false);
      case 'n':
        return parse_literal(out, "null", DocKind::kNull, false);
      case 'N':
      case 'I':
        fail_at(p_, "expected a value, got " + shown(p_) + " (JSON has no NaN or Infinity)");
      case '+':
        fail_at(p_, "invalid number: JSON numbers cannot start with '+'");
      case '.':
        fail_at(p_, "invalid number: JSON numbers need a digit before '.'");
      case '\'':
        fail_at(p_, "strings must be in double quotes");
      default:
        if (*p_ == '-' || is_digit(*p_)) return parse_number(out);
        fail_at(p_, "expected a value, got " + shown(p_));
    }
  }

  void parse_literal(DocNode& out, const char* word, DocKind kind, bool value) {
    const std::size_t n = std::strlen(word);
    if (static_cast<std::size_t>(end_ - p_) < n || std::memcmp(p_, word, n) != 0) {
      fail_at(p_, "expected a value, got " + shown(p_));
    }
    out.kind = kind;
    out.boolean = value;
    if (kind == DocKind::kBool) out.text = word;
    p_ += n;
  }

  void parse_number(DocNode& out) {
    const char* start = p_;
    const char* q = p_;
    if (*q == '-') ++q;
    if (q == end_ || !is_digit(*q)) {
      if (q < end_ && *q == 'I') fail_at(start, "JSON has no NaN or Infinity");
      fail_at(q, "invalid number: expected a digit after '-'");
    }
    if (*q == '0') {
      ++q;
      if (q < end_ && is_digit(*q)) fail_at(start, "invalid number: leading zeros are not allowed");
    } else {
      while (q < end_ && is_digit(*q)) ++q;
    }
    if (q < end_ && *q == '.') {
      ++q;
      if (q == end_ || !is_digit(*q)) fail_at(q, "invalid number: expected a digit after '.'");
      while (q < end_ && is_digit(*q)) ++q;
    }
    if (q < end_ && (*q == 'e' || *q == 'E')) {
      ++q;
      if (q < end_ && (*q == '+' || *q == '-')) ++q;
      if (q == end_ || !is_digit(*q)) {
        fail_at(q, "invalid number: expected a digit in the exponent");
      }
      while (q < end_ && is_digit(*q)) ++q;
    }
    out.kind = DocKind::kNumber;
    out.text.assign(start, q);
    if (!parse_decimal(out.text, &out.number)) {
      fail_at(start, "number " + out.text + " is too large for a double");
    }
    p_ = q;
  }

  // Four hex digits at q as a code unit, or -1.
  long read_hex4(const char* q) const {
    if (end_ - q < 4) return -1;
    long v = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = q[i];
      long d = -1;
      if (is_digit(c)) d = c - '0';
      if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
      if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
      if (d < 0) return -1;
      v = v * 16 + d;
    }
    return v;
  }

  // p_ is at the backslash of \uXXXX; surrogate pairs combine into one code point.
  void parse_unicode_escape(std::string& out) {
    const char* escape = p_;
    const long unit = read_hex4(p_ + 2);
    if (unit < 0) fail_at(escape, "invalid escape: expected four hex digits after \\u");
    p_ += 6;
    auto cp = static_cast<unsigned>(unit);
    if (cp >= 0xDC00 && cp <= 0xDFFF) {
      fail_at(escape, "invalid escape: a low surrogate \\u" + std::string(escape + 2, 4) +
                          " without a high surrogate before it");
    }
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      const long low = end_ - p_ >= 6 && p_[0] == '\\' && p_[1] == 'u' ? read_hex4(p_ + 2) : -1;
      if (low < 0xDC00 || low > 0xDFFF) {
        fail_at(escape, "invalid escape: a high surrogate \\u" + std::string(escape + 2, 4) +
                            " must be followed by a low surrogate \\uDC00-\\uDFFF");
      }
      cp = 0x10000 + ((cp - 0xD800) << 10) + (static_cast<unsigned>(low) - 0xDC00);
      p_ += 6;
    }
    append_utf8(out, cp);
  }

  void parse_escape(std::string& out) {
    if (end_ - p_ < 2) fail_at(p_, "unterminated string");
    char c = 0;
    switch (p_[1]) {
      case '"':
        c = '"';
        break;
      case '\\':
        c = '\\';
        break;
      case '/':
        c = '/';
        break;
      case 'b':
        c = '\b';
        break;
      case 'f':
        c = '\f';
        break;
      case 'n':
        c = '\n';
        break;
      case 'r':
        c = '\r';
        break;
      case 't':
        c = '\t';
        break;
      case 'u':
        return parse_unicode_escape(out);
      default:
        fail_at(p_, "invalid escape \\" + shown(p_ + 1) + " in a string");
    }
    out += c;
    p_ += 2;
  }

  // p_ is at the opening quote. Runs without escapes are appended in one piece.
  void parse_string(std::string& out) {
    const char* open = p_++;
    out.clear();
    for (;;) {
      const char* run = p_;
      while (p_ < end_) {
        const auto c = static_cast<unsigned char>(*p_);
        if (c >= 0x80) {
          const std::size_t n = utf8_length(p_, end_);
          if (n == 0) fail_at(p_, "invalid UTF-8 in a string");
          p_ += n;
          continue;
        }
        if (c == '"' || c == '\\' || c < 0x20) break;
        ++p_;
      }
      out.append(run, p_);
      if (out.size() > kMaxStringBytes) {
        fail_at(open, "string longer than " + std::to_string(kMaxStringBytes) +
                          " bytes (the limit for one string value)");
      }
      if (p_ == end_) fail_at(open, "unterminated string");
      if (*p_ == '"') {
        ++p_;
        return;
      }
      if (*p_ == '\\') {
        parse_escape(out);
        continue;
      }
      if (*p_ == '\n' || *p_ == '\r') fail_at(open, "unterminated string (newlines must be \\n)");
      fail_at(p_, "control character in a string (write it as a \\u escape)");
    }
  }

  void check_depth(int depth) {
    if (depth < kMaxJsonDepth) return;
    // The key path would be hundreds of "[0]"s; the position says enough.
    throw InputError(InputLocation{file_, line_, column_at(p_), ""},
                     "nesting deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels (the limit for lists and mappings)");
  }

  void parse_array(DocNode& out, int depth) {
    check_depth(depth);
    out.kind = DocKind::kArray;
    ++p_;
    const std::size_t base = items_.size();
    frames_.push_back(Frame{false, 0, nullptr});
    skip_whitespace();
    if (p_ < end_ && *p_ == ']') {
      ++p_;
    } else {
      for (;;) {
        DocNode item;
        parse_value(item, depth + 1);
        items_.push_back(std::move(item));
        skip_whitespace();
        if (p_ < end_ && *p_ == ',') {
          ++p_;
          ++frames_.back().index;
          skip_whitespace();
          if (p_ < end_ && *p_ == ']') fail_at(p_, "expected a value, got ']' (trailing comma)");
          continue;
        }
        if (p_ < end_ && *p_ == ']') {
          ++p_;
          break;
        }
        const bool next_value =
            p_ < end_ && *p_ != '\0' && std::strchr("\"[{-0123456789tfn", *p_) != nullptr;
        fail_at(p_, "expected ',' or ']' after a list item, got " + shown(p_) +
                        (next_value ? " (missing ',' before this item?)" : ""));
      }
    }
    const auto first = items_.begin() + static_cast<std::ptrdiff_t>(base);
    out.items.assign(std::make_move_iterator(first), std::make_move_iterator(items_.end()));
    items_.erase(first, items_.end());
    frames_.pop_back();
  }

  void parse_object(DocNode& out, int depth) {
    check_depth(depth);
    out.kind = DocKind::kObject;
    ++p_;
    const std::size_t base = members_.size();
    frames_.push_back(Frame{true, 0, nullptr});
    skip_whitespace();
    if (p_ < end_ && *p_ == '}') {
      ++p_;
    } else {
      for (;;) {
        if (p_ == end_ || *p_ != '"') {
          fail_at(p_, "expected a key in double quotes, got " + shown(p_));
        }
        const int key_line = line_;
        const int key_column = column_at(p_);
        std::string key;
        parse_string(key);
        skip_whitespace();
        if (p_ == end_ || *p_ != ':') {
          fail_at(p_, "expected ':' after key \"" + key + "\", got " + shown(p_));
        }
        ++p_;
        frames_.back().key = &key;
        DocNode value;
        parse_value(value, depth + 1);
        frames_.back().key = nullptr;
        members_.emplace_back(std::move(key), std::move(value));
        key_marks_.emplace_back(key_line, key_column);
        skip_whitespace();
        if (p_ < end_ && *p_ == ',') {
          ++p_;
          skip_whitespace();
          if (p_ < end_ && *p_ == '}') fail_at(p_, "expected a key, got '}' (trailing comma)");
          continue;
        }
        if (p_ < end_ && *p_ == '}') {
          ++p_;
          break;
        }
        const bool next_key = p_ < end_ && *p_ == '"';
        fail_at(p_, "expected ',' or '}' after a member, got " + shown(p_) +
                        (next_key ? " (missing ',' before this key?)" : ""));
      }
    }
    const auto first = members_.begin() + static_cast<std::ptrdiff_t>(base);
    out.members.assign(std::make_move_iterator(first), std::make_move_iterator(members_.end()));
    members_.erase(first, members_.end());
    const auto first_mark = key_marks_.begin() + static_cast<std::ptrdiff_t>(base);
    out.key_marks.assign(first_mark, key_marks_.end());
    key_marks_.erase(first_mark, key_marks_.end());
    frames_.pop_back();
    check_duplicates(out);
  }

  void check_duplicates(const DocNode& object) const { require_unique_keys(file_, path(), object); }

  const char* p_;
  const char* end_;
  std::string file_;
  int line_ = 1;
  const char* line_start_ = nullptr;
  const char* column_pos_ = nullptr;  // column_ is the column of this position
  int column_ = 1;
  std::vector<Frame> frames_;
  std::vector<DocNode> items_;                            // children of the open arrays
  std::vector<std::pair<std::string, DocNode>> members_;  // members of the open objects
  std::vector<std::pair<int, int>> key_marks_;            // their key positions
};

}  // namespace

Document parse_json(const std::string& text, const std::string& file) {
  return JsonParser(text, file).parse();
}

}  // namespace relayfleet::io
