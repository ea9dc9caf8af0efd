#pragma once
// A parsed input document (JSON or YAML) as one tree type that remembers where every value and key
// was written, and Value, the typed reader of one value, so that every bad-input error names
// file, line, column, key path and what was expected.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet::io {

enum class DocKind { kNull, kBool, kNumber, kString, kArray, kObject };

/// One value of a document. JSON fills kBool/kNumber directly; YAML plain scalars stay kString with
/// quoted == false and are read as numbers or booleans by Value.
struct DocNode {
  DocKind kind = DocKind::kNull;
  std::string text;            // scalar as written (string: unescaped value; number: its digits)
  bool quoted = false;         // a quoted string (JSON strings; YAML quoted or block scalars)
  bool boolean = false;        // for kBool
  double number = 0.0;         // for kNumber
  std::vector<DocNode> items;  // kArray
  std::vector<std::pair<std::string, DocNode>> members;  // kObject, in file order
  std::vector<std::pair<int, int>> key_marks;            // kObject: (line, column) of each key
  int line = 0;                                          // 1-based, of the value's first character
  int column = 0;                                        // 1-based, in characters (not bytes)

  // The special members are defined in doc.cpp, where the pair type of `members` is complete:
  // clang 14 (the sanitizer build, docs/reliability.md) cannot define them inside the class.
  DocNode();
  DocNode(const DocNode&);
  DocNode(DocNode&&) noexcept;
  DocNode& operator=(const DocNode&);
  DocNode& operator=(DocNode&&) noexcept;
  ~DocNode();

  /// The member value for `key`, or nullptr when absent or when this is not an object.
  const DocNode* find(const std::string& key) const;
};

/// A parsed file: its name as the user gave it (used in error messages) and its root value.
struct Document {
  std::string file;
  DocNode root;
};

/// "robots" + "count" -> "robots.count"; at the root ("" + "count") -> "count".
std::string join_key(const std::string& path, const std::string& key);
/// "goals" + 3 -> "goals[3]".
std::string index_key(const std::string& path, std::size_t index);

/// The location of `node` in `doc`, naming `key_path`.
InputLocation location(const Document& doc, const DocNode& node, const std::string& key_path);
/// Where the value at `key_path` ("goals[9]", "zones[1].polygon", "robots.positions[3]") is
/// written in `doc`: the one way a rule found after reading (find_scenario_problems, sampling)
/// gets its line and column. Walks as far down the path as the document goes, so a key the
/// file does not spell out is placed at its nearest written parent; the key stays `key_path`.
InputLocation locate(const Document& doc, const std::string& key_path);

/// Throws InputError at `node`, naming `key_path`, with `expected` as the message.
[[noreturn]] void fail(const Document& doc, const DocNode& node, const std::string& key_path,
                       const std::string& expected);

/// "a number", "a mapping", ... for messages such as "expected a mapping, got a list".
std::string describe(DocKind kind);
/// How a value reads in an error message: `"abc"`, `1.5`, `true`, `null`, `a list`.
std::string describe_value(const DocNode& node);

/// Reads a decimal number in JSON/YAML syntax (sign, digits, '.', exponent; the caller has
/// checked the grammar). Values too small for a double read as zero; false when too large.
bool parse_decimal(std::string_view text, double* value);

/// The accepted values of a number read from a file, with its unit for messages.
struct Range {
  double min = -std::numeric_limits<double>::infinity();  // inclusive, unless above_min
  double max = std::numeric_limits<double>::infinity();   // inclusive
  const char* unit = "";                                  // "s", "m", "m/s", "Hz", ... or ""
  bool above_min = false;  // min itself is refused: "a number > 0" (a length, a speed)
};

/// One value of a document and its key path, read as one kind: the typed readers behind
/// Fields (planner/io/fields.hpp), used alone for what is not a member of a mapping (a list's
/// elements, a scalar that may also be a mapping). Each reader checks the kind, the range and
/// the unit in one call and throws InputError at the value naming the key path and what was
/// expected. A quoted string is never a number or a boolean. The document must outlive it.
class Value {
 public:
  Value(const Document& doc, const DocNode& node, std::string path);

  /// A finite number within `range`; "expected a number >= 0 (s), got -1".
  double number(Range range = {}) const;
  /// An integral value in [min, max] (3, 3.0 and 3e2 are fine; 1.5 is not).
  long long integer(long long min = std::numeric_limits<long long>::min(),
                    long long max = std::numeric_limits<long long>::max()) const;
  /// An integer in [0, 2^64 - 1] without a sign, exact over the full range (seeds, hashes).
  std::uint64_t uint64() const;
  /// true or false (YAML also True/TRUE/False/FALSE); "yes", 1 and "true" in quotes are errors.
  bool boolean() const;
  /// The text of any scalar (string, number, boolean); null, lists and mappings are errors.
  std::string text() const;
  /// A scalar that is one of `choices`: "expected one of uniform, clustered, got "unifrom" (did
  /// you mean 'uniform'?)".
  std::string choice(const std::vector<std::string>& choices) const;
  /// [x, y]: a list of exactly two finite numbers within +-kMaxCoordinate, m.
  Vec2 point() const;
  /// [[x, y], ...] of at most kMaxPointList points; element errors name "key[3]".
  std::vector<Vec2> points() const;
  /// [a, b, ...] of finite numbers; of integers that fit in int. Element paths "key[3]".
  std::vector<double> numbers() const;
  std::vector<int> integers() const;

  /// True for a JSON number or a YAML plain scalar that reads as one (ints, floats, .inf, .nan).
  bool is_number() const;
  /// True for a JSON boolean or a YAML plain true/false.
  bool is_bool() const;
  /// Element i of a list, its path "key[i]". Precondition: i < node().items.size().
  Value item(std::size_t i) const;
  /// Throws InputError at this value with `message`.
  [[noreturn]] void fail(const std::string& message) const;

  const Document& doc() const { return *doc_; }
  const DocNode& node() const { return *node_; }
  const std::string& path() const { return path_; }

 private:
  const Document* doc_;
  const DocNode* node_;
  std::string path_;
};

/// Throws "<n> <noun>, more than the limit of <max>" at `node` when it is a list longer than
/// `max` (docs/formats.md, "Limits"); anything else passes, for the reader to judge.
void require_count_at_most(const Document& doc, const DocNode& node, const std::string& key_path,
                           long long max, const std::string& noun);

/// Closest candidate by edit distance (optimal string alignment: insert, delete, substitute,
/// swap neighbours) when it is close enough (distance <= max(1, word length / 3)), else "".
/// Ties go to the earlier candidate.
std::string suggest(const std::string& word, const std::vector<std::string>& candidates);

/// Index of the first member (in file order) whose key repeats an earlier member's, or -1.
/// `first` receives the index of that earlier member. Used by the parsers.
std::ptrdiff_t find_duplicate_member(const DocNode& object, std::ptrdiff_t* first);

/// Throws InputError at the second occurrence of a repeated key of `object` ("duplicate key
/// 'k' (first at line L, column C)"); `path` is the object's key path. Shared by both parsers.
void require_unique_keys(const std::string& file, const std::string& path, const DocNode& object);

}  // namespace relayfleet::io
