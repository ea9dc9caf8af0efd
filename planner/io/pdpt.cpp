#include "planner/io/pdpt.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "planner/core/error.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/text_lines.hpp"

namespace relayfleet::io {
namespace {

// The node kinds of a PDPT file, by the letter that starts their names.
constexpr std::string_view kKinds = "pdoet";

struct NodeRow {
  Vec2 at;
  long long load = 0;
  int line = 0;  // 0 = not read yet
  int load_column = 0;
};

class PdptParser {
 public:
  PdptParser(const std::string& text, std::string file)
      : file_(std::move(file)), lines_(split_lines(text)) {}

  PdptInstance parse();

 private:
  [[noreturn]] void fail(int line, int column, const std::string& key,
                         const std::string& what) const {
    throw InputError(InputLocation{file_, line, column, key}, what);
  }
  // The tokens of the next line that holds any, and its 1-based number; fails at the end.
  std::vector<Token> next_tokens(int* line, const std::string& expected);
  void expect_header(const std::vector<std::string>& names, const std::string& key);
  void read_counts();
  void read_node(int line, const std::vector<Token>& tokens);
  std::vector<NodeRow>& rows_of(char kind) { return rows_[kKinds.find(kind)]; }
  PdptInstance finish() const;

  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;
  long long requests_ = 0, vehicles_ = 0, stations_ = 0, capacity_ = 0;
  std::vector<NodeRow> rows_[5];
};

std::vector<Token> PdptParser::next_tokens(int* line, const std::string& expected) {
  for (; next_ < lines_.size(); ++next_) {
    std::vector<Token> tokens = tokenize(lines_[next_]);
    if (tokens.empty()) continue;
    *line = static_cast<int>(++next_);
    return tokens;
  }
  fail(static_cast<int>(lines_.size()), 0, "",
       "expected " + expected + " before the end of the file");
}

void PdptParser::expect_header(const std::vector<std::string>& names, const std::string& key) {
  std::string wanted;
  for (const std::string& n : names) wanted += (wanted.empty() ? "" : " ") + n;
  int line = 0;
  const std::vector<Token> tokens = next_tokens(&line, "the header '" + wanted + "'");
  bool same = tokens.size() == names.size();
  for (std::size_t i = 0; same && i < names.size(); ++i) same = tokens[i].text == names[i];
  if (!same) fail(line, tokens[0].column, key, "expected the header '" + wanted + "'");
}

void PdptParser::read_counts() {
  expect_header({"nr", "nv", "nt", "capacity"}, "nr");
  int line = 0;
  const std::vector<Token> tokens = next_tokens(&line, "the counts 'nr nv nt capacity'");
  if (tokens.size() != 4) fail(line, tokens[0].column, "nr", "expected 'nr nv nt capacity'");
  const char* keys[] = {"nr", "nv", "nt", "capacity"};
  const long long lowest[] = {1, 1, 1, 1};
  const long long highest[] = {kMaxGoals, kMaxRobots, kMaxRelays, kMaxCapacity};
  long long* values[] = {&requests_, &vehicles_, &stations_, &capacity_};
  for (int i = 0; i < 4; ++i) {
    const std::optional<long long> v = to_integer(tokens[i].text);
    if (!v || *v < lowest[i] || *v > highest[i]) {
      std::string what = "expected an integer from " + std::to_string(lowest[i]) + " to " +
                         std::to_string(highest[i]) + ", found '" + std::string(tokens[i].text) +
                         "'";
      if (i == 2 && v && *v == 0) {
        what +=
            " (relayfleet reads no transfer points as handoffs anywhere, so a file without "
            "transfer stations cannot be read as a PDPT instance)";
      }
      fail(line, tokens[i].column, keys[i], what);
    }
    *values[i] = *v;
  }
  rows_of('p').resize(requests_);
  rows_of('d').resize(requests_);
  rows_of('o').resize(vehicles_);
  rows_of('e').resize(vehicles_);
  rows_of('t').resize(stations_);
}

void PdptParser::read_node(int line, const std::vector<Token>& tokens) {
  const std::string name(tokens[0].text);
  if (tokens.size() != 6) fail(line, tokens[0].column, name, "expected 'node x y a b load'");
  const std::size_t kind = kKinds.find(name[0]);
  const std::optional<long long> index =
      kind == std::string_view::npos ? std::nullopt : to_integer(tokens[0].text.substr(1));
  std::vector<NodeRow>* rows = kind == std::string_view::npos ? nullptr : &rows_[kind];
  if (!index || *index < 0 || *index >= static_cast<long long>(rows->size())) {
    fail(line, tokens[0].column, name,
         "expected a node p0..p" + std::to_string(requests_ - 1) + ", d0..d" +
             std::to_string(requests_ - 1) + ", o0..o" + std::to_string(vehicles_ - 1) + ", e0..e" +
             std::to_string(vehicles_ - 1) + " or t0..t" + std::to_string(stations_ - 1));
  }
  NodeRow& row = (*rows)[*index];
  if (row.line != 0) {
    fail(line, tokens[0].column, name,
         "node appears twice (first on line " + std::to_string(row.line) + ")");
  }
  double xy[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    const std::optional<double> v = to_number(tokens[1 + i].text);
    if (!v || std::abs(*v) > kMaxCoordinate) {
      fail(line, tokens[1 + i].column, name,
           std::string(v ? "expected a coordinate within +-1e7 m" : "expected a number") +
               ", found '" + std::string(tokens[1 + i].text) + "'");
    }
    xy[i] = *v;
  }
  if (tokens[3].text != "0" || tokens[4].text != "999") {
    fail(line, tokens[3].column, name,
         "expected the time window '0 999' (none); time windows are not supported, found '" +
             std::string(tokens[3].text) + " " + std::string(tokens[4].text) + "'");
  }
  const std::optional<long long> load = to_integer(tokens[5].text);
  if (!load) {
    fail(line, tokens[5].column, name,
         "expected an integer load, found '" + std::string(tokens[5].text) + "'");
  }
  const char k = name[0];
  if (k == 'p' && (*load < 1 || *load > capacity_)) {
    fail(line, tokens[5].column, name,
         "expected a pickup load from 1 to the capacity " + std::to_string(capacity_) + ", found " +
             std::to_string(*load));
  }
  if ((k == 'o' || k == 'e' || k == 't') && *load != 0) {
    fail(line, tokens[5].column, name,
         "expected load 0 at a vehicle's start or end or a transfer station, found " +
             std::to_string(*load));
  }
  row = NodeRow{{xy[0], xy[1]}, *load, line, tokens[5].column};
}

PdptInstance PdptParser::parse() {
  read_counts();
  expect_header({"node", "x", "y", "a", "b", "load"}, "node");
  const long long nodes = 2 * requests_ + 2 * vehicles_ + stations_;
  for (long long read = 0; read < nodes; ++read) {
    int line = 0;
    const std::vector<Token> tokens =
        next_tokens(&line, std::to_string(nodes) + " node rows (2 nr + 2 nv + nt), found " +
                               std::to_string(read));
    read_node(line, tokens);
  }
  for (; next_ < lines_.size(); ++next_) {
    const std::vector<Token> tokens = tokenize(lines_[next_]);
    if (!tokens.empty()) {
      fail(static_cast<int>(next_) + 1, tokens[0].column, std::string(tokens[0].text),
           "expected the end of the file after " + std::to_string(nodes) + " node rows");
    }
  }
  return finish();
}

PdptInstance PdptParser::finish() const {
  // Every node was read: the row count matched and none repeated.
  const std::vector<NodeRow>& pickups = rows_[0];
  const std::vector<NodeRow>& deliveries = rows_[1];
  for (std::size_t i = 0; i < deliveries.size(); ++i) {
    if (deliveries[i].load != -pickups[i].load) {
      fail(deliveries[i].line, deliveries[i].load_column, "d" + std::to_string(i),
           "expected load " + std::to_string(-pickups[i].load) + " (minus the load of p" +
               std::to_string(i) + "), found " + std::to_string(deliveries[i].load));
    }
  }
  PdptInstance instance;
  instance.name = std::filesystem::path(file_).filename().string();
  Scenario& s = instance.scenario;
  s.has_depot = false;
  s.capacity = static_cast<int>(capacity_);
  s.speed = 1.0;
  s.service_time = 0.0;
  for (std::size_t i = 0; i < pickups.size(); ++i) {
    s.origins.push_back(pickups[i].at);
    s.goals.push_back(deliveries[i].at);
    s.sizes.push_back(static_cast<int>(pickups[i].load));
  }
  for (std::size_t k = 0; k < rows_[2].size(); ++k) {
    s.robots.push_back(rows_[2][k].at);
    s.ends.emplace_back(rows_[3][k].at);
  }
  for (const NodeRow& t : rows_[4]) s.transfer_points.push_back(t.at);
  // The workspace: the bounding box of every point, with a margin so no point lies on its edge.
  Vec2 lo = pickups[0].at, hi = pickups[0].at;
  for (const std::vector<NodeRow>& rows : rows_) {
    for (const NodeRow& r : rows) {
      lo = {std::min(lo.x, r.at.x), std::min(lo.y, r.at.y)};
      hi = {std::max(hi.x, r.at.x), std::max(hi.y, r.at.y)};
    }
  }
  const double margin =
      std::max(kPdptMinMargin, kPdptMarginFraction * std::max(hi.x - lo.x, hi.y - lo.y));
  lo = {lo.x - margin, lo.y - margin};
  hi = {hi.x + margin, hi.y + margin};
  s.workspace = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  return instance;
}

// One row of the results table: Instance, Status, Objective, Gap, Time, Model.
void read_result_row(const std::vector<std::string_view>& fields, int line, const std::string& file,
                     std::map<std::string, PdptBest>* best) {
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw InputError(InputLocation{file, line, 0, key}, what);
  };
  if (fields.size() != 6) {
    fail("", "expected 6 tab-separated fields (Instance Status Objective Gap Time Model), found " +
                 std::to_string(fields.size()));
  }
  const auto value = [&](std::string_view text, const std::string& key) {
    if (text == "inf") return kUnlimited;
    const std::optional<double> v = to_number(text);
    if (!v || *v < 0.0)
      fail(key, "expected a number >= 0 or inf, found '" + std::string(text) + "'");
    return *v;
  };
  const std::string_view status = fields[1];
  if (status != "OPTIMAL" && status != "FEASIBLE" && status != "TIMEOUT") {
    fail("Status", "expected OPTIMAL, FEASIBLE or TIMEOUT, found '" + std::string(status) + "'");
  }
  const double objective = value(fields[2], "Objective");
  const double gap = value(fields[3], "Gap");
  if (fields[0].empty()) fail("Instance", "expected an instance name");
  PdptBest& b = (*best)[std::string(fields[0])];
  b.objective = std::min(b.objective, objective);
  b.proven = b.proven || (status == "OPTIMAL" && gap == 0.0 && objective < kUnlimited);
}

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const std::size_t tab = line.find('\t');
    fields.push_back(trim(line.substr(0, tab)));
    if (tab == std::string_view::npos) return fields;
    line.remove_prefix(tab + 1);
  }
}

}  // namespace

PdptInstance parse_pdpt_instance(const std::string& text, const std::string& file) {
  return PdptParser(text, file).parse();
}

PdptInstance read_pdpt_instance(const std::string& path) {
  return parse_pdpt_instance(read_text_file(path, kPdptFileLimit), path);
}

std::map<std::string, PdptBest> parse_pdpt_results(const std::string& text,
                                                   const std::string& file) {
  const std::vector<std::string_view> lines = split_lines(text);
  std::map<std::string, PdptBest> best;
  bool header = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    const std::string_view text_line = trim(lines[i]);
    if (text_line.empty() || text_line.front() == '#') continue;
    const std::vector<std::string_view> fields = split_tabs(lines[i]);
    if (!header) {
      const std::vector<std::string_view> names = {"Instance", "Status", "Objective",
                                                   "Gap",      "Time",   "Model"};
      if (fields != names) {
        throw InputError(InputLocation{file, line, 1, "Instance"},
                         "expected the header 'Instance Status Objective Gap Time Model' (tab "
                         "separated)");
      }
      header = true;
      continue;
    }
    read_result_row(fields, line, file, &best);
  }
  if (!header) throw InputError(InputLocation{file, 0, 0, "Instance"}, "missing header");
  return best;
}

std::map<std::string, PdptBest> read_pdpt_results(const std::string& path) {
  return parse_pdpt_results(read_text_file(path, kPdptFileLimit), path);
}

}  // namespace relayfleet::io
