#include "planner/io/yaml_doc.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <sstream>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planner/io/input_limits.hpp"

namespace relayfleet::io {
namespace {

// Where a scan of the text first finds nesting deeper than the limit; line 0 when it does not.
struct DeepSpot {
  int line = 0;
  int column = 0;
};

int char_column(const char* line, std::size_t byte) {
  int column = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++column;
  }
  return column;
}

// An estimate of how deeply the YAML text nests lists and mappings, made line by line without
// building anything, so that deep input is refused before yaml-cpp (whose parser recurses once
// per level) reads it. It counts block indentation levels, each "- " or "? " indicator and each
// open flow bracket, skipping comments, quoted scalars and block scalars; it errs on the deep
// side (a "- key:" line counts one level more than it opens). yaml-cpp's own recursion guard
// (500 levels) stays behind it for text this estimate misreads.
DeepSpot find_deep_nesting(const std::string& text, int limit) {
  std::vector<std::size_t> indents;  // block levels open before the current line: their columns
  int depth = 0;                     // levels open at the current character
  int flow = 0;                      // open '[' and '{'
  char quote = 0;                    // inside a quoted scalar (it may span lines)
  long block_scalar = -1;            // inside a '|' or '>' scalar: lines indented more than this
  int line_no = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const char* s = text.data() + pos;
    const std::size_t n = end - pos;
    pos = end + 1;
    ++line_no;
    std::size_t i = 0;
    while (i < n && s[i] == ' ') ++i;
    const bool blank = i == n || s[i] == '#' || s[i] == '\r';
    if (block_scalar >= 0) {
      if (blank || static_cast<long>(i) > block_scalar) continue;
      block_scalar = -1;
    }
    bool at_start = true;   // a scalar, an indicator or a collection may start here
    std::size_t entry = i;  // column of the node a block scalar on this line belongs to
    if (quote == 0 && flow == 0) {
      if (blank) continue;
      while (!indents.empty() && indents.back() >= i) indents.pop_back();
      depth = static_cast<int>(indents.size()) + 1;
      indents.push_back(i);
      if (n - i >= 3 && (s[i] == '-' || s[i] == '.') && s[i + 1] == s[i] && s[i + 2] == s[i] &&
          (n - i == 3 || s[i + 3] == ' ')) {
        i += 3;  // "---" or "..." marks a document; what follows starts a node
      }
    } else {
      i = 0;
      at_start = quote == 0;
    }
    for (; i < n; ++i) {
      const char c = s[i];
      if (quote != 0) {
        if (quote == '"' && c == '\\') {
          ++i;
        } else if (c == quote) {
          if (quote == '\'' && i + 1 < n && s[i + 1] == '\'') {
            ++i;
          } else {
            quote = 0;
            at_start = false;
          }
        }
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') continue;
      if (c == '#' && (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t')) break;
      const bool spaced = i + 1 == n || s[i + 1] == ' ' || s[i + 1] == '\t' || s[i + 1] == '\r';
      if (at_start && (c == '"' || c == '\'')) {
        quote = c;
      } else if (at_start && flow == 0 && (c == '-' || c == '?') && spaced) {
        ++depth;
        entry = i;
        std::size_t j = i + 1;
        while (j < n && s[j] == ' ') ++j;
        indents.push_back(j);
      } else if (at_start && flow == 0 && (c == '|' || c == '>')) {
        block_scalar = static_cast<long>(entry);
        break;  // the rest of the line is the block scalar's header
      } else if ((c == '[' || c == '{') && (at_start || flow > 0)) {
        ++flow;
        ++depth;
        at_start = true;
      } else if (flow > 0 && (c == ']' || c == '}')) {
        --flow;
        --depth;
        at_start = false;
      } else if ((flow > 0 && (c == ',' || c == ':')) || (c == ':' && spaced)) {
        at_start = true;
      } else if (at_start && (c == '&' || c == '!')) {
        while (i + 1 < n && s[i + 1] != ' ' && s[i + 1] != '\t') ++i;  // an anchor or a tag
      } else {
        if (at_start) entry = i;
        at_start = false;
      }
      if (depth > limit) return DeepSpot{line_no, char_column(s, i)};
    }
    if (depth > limit) return DeepSpot{line_no, char_column(s, n)};
  }
  return {};
}

// Nodes in `node`, itself included.
std::uint64_t count_nodes(const DocNode& node) {
  std::uint64_t n = 1;
  for (const DocNode& item : node.items) n += count_nodes(item);
  for (const auto& member : node.members) n += count_nodes(member.second);
  return n;
}

// Builds the DocNode tree from yaml-cpp's parse events. The event level (rather than YAML::Node)
// keeps every key's position, sees duplicate keys that YAML::Node would silently merge, and tells
// plain scalars from quoted ones.
class DocBuilder : public YAML::EventHandler {
 public:
  DocBuilder(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') line_starts_.push_back(i + 1);
    }
  }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_++ > 0) fail_at(mark, "expected a single YAML document, found a second one");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    DocNode node;
    place(node, mark);
    finish(std::move(node), anchor, /*empty_value=*/true);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) fail_at(mark, "alias refers to a node that contains it");
    // Aliases of aliases grow exponentially (a "billion laughs" file): count what they copy.
    alias_nodes_ += it->second.second;
    if (alias_nodes_ > kMaxAliasNodes) {
      fail_at(mark, "aliases copy more than " + std::to_string(kMaxAliasNodes) +
                        " nodes (the limit for one file; " + std::to_string(alias_nodes_) +
                        " so far)");
    }
    DocNode node = it->second.first;
    place(node, mark);
    add(std::move(node), false);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    DocNode node;
    place(node, mark);
    node.kind = DocKind::kString;
    if (value.size() > kMaxStringBytes) {
      fail_at(mark, "string of " + std::to_string(value.size()) + " bytes, longer than " +
                        std::to_string(kMaxStringBytes) + " (the limit for one string value)");
    }
    node.text = value;
    // Tag "?" is a plain scalar, "!" a quoted or block one; !!str also forces a string.
    node.quoted = tag == "!" || tag == "tag:yaml.org,2002:str";
    finish(std::move(node), anchor, false);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(DocKind::kArray, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(DocKind::kObject, mark, anchor);
  }
  void OnMapEnd() override { close(); }

  DocNode take_root() {
    if (!has_root_) {
      root_.line = 1;
      root_.column = 1;
    }
    return std::move(root_);
  }

  // The key path of the value being read, for error messages.
  std::string path() const {
    std::string s;
    for (const Frame& f : stack_) {
      if (f.node.kind == DocKind::kArray) {
        s = index_key(s, f.node.items.size());
      } else if (f.have_key) {
        s = join_key(s, f.key);
      }
    }
    return s;
  }

  // yaml-cpp marks are 0-based and count bytes; ours are 1-based and count characters.
  std::pair<int, int> position_of(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return {0, 0};
    int column = mark.column + 1;
    const auto line = static_cast<std::size_t>(mark.line);
    const auto pos = static_cast<std::size_t>(mark.pos);
    if (line < line_starts_.size() && mark.pos >= 0 && pos <= text_.size() &&
        line_starts_[line] + static_cast<std::size_t>(mark.column) == pos) {
      column = 1;
      for (std::size_t i = line_starts_[line]; i < pos; ++i) {
        if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
      }
    }
    return {mark.line + 1, column};
  }

  InputLocation location_of(const YAML::Mark& mark) const {
    const auto [line, column] = position_of(mark);
    return InputLocation{file_, line, column, path()};
  }

 private:
  struct Frame {
    DocNode node;
    YAML::anchor_t anchor = YAML::NullAnchor;
    bool have_key = false;  // mapping: a key was read and its value comes next
    std::string key;
    int key_line = 0;
    int key_column = 0;
    bool key_plain = false;
    std::vector<bool> plain_keys;  // mapping: per member, whether its key was a plain scalar
  };

  [[noreturn]] void fail_at(const YAML::Mark& mark, const std::string& message) const {
    throw InputError(location_of(mark), message);
  }

  [[noreturn]] void fail_node(const DocNode& node, const std::string& key,
                              const std::string& message) const {
    throw InputError(InputLocation{file_, node.line, node.column, key}, message);
  }

  void place(DocNode& node, const YAML::Mark& mark) const {
    std::tie(node.line, node.column) = position_of(mark);
  }

  void open(DocKind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (expecting_key()) fail_at(mark, "mapping keys must be scalars, not a list or mapping");
    Frame f;
    f.node.kind = kind;
    place(f.node, mark);
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.node.kind == DocKind::kObject) {
      check_duplicates(f.node);
      apply_merges(f);
    }
    finish(std::move(f.node), f.anchor, false);
  }

  bool expecting_key() const {
    return !stack_.empty() && stack_.back().node.kind == DocKind::kObject &&
           !stack_.back().have_key;
  }

  void finish(DocNode node, YAML::anchor_t anchor, bool empty_value) {
    if (anchor != YAML::NullAnchor) anchors_[anchor] = {node, count_nodes(node)};
    add(std::move(node), empty_value);
  }

  void add(DocNode node, bool empty_value) {
    if (stack_.empty()) {
      root_ = std::move(node);
      has_root_ = true;
      return;
    }
    Frame& top = stack_.back();
    if (top.node.kind == DocKind::kArray) {
      top.node.items.push_back(std::move(node));
      return;
    }
    if (!top.have_key) {
      if (node.kind == DocKind::kNull) fail_node(node, path(), "mapping keys must not be empty");
      if (node.kind != DocKind::kString) {
        fail_node(node, path(), "mapping keys must be scalars, not a list or mapping");
      }
      top.key = std::move(node.text);
      top.key_line = node.line;
      top.key_column = node.column;
      top.key_plain = !node.quoted;
      top.have_key = true;
      return;
    }
    // An empty value is reported where the next token starts (often the next line); point at its
    // key instead.
    if (empty_value && node.line != top.key_line) {
      node.line = top.key_line;
      node.column = top.key_column;
    }
    top.node.members.emplace_back(std::move(top.key), std::move(node));
    top.node.key_marks.emplace_back(top.key_line, top.key_column);
    top.plain_keys.push_back(top.key_plain);
    top.key.clear();
    top.have_key = false;
  }

  void check_duplicates(const DocNode& object) const { require_unique_keys(file_, path(), object); }

  // "<<: *base" or "<<: [*a, *b]" copies members the mapping does not set itself; earlier
  // sources win over later ones.
  void apply_merges(Frame& f) const {
    DocNode& object = f.node;
    std::vector<std::size_t> merge_at;
    for (std::size_t i = 0; i < object.members.size(); ++i) {
      if (f.plain_keys[i] && object.members[i].first == "<<") merge_at.push_back(i);
    }
    if (merge_at.empty()) return;
    const std::size_t i = merge_at.front();  // duplicates were rejected, so there is one
    const DocNode merged = std::move(object.members[i].second);
    object.members.erase(object.members.begin() + static_cast<std::ptrdiff_t>(i));
    object.key_marks.erase(object.key_marks.begin() + static_cast<std::ptrdiff_t>(i));
    const std::string key = join_key(path(), "<<");
    std::vector<const DocNode*> sources;
    if (merged.kind == DocKind::kObject) {
      sources.push_back(&merged);
    } else if (merged.kind == DocKind::kArray) {
      for (const DocNode& item : merged.items) sources.push_back(&item);
    }
    if (sources.empty()) {
      fail_node(merged, key, "expected a mapping or a list of mappings to merge");
    }
    for (const DocNode* source : sources) {
      if (source->kind != DocKind::kObject) {
        fail_node(*source, key, "expected a mapping to merge, got " + describe_value(*source));
      }
      for (std::size_t m = 0; m < source->members.size(); ++m) {
        if (object.find(source->members[m].first) != nullptr) continue;
        object.members.push_back(source->members[m]);
        object.key_marks.push_back(source->key_marks[m]);
      }
    }
  }

  const std::string& text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;  // byte offset of each line's first character
  std::vector<Frame> stack_;              // open sequences and mappings
  std::unordered_map<YAML::anchor_t, std::pair<DocNode, std::uint64_t>> anchors_;  // and size
  std::uint64_t alias_nodes_ = 0;  // nodes copied by aliases so far
  DocNode root_;
  bool has_root_ = false;
  int documents_ = 0;
};

}  // namespace

Document parse_yaml(const std::string& text, const std::string& file) {
  const std::string deep_message = "nesting deeper than " + std::to_string(kMaxNestingDepth) +
                                   " levels (the limit for lists and mappings)";
  if (const DeepSpot deep = find_deep_nesting(text, kMaxNestingDepth); deep.line > 0) {
    throw InputError(InputLocation{file, deep.line, deep.column, ""}, deep_message);
  }
  std::istringstream stream(text);
  DocBuilder builder(text, file);
  try {
    YAML::Parser parser(stream);
    if (parser.HandleNextDocument(builder)) {
      // A second document fails inside OnDocumentStart.
      parser.HandleNextDocument(builder);
    }
  } catch (const YAML::DeepRecursion& e) {
    const auto [line, column] = builder.position_of(e.mark);
    throw InputError(InputLocation{file, line, column, ""}, deep_message);
  } catch (const YAML::Exception& e) {
    throw InputError(builder.location_of(e.mark), "invalid YAML: " + e.msg);
  }
  return Document{file, builder.take_root()};
}

}  // namespace relayfleet::io
