#include "planner/io/cvrplib.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/text_file.hpp"
#include "planner/io/text_lines.hpp"

namespace relayfleet::io {
namespace {

// Reads .vrp text line by line: "KEY : value" headers, then sections of DIMENSION entries.
class VrpParser {
 public:
  VrpParser(const std::string& text, std::string file)
      : file_(std::move(file)), lines_(split_lines(text)) {}

  CvrplibInstance parse();

 private:
  [[noreturn]] void fail(int line, int column, const std::string& key,
                         const std::string& what) const {
    throw InputError(InputLocation{file_, line, column, key}, what);
  }
  long long integer(const Token& token, int line, const std::string& key,
                    const std::string& what) const {
    const std::optional<long long> value = to_integer(token.text);
    if (!value) fail(line, token.column, key, what + ", found '" + std::string(token.text) + "'");
    return *value;
  }
  void parse_header(int line, std::string_view text, std::size_t colon);
  std::size_t parse_section(const std::string& section, std::size_t next);
  int node_id(const Token& token, int line, const std::string& key) const;
  void read_coordinates(std::size_t index, const std::vector<Token>& tokens);
  void read_demand(std::size_t index, const std::vector<Token>& tokens);
  std::size_t read_depots(std::size_t next);
  CvrplibInstance finish() const;

  std::string file_;
  std::vector<std::string_view> lines_;
  std::string name_;
  std::set<std::string> keys_seen_;
  bool type_seen_ = false;
  bool weight_type_seen_ = false;
  long long dimension_ = -1;
  long long capacity_ = -1;
  int dimension_line_ = 0;
  std::vector<Vec2> coordinates_;
  std::vector<int> demand_;
  std::vector<int> demand_line_;  // line of each demand entry, for the capacity check
  bool coordinates_seen_ = false, demand_seen_ = false, depot_seen_ = false;
};

void VrpParser::parse_header(int line, std::string_view text, std::size_t colon) {
  const std::string key(trim(text.substr(0, colon)));
  const std::string_view value = trim(text.substr(colon + 1));
  const int column = static_cast<int>(text.find_first_not_of(" \t", colon + 1)) + 1;
  const Token token{value, column};
  if (!keys_seen_.insert(key).second) fail(line, 1, key, "key appears twice");
  if (key == "NAME") {
    name_ = std::string(value);
  } else if (key == "COMMENT") {
    // Free text.
  } else if (key == "TYPE") {
    if (value != "CVRP")
      fail(line, column, key, "expected CVRP, found '" + std::string(value) + "'");
    type_seen_ = true;
  } else if (key == "EDGE_WEIGHT_TYPE") {
    if (value != "EUC_2D") {
      fail(line, column, key, "only EUC_2D is supported, found '" + std::string(value) + "'");
    }
    weight_type_seen_ = true;
  } else if (key == "DIMENSION") {
    dimension_ = integer(token, line, key, "expected an integer number of nodes");
    if (dimension_ < 1 || dimension_ > kMaxGoals + 1) {
      fail(line, column, key,
           "expected 1 to " + std::to_string(kMaxGoals + 1) +
               " nodes (the depot included), found " + std::string(token.text));
    }
    dimension_line_ = line;
  } else if (key == "CAPACITY") {
    capacity_ = integer(token, line, key, "expected a positive integer capacity");
    if (capacity_ <= 0 || capacity_ > 1000000000) {
      fail(line, column, key, "expected a positive integer capacity");
    }
  } else if (key == "DISTANCE" || key == "SERVICE_TIME" || key == "VEHICLES") {
    fail(line, 1, key,
         "not supported: only capacity-constrained routing with an unlimited "
         "fleet (no route length, service time or fleet size)");
  } else {
    fail(line, 1, key,
         "unknown key; expected NAME, COMMENT, TYPE, DIMENSION, "
         "EDGE_WEIGHT_TYPE, CAPACITY or a section");
  }
}

int VrpParser::node_id(const Token& token, int line, const std::string& key) const {
  const long long id = integer(token, line, key, "expected a node id");
  if (id < 1 || id > dimension_) {
    fail(line, token.column, key,
         "node id " + std::to_string(id) + " out of range 1.." + std::to_string(dimension_));
  }
  return static_cast<int>(id);
}

void VrpParser::read_coordinates(std::size_t index, const std::vector<Token>& tokens) {
  const int line = static_cast<int>(index) + 1;
  const std::string key = "NODE_COORD_SECTION";
  if (tokens.size() != 3) fail(line, 1, key, "expected 'id x y'");
  const int id = node_id(tokens[0], line, key);
  if (!std::isnan(coordinates_[id - 1].x)) {
    fail(line, tokens[0].column, key, "node " + std::to_string(id) + " appears twice");
  }
  for (int k = 1; k <= 2; ++k) {
    const std::optional<double> value = to_number(tokens[k].text);
    if (!value || std::abs(*value) > kMaxCoordinate) {
      fail(line, tokens[k].column, key,
           std::string(value ? "expected a coordinate within +-1e7 m" : "expected a number") +
               ", found '" + std::string(tokens[k].text) + "'");
    }
    (k == 1 ? coordinates_[id - 1].x : coordinates_[id - 1].y) = *value;
  }
}

void VrpParser::read_demand(std::size_t index, const std::vector<Token>& tokens) {
  const int line = static_cast<int>(index) + 1;
  const std::string key = "DEMAND_SECTION";
  if (tokens.size() != 2) fail(line, 1, key, "expected 'id demand'");
  const int id = node_id(tokens[0], line, key);
  if (demand_[id - 1] >= 0) {
    fail(line, tokens[0].column, key, "node " + std::to_string(id) + " appears twice");
  }
  const long long demand = integer(tokens[1], line, key, "expected an integer demand");
  if (demand < 0 || demand > 1000000000) {
    fail(line, tokens[1].column, key, "expected a demand >= 0");
  }
  if (capacity_ > 0 && demand > capacity_) {
    fail(line, tokens[1].column, key,
         "demand " + std::to_string(demand) + " exceeds the capacity " + std::to_string(capacity_));
  }
  if (id == 1 && demand != 0) fail(line, tokens[1].column, key, "the depot's demand must be 0");
  demand_[id - 1] = static_cast<int>(demand);
  demand_line_[id - 1] = line;
}

// Reads DIMENSION entries of a coordinate or demand section from lines_[next] on.
std::size_t VrpParser::parse_section(const std::string& section, std::size_t next) {
  const int section_line = static_cast<int>(next);
  if (dimension_ < 0) fail(section_line, 1, section, "DIMENSION must come before the section");
  const bool coordinates = section == "NODE_COORD_SECTION";
  bool& seen = coordinates ? coordinates_seen_ : demand_seen_;
  if (seen) fail(section_line, 1, section, "section appears twice");
  seen = true;
  if (coordinates) {
    coordinates_.assign(dimension_, Vec2{std::nan(""), std::nan("")});
  } else {
    demand_.assign(dimension_, -1);
    demand_line_.assign(dimension_, 0);
  }
  long long read = 0;
  for (; read < dimension_; ++next) {
    if (next >= lines_.size()) {
      fail(static_cast<int>(lines_.size()), 0, section,
           "expected " + std::to_string(dimension_) + " entries (DIMENSION), found " +
               std::to_string(read) + " before the end of the file");
    }
    const std::vector<Token> tokens = tokenize(lines_[next]);
    if (tokens.empty()) continue;
    if (!to_number(tokens[0].text)) {
      fail(static_cast<int>(next) + 1, tokens[0].column, section,
           "expected " + std::to_string(dimension_) + " entries (DIMENSION), found " +
               std::to_string(read));
    }
    coordinates ? read_coordinates(next, tokens) : read_demand(next, tokens);
    ++read;
  }
  return next;
}

std::size_t VrpParser::read_depots(std::size_t next) {
  const std::string key = "DEPOT_SECTION";
  if (depot_seen_) fail(static_cast<int>(next), 1, key, "section appears twice");
  depot_seen_ = true;
  int depots = 0;
  for (;; ++next) {
    if (next >= lines_.size()) {
      fail(static_cast<int>(lines_.size()), 0, key, "expected the depot list to end with -1");
    }
    const int line = static_cast<int>(next) + 1;
    for (const Token& token : tokenize(lines_[next])) {
      const long long id = integer(token, line, key, "expected a depot id or -1");
      if (id == -1) return next + 1;
      if (id != 1 || depots > 0) {
        fail(line, token.column, key,
             "only one depot, node 1, is supported; found " + std::to_string(id));
      }
      ++depots;
    }
  }
}

CvrplibInstance VrpParser::parse() {
  std::size_t next = 0;
  while (next < lines_.size()) {
    const std::string_view text = lines_[next];
    const int line = static_cast<int>(next) + 1;
    const std::vector<Token> tokens = tokenize(text);
    ++next;
    if (tokens.empty()) continue;
    std::string first(tokens[0].text);
    if (!first.empty() && first.back() == ':') first.pop_back();
    if (first == "EOF") break;
    if (first == "NODE_COORD_SECTION" || first == "DEMAND_SECTION") {
      next = parse_section(first, next);
    } else if (first == "DEPOT_SECTION") {
      next = read_depots(next);
    } else if (const std::size_t colon = text.find(':'); colon != std::string_view::npos) {
      parse_header(line, text, colon);
    } else {
      fail(line, tokens[0].column, first, "expected 'KEY : value', a section name or EOF");
    }
  }
  return finish();
}

CvrplibInstance VrpParser::finish() const {
  const int end = static_cast<int>(lines_.size());
  const auto require = [&](bool ok, const std::string& key) {
    if (!ok) fail(end, 0, key, "missing");
  };
  require(type_seen_, "TYPE");
  require(dimension_ >= 0, "DIMENSION");
  require(weight_type_seen_, "EDGE_WEIGHT_TYPE");
  require(capacity_ > 0, "CAPACITY");
  require(coordinates_seen_, "NODE_COORD_SECTION");
  require(demand_seen_, "DEMAND_SECTION");
  require(depot_seen_, "DEPOT_SECTION");
  // A demand section read before CAPACITY could not be checked while it was read.
  for (long long i = 0; i < dimension_; ++i) {
    if (demand_[i] > capacity_) {
      fail(demand_line_[i], 0, "DEMAND_SECTION",
           "demand " + std::to_string(demand_[i]) + " exceeds the capacity " +
               std::to_string(capacity_));
    }
  }
  CvrplibInstance instance;
  instance.name = name_;
  cvrp::CvrpProblem& problem = instance.problem;
  problem.num_customers = static_cast<int>(dimension_) - 1;
  problem.capacity = static_cast<int>(capacity_);
  problem.demand = demand_;
  problem.coordinates = coordinates_;
  problem.distance_fn = [points = coordinates_](int i, int j) {
    return cvrplib_euc_2d(points[i], points[j]);
  };
  return instance;
}

// Reads "Route #k: ids..." and "Cost N" lines.
CvrplibSolution parse_solution(const std::string& text, const std::string& file) {
  CvrplibSolution solution;
  bool cost_seen = false;
  const std::vector<std::string_view> lines = split_lines(text);
  for (std::size_t index = 0; index < lines.size(); ++index) {
    const int line = static_cast<int>(index) + 1;
    const std::vector<Token> tokens = tokenize(lines[index]);
    if (tokens.empty()) continue;
    const auto fail = [&](int column, const std::string& key, const std::string& what) {
      throw InputError(InputLocation{file, line, column, key}, what);
    };
    if (tokens[0].text == "Cost") {
      const std::optional<double> cost =
          tokens.size() == 2 ? to_number(tokens[1].text) : std::nullopt;
      if (!cost) fail(tokens[0].column, "Cost", "expected 'Cost <number>'");
      solution.cost = *cost;
      cost_seen = true;
      continue;
    }
    if (tokens[0].text != "Route" || tokens.size() < 2 || tokens[1].text.size() < 3 ||
        tokens[1].text.front() != '#' || tokens[1].text.back() != ':' ||
        !to_integer(tokens[1].text.substr(1, tokens[1].text.size() - 2))) {
      fail(tokens[0].column, "Route", "expected 'Route #k: customers...' or 'Cost N'");
    }
    if (tokens.size() == 2) fail(tokens[1].column, "Route", "expected at least one customer");
    std::vector<int>& route = solution.routes.emplace_back();
    for (std::size_t k = 2; k < tokens.size(); ++k) {
      const std::optional<long long> id = to_integer(tokens[k].text);
      if (!id || *id < 1 || *id > 1000000) {
        fail(tokens[k].column, "Route",
             "expected a customer id >= 1, found '" + std::string(tokens[k].text) + "'");
      }
      route.push_back(static_cast<int>(*id));
    }
  }
  if (!cost_seen) {
    throw InputError(InputLocation{file, static_cast<int>(lines.size()), 0, "Cost"}, "missing");
  }
  return solution;
}

}  // namespace

double cvrplib_euc_2d(Vec2 a, Vec2 b) {
  // CVRPLIB's nint(sqrt(dx^2 + dy^2)), written as it defines it (not hypot) to match bit for bit.
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
}

CvrplibInstance parse_cvrplib_instance(const std::string& text, const std::string& file) {
  return VrpParser(text, file).parse();
}

CvrplibInstance read_cvrplib_instance(const std::string& path) {
  return parse_cvrplib_instance(read_text_file(path, kCvrplibFileLimit), path);
}

CvrplibSolution parse_cvrplib_solution(const std::string& text, const std::string& file) {
  return parse_solution(text, file);
}

CvrplibSolution read_cvrplib_solution(const std::string& path) {
  return parse_cvrplib_solution(read_text_file(path, kCvrplibFileLimit), path);
}

}  // namespace relayfleet::io
