#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "planner/io/csv.hpp"
#include "planner/io/jsonl.hpp"

using namespace relayfleet;

namespace {

// Splits one RFC 4180 record (without its line break) back into fields.
std::vector<std::string> parse_record(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

TEST_CASE("CSV fields are quoted as RFC 4180 says", "[io][csv]") {
  CHECK(io::csv_field("plain") == "plain");
  CHECK(io::csv_field("") == "");
  CHECK(io::csv_field("a,b") == "\"a,b\"");
  CHECK(io::csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(io::csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(io::csv_record({"x", "1.5", "y,z"}) == "x,1.5,\"y,z\"\n");
  const std::vector<std::string> fields = {"world, with comma", "\"quoted\"", "", "3", "a\"b,c"};
  std::string record = io::csv_record(fields);
  REQUIRE(record.back() == '\n');
  record.pop_back();
  CHECK(parse_record(record) == fields);
}

TEST_CASE("JSON Lines are read line by line with the file's line numbers", "[io][jsonl]") {
  const std::string text = "{\"a\": 1}\n\n  \n{\"a\": 2}\n{\"a\": 3}";
  std::vector<int> lines;
  std::vector<int> columns;
  const std::size_t read = io::read_json_lines(text, "x.jsonl", [&](const io::Document& doc, int line) {
    lines.push_back(line);
    columns.push_back(doc.root.find("a")->line);
  });
  CHECK(read == text.size());
  CHECK(lines == std::vector<int>{1, 4, 5});
  CHECK(columns == std::vector<int>{1, 4, 5});  // every node carries the line of the file

  // A journal skips a last line cut off by a kill, and says how much it read.
  std::vector<int> complete;
  const std::size_t kept = io::read_json_lines(
      "{\"a\": 1}\n{\"a\": 2}\n{\"a\"", "j.jsonl",
      [&](const io::Document&, int line) { complete.push_back(line); }, {.skip_partial_tail = true});
  CHECK(complete == std::vector<int>{1, 2});
  CHECK(kept == 18);

  try {
    io::read_json_lines("{\"a\": 1}\n{\"a\": }\n", "bad.jsonl", [](const io::Document&, int) {});
    FAIL("accepted broken JSON");
  } catch (const InputError& e) {
    CHECK(e.where().file == "bad.jsonl");
    CHECK(e.where().line == 2);
  }
}
