// Tests for the input-document layer: JSON and YAML parsing with positions, the as_* conversions,
// Fields, suggest() and the text file helpers.

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/io/doc.hpp"
#include "planner/io/fields.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/yaml_doc.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

namespace fs = std::filesystem;
using relayfleet::InputError;
using relayfleet::Vec2;
using namespace relayfleet::io;

namespace {

using relayfleet::testing::input_error_of;
const auto error_of = input_error_of;

// Checks an error's file, position, key path and that its message contains `part`.
void check_error(const InputError& e, const std::string& file, int line, int column,
                 const std::string& key, const std::string& part) {
  INFO("message: " << e.what());
  CHECK(e.where().file == file);
  CHECK(e.where().line == line);
  CHECK(e.where().column == column);
  CHECK(e.where().key == key);
  CHECK_THAT(e.detail(), Catch::Contains(part));
  const std::string prefix =
      line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ":"
               : file + ":";
  CHECK_THAT(std::string(e.what()), Catch::StartsWith(prefix));
  if (!key.empty()) CHECK_THAT(std::string(e.what()), Catch::Contains("'" + key + "'"));
}

InputError json_error(const std::string& text) {
  return error_of([&] { parse_json(text, "in.json"); });
}

InputError yaml_error(const std::string& text) {
  return error_of([&] { parse_yaml(text, "in.yaml"); });
}

// A fresh empty directory under the system temporary directory, removed when it goes out of scope.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("relayfleet_test_doc_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename());
    return names;
  }
};


}  // namespace

TEST_CASE("parse_json reads values with their positions", "[io][json]") {
  const std::string text =
      "{\n"
      "  \"name\": \"depot\",\n"
      "  \"count\": 3,\n"
      "  \"ratio\": -1.5e2,\n"
      "  \"ok\": true,\n"
      "  \"none\": null,\n"
      "  \"pts\": [[0, 1], [2.5, -3]],\n"
      "  \"esc\": \"a\\\"b\\\\c\\/\\n\\u00e9\\ud83d\\ude00\"\n"
      "}\n";
  const Document doc = parse_json(text, "plan.json");
  CHECK(doc.file == "plan.json");
  const DocNode& root = doc.root;
  REQUIRE(root.kind == DocKind::kObject);
  CHECK(root.line == 1);
  CHECK(root.column == 1);
  REQUIRE(root.members.size() == 7);
  REQUIRE(root.key_marks.size() == 7);
  CHECK(root.members[0].first == "name");
  CHECK(root.members[6].first == "esc");
  CHECK(root.key_marks[1] == std::pair<int, int>{3, 3});

  const DocNode* name = root.find("name");
  REQUIRE(name != nullptr);
  CHECK(name->kind == DocKind::kString);
  CHECK(name->quoted);
  CHECK(name->text == "depot");
  CHECK(name->line == 2);
  CHECK(name->column == 11);

  const DocNode& count = *root.find("count");
  CHECK(count.kind == DocKind::kNumber);
  CHECK(count.text == "3");
  CHECK(count.number == 3.0);
  CHECK(count.line == 3);
  CHECK(count.column == 12);
  CHECK(Value(doc, count, "count").integer() == 3);

  CHECK(root.find("ratio")->number == -150.0);
  CHECK(root.find("ratio")->text == "-1.5e2");
  CHECK(root.find("ok")->kind == DocKind::kBool);
  CHECK(root.find("ok")->boolean);
  CHECK(root.find("none")->kind == DocKind::kNull);
  CHECK(root.find("missing") == nullptr);

  const DocNode& pts = *root.find("pts");
  REQUIRE(pts.items.size() == 2);
  CHECK(pts.items[1].line == 7);
  CHECK(pts.items[1].column == 19);
  CHECK(pts.items[1].items[1].column == 25);
  const std::vector<Vec2> points = Value(doc, pts, "pts").points();
  REQUIRE(points.size() == 2);
  CHECK(points[0] == Vec2{0.0, 1.0});
  CHECK(points[1] == Vec2{2.5, -3.0});

  CHECK(root.find("esc")->text == "a\"b\\c/\n\xC3\xA9\xF0\x9F\x98\x80");
}

TEST_CASE("parse_json counts columns in characters and accepts edge values", "[io][json]") {
  // "é" is two bytes but one column.
  const Document doc = parse_json("{\"\xC3\xA9\": 1, \"x\": 2}", "u.json");
  CHECK(doc.root.key_marks[1] == std::pair<int, int>{1, 10});
  CHECK(doc.root.find("x")->column == 15);

  const Document bom = parse_json("\xEF\xBB\xBF [true]", "bom.json");
  CHECK(bom.root.column == 2);

  CHECK(parse_json("  \"s\" ", "s.json").root.text == "s");
  CHECK(parse_json("-0", "n.json").root.number == 0.0);
  CHECK(parse_json("1e-400", "n.json").root.number == 0.0);  // underflows to zero
  CHECK(parse_json("[\"\\u0000\"]", "n.json").root.items[0].text == std::string(1, '\0'));
  CHECK(parse_json("{}", "e.json").root.members.empty());
  CHECK(parse_json("[]", "e.json").root.items.empty());

  // Exact 64-bit integers survive (a double would round them).
  const Document big =
      parse_json("{\"seed\": 18446744073709551615, \"low\": -9223372036854775808}", "b.json");
  CHECK(Value(big, *big.root.find("seed"), "seed").uint64() == UINT64_MAX);
  CHECK(Value(big, *big.root.find("low"), "low").integer() == INT64_MIN);

  std::string deep(kMaxJsonDepth, '[');
  deep += std::string(kMaxJsonDepth, ']');
  CHECK_NOTHROW(parse_json(deep, "deep.json"));
}

TEST_CASE("parse_json reports syntax errors with line, column and key", "[io][json]") {
  check_error(json_error("{\"a\": [1, 2,]}"), "in.json", 1, 13, "a[2]", "trailing comma");
  check_error(json_error("{\"a\": 1,\n \"b\": tru}"), "in.json", 2, 7, "b", "'tru'");
  check_error(json_error("[01]"), "in.json", 1, 2, "[0]", "leading zeros");
  check_error(json_error("{\"x\": NaN}"), "in.json", 1, 7, "x", "NaN");
  check_error(json_error("{\"x\": -Infinity}"), "in.json", 1, 7, "x", "Infinity");
  check_error(json_error("[+1]"), "in.json", 1, 2, "[0]", "'+'");
  check_error(json_error("[1.]"), "in.json", 1, 4, "[0]", "digit after '.'");
  check_error(json_error("[1e]"), "in.json", 1, 4, "[0]", "exponent");
  check_error(json_error("[1e400]"), "in.json", 1, 2, "[0]", "too large");
  check_error(json_error("{} x"), "in.json", 1, 4, "", "after the JSON value");
  check_error(json_error(""), "in.json", 1, 1, "", "end of file");
  check_error(json_error("{\"a\": {\"b\": \"x\\qy\"}}"), "in.json", 1, 15, "a.b", "invalid escape");
  check_error(json_error("[\"\\ud800x\"]"), "in.json", 1, 3, "[0]", "surrogate");
  check_error(json_error("[\"\\udc00\"]"), "in.json", 1, 3, "[0]", "surrogate");
  check_error(json_error("[\"\\u12G4\"]"), "in.json", 1, 3, "[0]", "hex digits");
  check_error(json_error("[\"ok\", \"\xFF\"]"), "in.json", 1, 9, "[1]", "UTF-8");
  check_error(json_error("[\"a\tb\"]"), "in.json", 1, 4, "[0]", "control character");
  check_error(json_error("{\"k\": \"abc\n\"}"), "in.json", 1, 7, "k", "unterminated string");
  check_error(json_error("{\"k\": \"abc"), "in.json", 1, 7, "k", "unterminated string");
  check_error(json_error("{\"k\" 1}"), "in.json", 1, 6, "", "expected ':'");
  check_error(json_error("{\"k\": 1 \"j\": 2}"), "in.json", 1, 9, "", "expected ',' or '}'");
  check_error(json_error("{k: 1}"), "in.json", 1, 2, "", "double quotes");
  check_error(json_error("{\"k\": 1,}"), "in.json", 1, 9, "", "trailing comma");
  check_error(json_error("[1 2]"), "in.json", 1, 4, "[0]", "expected ',' or ']'");
  check_error(json_error("{\"a\": [1]\n  \"b\": 2}"), "in.json", 2, 3, "",
              "missing ',' before this key?");
  check_error(json_error("['a']"), "in.json", 1, 2, "[0]", "double quotes");
  check_error(json_error("[1, // c\n 2]"), "in.json", 1, 5, "[1]", "expected a value");
  std::string deep(kMaxJsonDepth + 1, '[');
  deep += std::string(kMaxJsonDepth + 1, ']');
  check_error(json_error(deep), "in.json", 1, kMaxJsonDepth + 1, std::string(), "nesting deeper");
}

TEST_CASE("parse_json rejects duplicate keys, naming the key", "[io][json]") {
  const InputError e = json_error("{\"a\": 1, \"b\": {\"c\": 1,\n \"c\": 2}}");
  check_error(e, "in.json", 2, 2, "b.c", "duplicate key 'c'");
  CHECK_THAT(e.detail(), Catch::Contains("first at line 1, column 16"));

  // Large objects take the sorted path; the first repeat in file order is reported.
  std::string text = "{";
  for (int i = 0; i < 40; ++i) {
    text += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ", ";
  }
  text += "\"k30\": 0, \"k5\": 0}";
  const InputError big = json_error(text);
  CHECK(big.where().key == "k30");
  CHECK_THAT(big.detail(), Catch::Contains("duplicate key 'k30'"));
}

TEST_CASE("parse_yaml reads plain and quoted scalars with positions", "[io][yaml]") {
  const std::string text =
      "name: depot\n"
      "count: 3\n"
      "ratio: 1e3\n"
      "flag: true\n"
      "quoted: \"42\"\n"
      "none: ~\n"
      "empty:\n"
      "list:\n"
      "  - [0, 1]\n"
      "  - [2.5, -3]\n"
      "inf: .inf\n"
      "hex: 0x1F\n"
      "block: |\n"
      "  7\n"
      "\xC3\xA9t\xC3\xA9: [1, 2]\n";
  const Document doc = parse_yaml(text, "w.yaml");
  const DocNode& root = doc.root;
  REQUIRE(root.kind == DocKind::kObject);
  REQUIRE(root.members.size() == 12);
  CHECK(root.line == 1);
  CHECK(root.column == 1);

  const DocNode& count = *root.find("count");
  CHECK(count.kind == DocKind::kString);
  CHECK_FALSE(count.quoted);
  CHECK(count.line == 2);
  CHECK(count.column == 8);
  CHECK(root.key_marks[1] == std::pair<int, int>{2, 1});
  CHECK(Value(doc, count, "count").integer() == 3);
  CHECK(Value(doc, *root.find("ratio"), "ratio").number() == 1000.0);
  CHECK(Value(doc, *root.find("ratio"), "ratio").integer() == 1000);
  CHECK(Value(doc, *root.find("flag"), "flag").boolean());
  CHECK(root.find("quoted")->quoted);
  CHECK(Value(doc, *root.find("quoted"), "quoted").text() == "42");
  CHECK(root.find("none")->kind == DocKind::kNull);
  // An empty value is placed at its key rather than at the next line.
  CHECK(root.find("empty")->kind == DocKind::kNull);
  CHECK(root.find("empty")->line == 7);
  CHECK(root.find("empty")->column == 1);
  const DocNode& list = *root.find("list");
  REQUIRE(list.kind == DocKind::kArray);
  CHECK(list.items[1].line == 10);
  CHECK(list.items[1].column == 5);
  CHECK(list.items[1].items[1].column == 11);
  CHECK(Value(doc, list, "list").points() == std::vector<Vec2>{{0, 1}, {2.5, -3}});
  CHECK(Value(doc, *root.find("inf"), "").is_number());
  CHECK(Value(doc, *root.find("hex"), "hex").integer() == 31);
  CHECK(root.find("block")->quoted);  // block scalars are strings
  CHECK(root.find("block")->text == "7\n");
  // Columns count characters: "été: [" puts '[' in column 6.
  CHECK(root.find("\xC3\xA9t\xC3\xA9")->column == 6);
}

TEST_CASE("parse_yaml handles empty documents, anchors and merge keys", "[io][yaml]") {
  const Document empty = parse_yaml("", "e.yaml");
  CHECK(empty.root.kind == DocKind::kNull);
  CHECK(empty.root.line == 1);
  CHECK(parse_yaml("# only a comment\n", "e.yaml").root.kind == DocKind::kNull);

  const Document doc = parse_yaml(
      "base: &b {speed: 1.5, size: 2}\n"
      "robot:\n"
      "  <<: *b\n"
      "  size: 3\n"
      "copy: *b\n",
      "m.yaml");
  const DocNode& robot = *doc.root.find("robot");
  REQUIRE(robot.members.size() == 2);
  CHECK(robot.find("<<") == nullptr);
  CHECK(Value(doc, *robot.find("size"), "robot.size").number() == 3.0);
  CHECK(Value(doc, *robot.find("speed"), "robot.speed").number() == 1.5);
  CHECK(robot.key_marks.size() == robot.members.size());
  const DocNode& copy = *doc.root.find("copy");
  CHECK(copy.kind == DocKind::kObject);
  CHECK(copy.line == 5);
  CHECK(copy.column == 7);
}

TEST_CASE("parse_yaml reports errors with line, column and key", "[io][yaml]") {
  check_error(yaml_error("a: [1, 2\nb: 3\n"), "in.yaml", 2, 2, "a[2]", "invalid YAML");
  check_error(yaml_error("a: 1\n  b: 2\n"), "in.yaml", 2, 4, "", "illegal map value");

  const InputError dup = yaml_error("a: 1\nb:\n  c: 1\n  c: 2\n");
  check_error(dup, "in.yaml", 4, 3, "b.c", "duplicate key 'c'");
  CHECK_THAT(dup.detail(), Catch::Contains("first at line 3, column 3"));
  check_error(yaml_error("robots:\n  - {id: 1, id: 2}\n"), "in.yaml", 2, 13, "robots[0].id",
              "duplicate key 'id'");

  check_error(yaml_error("a: 1\n---\nb: 2\n"), "in.yaml", 2, 1, "", "single YAML document");
  check_error(yaml_error("? [1, 2]\n: x\n"), "in.yaml", 1, 3, "", "keys must be scalars");
  check_error(yaml_error("a: *nope\n"), "in.yaml", 1, 4, "a", "anchor");
  check_error(yaml_error("x:\n  <<: 3\n"), "in.yaml", 2, 7, "x.<<", "to merge");
}

TEST_CASE("conversions name the key and what was expected", "[io][doc]") {
  const Document doc = parse_yaml(
      "robots:\n"
      "  count: abc\n"
      "  zero: 0\n"
      "  half: 1.5\n"
      "  quoted: \"3\"\n"
      "  yes: yes\n"
      "  nan: .nan\n"
      "  inf: -.inf\n"
      "  neg: -1\n"
      "  big: 99999999999999999999\n"
      "  p3: [1, 2, 3]\n"
      "  pts: [[0, 0], [1, x]]\n"
      "  ints: [1, 2, 3000000000]\n"
      "  none:\n"
      "  map: {a: 1}\n",
      "worlds/x.yaml");
  const DocNode& r = *doc.root.find("robots");
  auto at = [&](const std::string& k) -> const DocNode& { return *r.find(k); };

  const InputError count =
      error_of([&] { Value(doc, at("count"), "robots.count").integer(1, INT64_MAX); });
  CHECK(std::string(count.what()) ==
        "worlds/x.yaml:2:10: 'robots.count': expected an integer >= 1, got \"abc\"");
  check_error(error_of([&] { Value(doc, at("zero"), "robots.zero").integer(1, 10); }), "worlds/x.yaml",
              3, 9, "robots.zero", "expected an integer in [1, 10], got 0");
  check_error(error_of([&] { Value(doc, at("half"), "robots.half").integer(); }), "worlds/x.yaml", 4, 9,
              "robots.half", "expected an integer, got 1.5");
  check_error(error_of([&] { Value(doc, at("quoted"), "robots.quoted").number(); }), "worlds/x.yaml", 5,
              11, "robots.quoted", "expected a number, got \"3\" (quoted");
  check_error(error_of([&] { Value(doc, at("quoted"), "robots.quoted").integer(); }), "worlds/x.yaml", 5,
              11, "robots.quoted", "quoted");
  check_error(error_of([&] { Value(doc, at("yes"), "robots.yes").boolean(); }), "worlds/x.yaml", 6, 8,
              "robots.yes", "expected true or false, got \"yes\"");
  check_error(error_of([&] { Value(doc, at("nan"), "robots.nan").number(); }), "worlds/x.yaml", 7, 8,
              "robots.nan", "not finite");
  check_error(error_of([&] { Value(doc, at("inf"), "robots.inf").number(); }), "worlds/x.yaml", 8, 8,
              "robots.inf", "not finite");
  check_error(error_of([&] { Value(doc, at("neg"), "robots.neg").number({0.0, 1.0}); }), "worlds/x.yaml",
              9, 8, "robots.neg", "expected a number in [0, 1], got -1");
  check_error(error_of([&] { Value(doc, at("neg"), "robots.neg").uint64(); }), "worlds/x.yaml", 9, 8,
              "robots.neg", "unsigned");
  check_error(error_of([&] { Value(doc, at("big"), "robots.big").integer(); }), "worlds/x.yaml", 10, 8,
              "robots.big", "out of range");
  check_error(error_of([&] { Value(doc, at("p3"), "robots.p3").point(); }), "worlds/x.yaml", 11, 7,
              "robots.p3", "expected a point [x, y], got a list of 3 items");
  check_error(error_of([&] { Value(doc, at("pts"), "robots.pts").points(); }), "worlds/x.yaml", 12, 21,
              "robots.pts[1][1]", "expected a number, got \"x\"");
  check_error(error_of([&] { Value(doc, at("ints"), "robots.ints").integers(); }), "worlds/x.yaml", 13,
              16, "robots.ints[2]", "expected an integer in [-2147483648, 2147483647]");
  check_error(error_of([&] { Value(doc, at("none"), "robots.none").text(); }), "worlds/x.yaml", 14, 3,
              "robots.none", "expected a string, got null");
  check_error(error_of([&] { Value(doc, at("map"), "robots.map").number(); }), "worlds/x.yaml", 15, 8,
              "robots.map", "expected a number, got a mapping");
  check_error(error_of([&] { Value(doc, at("count"), "robots.count").points(); }), "worlds/x.yaml", 2,
              10, "robots.count", "list of points");
  check_error(error_of([&] { Value(doc, at("big"), "robots.big").uint64(); }), "worlds/x.yaml", 10, 8,
              "robots.big", "out of range");
}

TEST_CASE("conversions accept what they should", "[io][doc]") {
  const Document doc = parse_json(
      "{\"i\": 3.0, \"e\": 3e2, \"f\": 0.25, \"b\": false, \"s\": \"txt\", \"n\": -7,"
      " \"u\": 12345678901234567890, \"l\": [4, -5], \"p\": [1, 2.5]}",
      "ok.json");
  auto at = [&](const std::string& k) -> const DocNode& { return *doc.root.find(k); };
  CHECK(Value(doc, at("i"), "i").integer() == 3);
  CHECK(Value(doc, at("e"), "e").integer() == 300);
  CHECK(Value(doc, at("e"), "e").uint64() == 300u);
  CHECK(Value(doc, at("f"), "f").number() == 0.25);
  CHECK_FALSE(Value(doc, at("b"), "b").boolean());
  CHECK(Value(doc, at("s"), "s").text() == "txt");
  CHECK(Value(doc, at("n"), "n").text() == "-7");
  CHECK(Value(doc, at("b"), "b").text() == "false");
  CHECK(Value(doc, at("n"), "n").integer(-10, 0) == -7);
  CHECK(Value(doc, at("u"), "u").uint64() == 12345678901234567890ULL);
  CHECK(Value(doc, at("l"), "l").integers() == std::vector<int>{4, -5});
  CHECK(Value(doc, at("p"), "p").point() == Vec2{1.0, 2.5});
  CHECK(Value(doc, at("n"), "").is_number());
  CHECK_FALSE(Value(doc, at("s"), "").is_number());
  CHECK(Value(doc, at("b"), "").is_bool());

  // A quoted JSON string is never a number, and a JSON string "true" is not a boolean.
  const Document q = parse_json("{\"x\": \"1.5\", \"t\": \"true\"}", "q.json");
  check_error(error_of([&] { Value(q, *q.root.find("x"), "x").number(); }), "q.json", 1, 7, "x",
              "quoted");
  check_error(error_of([&] { Value(q, *q.root.find("t"), "t").boolean(); }), "q.json", 1, 19, "t",
              "expected true or false");

  const Document y =
      parse_yaml("a: +12\nb: 0o17\nc: -2.5E-1\nd: TRUE\ne: False\nf: .5\n", "y.yaml");
  auto yat = [&](const std::string& k) -> const DocNode& { return *y.root.find(k); };
  CHECK(Value(y, yat("a"), "a").integer() == 12);
  CHECK(Value(y, yat("b"), "b").integer() == 15);
  CHECK(Value(y, yat("c"), "c").number() == -0.25);
  CHECK(Value(y, yat("d"), "d").boolean());
  CHECK_FALSE(Value(y, yat("e"), "e").boolean());
  CHECK(Value(y, yat("f"), "f").number() == 0.5);
  check_error(error_of([&] { Value(y, yat("a"), "a").uint64(); }), "y.yaml", 1, 4, "a", "no sign");
}

TEST_CASE("Fields reads required, optional and unknown keys", "[io][fields]") {
  const Document doc = parse_yaml(
      "robots:\n"
      "  cpacity: 4\n"
      "  speed: 1.2\n"
      "legacy: 1\n",
      "worlds/f.yaml");
  const Fields root(doc, doc.root, "", {"robots", "legacy", "name"});
  CHECK(root.path_of("robots") == "robots");
  CHECK(root.optional("name") == nullptr);
  check_error(error_of([&] { root.required("name"); }), "worlds/f.yaml", 1, 1, "name",
              "missing required key 'name'");
  check_error(error_of([&] { root.forbid("legacy", "'legacy' was removed; use 'robots'"); }),
              "worlds/f.yaml", 4, 1, "legacy", "was removed");
  CHECK_NOTHROW(root.forbid("name", "never thrown"));

  // An unknown key is refused as soon as the mapping is read, at the key itself.
  const DocNode& robots_node = root.required("robots");
  const InputError unknown =
      error_of([&] { Fields(doc, robots_node, "robots", {"capacity", "speed", "count"}); });
  check_error(unknown, "worlds/f.yaml", 2, 3, "robots.cpacity",
              "unknown key 'cpacity' (did you mean 'capacity'?); expected one of: capacity, "
              "speed, count");
  const Fields robots(doc, robots_node, root.path_of("robots"), {"cpacity", "speed", "count"});
  CHECK(robots.path_of("speed") == "robots.speed");
  CHECK(robots.number("speed") == 1.2);
  check_error(error_of([&] { robots.required("count"); }), "worlds/f.yaml", 2, 3, "robots.count",
              "missing required key 'count'");

  // No suggestion when nothing is close.
  const InputError no_guess = error_of([&] { Fields(doc, robots_node, "robots", {"alpha", "speed"}); });
  CHECK_THAT(no_guess.detail(), !Catch::Contains("did you mean"));
  CHECK_THAT(no_guess.detail(), Catch::Contains("expected one of: alpha, speed"));

  check_error(error_of([&] { Fields(doc, *doc.root.find("legacy"), "legacy", {}); }),
              "worlds/f.yaml", 4, 9, "legacy", "expected a mapping, got 1");
  const Document empty = parse_yaml("", "empty.yaml");
  check_error(error_of([&] { Fields(empty, empty.root, "", {"a"}); }), "empty.yaml", 1, 1, "",
              "expected a mapping, got an empty document");
  // A mapping that takes no keys says so.
  check_error(error_of([&] { Fields(doc, robots_node, "robots", {}); }), "worlds/f.yaml", 2, 3,
              "robots.cpacity", "this mapping takes no keys");

  // A mapping whose keys are data reads any key.
  const Fields any = Fields::any_keys(doc, robots_node, "robots");
  CHECK(any.optional("cpacity") != nullptr);
  CHECK(any.optional("anything") == nullptr);
  check_error(error_of([&] { Fields::any_keys(doc, *doc.root.find("legacy"), "legacy"); }),
              "worlds/f.yaml", 4, 9, "legacy", "expected a mapping");

  // JSON readers are as strict as YAML ones.
  const Document json = parse_json("{\n  \"format\": \"x\",\n  \"verison\": 1\n}", "p.json");
  check_error(error_of([&] { Fields(json, json.root, "", {"format", "version"}); }), "p.json", 3, 3,
              "verison", "did you mean 'version'?");
}

TEST_CASE("Fields' typed readers keep range, unit and message in one call", "[io][fields]") {
  const Document doc = parse_yaml(
      "dt: 0.5\nsteps: 3e2\nbad_dt: 20\nname: abc\nflag: true\nodd: 1.5\nmode: fast\n"
      "seed: 18446744073709551615\npts: [[1, 2], [3, 4]]\n",
      "c.yaml");
  const Fields f(doc, doc.root, "",
                 {"dt", "steps", "bad_dt", "name", "flag", "odd", "mode", "seed", "pts", "absent"});
  CHECK(f.number("dt", {0.0, 1.0, "s"}) == 0.5);
  CHECK(f.integer("steps", 1, 1000) == 300);
  check_error(error_of([&] { f.number("bad_dt", {1e-4, 10.0, "s"}); }), "c.yaml", 3, 9, "bad_dt",
              "expected a number in [1e-04, 10] (s), got 20");
  check_error(error_of([&] { f.integer("odd", 0, 10); }), "c.yaml", 6, 6, "odd", "expected an integer");
  CHECK(f.text("name") == "abc");
  CHECK(f.boolean("flag"));
  CHECK(f.choice("mode", {"fast", "slow"}) == "fast");
  check_error(error_of([&] { f.choice("name", {"fast", "slow"}); }), "c.yaml", 4, 7, "name",
              "expected one of fast, slow, got \"abc\"");
  CHECK(f.uint64("seed") == 18446744073709551615ULL);
  CHECK(f.points("pts").size() == 2);
  // Optional readers leave the value alone when the key is absent.
  double dt = 7.0;
  CHECK_FALSE(f.read("absent", &dt, {0.0, 1.0, "s"}));
  CHECK(dt == 7.0);
  CHECK(f.read("dt", &dt, {0.0, 1.0, "s"}));
  CHECK(dt == 0.5);
  int steps = 0;
  CHECK(f.read("steps", &steps, 0, 1000));
  CHECK(steps == 300);
  check_error(error_of([&] { f.read("steps", &steps, 0, 10); }), "c.yaml", 2, 8, "steps",
              "expected an integer in [0, 10]");
  check_error(error_of([&] { f.fail_at("absent", "needed here"); }), "c.yaml", 1, 1, "absent",
              "needed here");
}

TEST_CASE("suggest picks the closest candidate within the limit", "[io][doc]") {
  const std::vector<std::string> keys = {"capacity", "count", "speed", "robots"};
  CHECK(suggest("cpacity", keys) == "capacity");
  CHECK(suggest("cuont", keys) == "count");  // one transposition
  CHECK(suggest("robot", keys) == "robots");
  CHECK(suggest("spede", keys) == "speed");
  CHECK(suggest("xyz", keys).empty());
  CHECK(suggest("velocity", keys).empty());
  CHECK(suggest("a", {"b"}) == "b");
  CHECK(suggest("anything", {}).empty());
  CHECK(suggest("ab", {"ac", "ad"}) == "ac");  // ties go to the earlier candidate
}

TEST_CASE("describe names kinds and values for messages", "[io][doc]") {
  CHECK(describe(DocKind::kObject) == "a mapping");
  CHECK(describe(DocKind::kArray) == "a list");
  CHECK(describe(DocKind::kNumber) == "a number");
  DocNode s;
  s.kind = DocKind::kString;
  s.text = "line\n\"q\"";
  CHECK(describe_value(s) == "\"line\\n\\\"q\\\"\"");
  s.text = std::string(60, 'x');
  CHECK(describe_value(s) == "\"" + std::string(40, 'x') + "...\"");
}

TEST_CASE("read_text_file and write_file_atomic", "[io][file]") {
  TempDir dir;
  const std::string path = (dir.path / "out.json").string();

  write_file_atomic(path, "first");
  CHECK(relayfleet::testing::read_file(path) == "first");
  CHECK(read_text_file(path) == "first");
  // Replacing swaps in a new file (a reader of the old one still sees all of it) and leaves no
  // temporary behind.
  std::ifstream old_reader(path, std::ios::binary);
  const std::string large(1 << 20, 'z');
  write_file_atomic(path, large);
  CHECK(read_text_file(path) == large);
  CHECK(std::string(std::istreambuf_iterator<char>(old_reader), {}) == "first");
  write_file_atomic(path, "");
  CHECK(read_text_file(path).empty());
  CHECK(dir.entries() == std::vector<std::string>{"out.json"});

  // An existing file keeps its permissions.
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  write_file_atomic(path, "again");
  CHECK((fs::status(path).permissions() & fs::perms::all) ==
        (fs::perms::owner_read | fs::perms::owner_write));

  // A directory that does not exist: an error naming the path, and nothing created.
  const std::string missing = (dir.path / "no_such_dir" / "x.json").string();
  const InputError no_dir = error_of([&] { write_file_atomic(missing, "data"); });
  CHECK(no_dir.where().file == missing);
  CHECK_THAT(no_dir.detail(), Catch::StartsWith("cannot write file"));
  CHECK_FALSE(fs::exists(dir.path / "no_such_dir"));

  // A parent that is a file, not a directory: an error, and the file is untouched.
  const std::string under_file = path + "/x.json";
  const InputError not_dir = error_of([&] { write_file_atomic(under_file, "data"); });
  CHECK(not_dir.where().file == under_file);
  CHECK_THAT(not_dir.detail(), Catch::Contains("Not a directory"));
  CHECK(read_text_file(path) == "again");

  // The target is a directory: the rename fails and the temporary is removed.
  fs::create_directory(dir.path / "sub");
  const InputError is_dir = error_of([&] { write_file_atomic((dir.path / "sub").string(), "x"); });
  CHECK_THAT(is_dir.detail(), Catch::StartsWith("cannot write file"));
  CHECK(dir.entries().size() == 2);

  // A read-only directory (root ignores permissions, so only checked for other users).
  if (::geteuid() != 0) {
    const fs::path locked = dir.path / "locked";
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string target = (locked / "x.json").string();
    const InputError denied = error_of([&] { write_file_atomic(target, "data"); });
    CHECK(denied.where().file == target);
    CHECK_THAT(denied.detail(), Catch::Contains("cannot write file"));
    fs::permissions(locked, fs::perms::owner_all);
    CHECK(fs::is_empty(locked));
  }

  const std::string absent = (dir.path / "absent.yaml").string();
  const InputError unreadable = error_of([&] { read_text_file(absent); });
  CHECK(unreadable.where().file == absent);
  CHECK_THAT(unreadable.detail(), Catch::StartsWith("cannot read file: "));
  CHECK_THAT(error_of([&] { read_text_file(dir.path.string()); }).detail(),
             Catch::StartsWith("cannot read file: "));
}

TEST_CASE("load_json_file and load_yaml_file name the file in errors", "[io][file]") {
  TempDir dir;
  const std::string json_path = (dir.path / "plan.json").string();
  const std::string yaml_path = (dir.path / "world.yaml").string();
  write_file_atomic(json_path, "{\"format\": \"relayfleet-plan\",\n \"steps\": [1, 2,]}\n");
  write_file_atomic(yaml_path, "robots:\n  count: 2\n");

  check_error(error_of([&] { load_json_file(json_path); }), json_path, 2, 17, "steps[2]",
              "trailing comma");
  const Document world = load_yaml_file(yaml_path);
  CHECK(world.file == yaml_path);
  const DocNode& count = *world.root.find("robots")->find("count");
  CHECK(Value(world, count, "robots.count").integer(1, 100) == 2);
  CHECK(location(world, count, "robots.count").line == 2);
  check_error(error_of([&] { load_yaml_file((dir.path / "none.yaml").string()); }),
              (dir.path / "none.yaml").string(), 0, 0, "", "cannot read file");
}
