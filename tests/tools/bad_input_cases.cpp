#include "tests/tools/bad_input_cases.hpp"

#include <cstdint>

namespace relayfleet::testing {
namespace {

// A valid version-2 scenario with `extra` spliced in before its closing brace and `goals` as
// the goal list text.
std::string scenario(const std::string& goals = "[[10, 10], [80, 20]]",
                     const std::string& extra = "",
                     const std::string& robots = "[[1, 1], [99, 99]]") {
  return "{\n"
         "  \"format\": \"relayfleet-scenario\", \"version\": 2,\n"
         "  \"workspace\": [[0, 0], [100, 0], [100, 100], [0, 100]],\n"
         "  \"depot\": [50, 50],\n"
         "  \"capacity\": 3, \"speed\": 1.5, \"service_time\": 2,\n"
         "  \"robots\": " +
         robots +
         ",\n"
         "  \"goals\": " +
         goals + extra +
         "\n"
         "}\n";
}

// A scenario with its line `line` (1-based, as scenario() lays it out) replaced.
std::string scenario_line(int line, const std::string& text) {
  std::string s = scenario();
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = s.find('\n', begin) + 1;
  const std::size_t end = s.find('\n', begin);
  return s.substr(0, begin) + text + s.substr(end);
}

std::string many_points(long long n, double step) {
  std::string s = "[";
  for (long long i = 0; i < n; ++i) {
    if (i > 0) s += ",";
    const long long row = i / 1000;
    const long long col = i % 1000;
    s += "[" + std::to_string(1 + static_cast<double>(col) * step) + "," +
         std::to_string(1 + static_cast<double>(row) * step) + "]";
  }
  return s + "]";
}

// A valid world with `tail` appended (or its goals section replaced when `goals` is given).
std::string world(const std::string& tail = "", const std::string& goals = "goals:\n  count: 5\n") {
  return "name: w\n"
         "workspace:\n"
         "  rectangle: {width: 100, height: 100}\n"
         "depot:\n"
         "  position: [50, 50]\n"
         "robots:\n"
         "  count: 2\n" +
         goals +
         "capacity: 3\n"
         "speed: 1.5\n"
         "service_time: 2\n" +
         tail;
}

std::string deep_block(int levels) {
  std::string s;
  for (int i = 0; i < levels; ++i) s += std::string(static_cast<std::size_t>(i), ' ') + "a:\n";
  return s;
}

std::string billion_laughs() {
  std::string s = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) s += ", " + prev;
    s += "]\n";
  }
  return s;
}

std::string plan(const std::string& actions, const std::string& relays = "[]") {
  return "{\"format\": \"relayfleet-plan\", \"version\": 1, \"method\": \"hungarian\",\n"
         "\"predicted\": {\"fleet_distance\": 0, \"makespan\": 0, \"packages_per_km\": 0, "
         "\"handoffs\": 0, \"robot_distance\": [0, 0]},\n"
         "\"relays\": " +
         relays +
         ",\n"
         "\"timelines\": [{\"robot\": 0, \"actions\": " +
         actions + "}, {\"robot\": 1, \"actions\": []}]}\n";
}

// The plan of plan("[]") recording (as version 2) that it was made for the scenario of `hash`.
std::string plan_of_scenario(std::uint64_t hash) {
  const std::string head = "\"version\": 1, ";
  std::string p = plan("[]");
  return p.replace(p.find(head), head.size(),
                   "\"version\": 2, \"scenario_hash\": " + std::to_string(hash) + ", ");
}

// The keys of a summary of two robots and two packages, nothing delivered, on one line.
std::string summary_body() {
  return "\"method\": \"hungarian\", \"fleet_distance\": 0, \"makespan\": 0, \"delivered\": 0, "
         "\"packages\": 2, \"robot_distance\": [0, 0], \"violations\": 0, \"sim_seconds\": 0, "
         "\"steps\": 0";
}

std::string replaced_once(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

std::string vrp(const std::string& dimension, const std::string& coordinate) {
  return "NAME : t\nTYPE : CVRP\nDIMENSION : " + dimension +
         "\nEDGE_WEIGHT_TYPE : EUC_2D\nCAPACITY : 10\nNODE_COORD_SECTION\n1 0 0\n2 " + coordinate +
         "\nDEMAND_SECTION\n1 0\n2 1\nDEPOT_SECTION\n1\n-1\nEOF\n";
}

const char* kSparseGiB = "@sparse:1073741824";

}  // namespace

std::vector<BadInputCase> bad_input_cases() {
  const std::string plan_cmd = "plan {in}/s.json -m hungarian -o {out}/plan.json";
  const std::string world_cmd = "plan {in}/w.yaml --seed 1 -m hungarian -o {out}/plan.json";
  const std::string log_header =
      "{\"format\": \"relayfleet-simlog\", \"version\": 1, \"method\": \"hungarian\", \"robots\": "
      "2, "
      "\"packages\": 2, \"scenario_hash\": 0, \"plan_hash\": 0, \"config\": {\"dt\": 0.05, "
      "\"robot_radius\": 0.3, \"arrival_tolerance\": 0.01, \"service_tolerance\": 0.1, "
      "\"max_acceleration\": 0.0, \"collisions\": false, \"service_radius\": 1.5, "
      "\"trajectory_rate\": 2.0, \"time_limit_factor\": 10.0}}\n";
  std::vector<BadInputCase> c;
  // Scenario JSON: syntax, types, keys and values.
  c.push_back({"scenario-truncated",
               "scenario",
               {{"s.json", scenario().substr(0, 120)}},
               plan_cmd,
               "{in}/s.json",
               4,
               13,
               "depot[0]",
               "expected a value, got end of file"});
  c.push_back(
      {"scenario-wrong-type",
       "scenario",
       {{"s.json",
         scenario_line(5, "  \"capacity\": \"three\", \"speed\": 1.5, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       15,
       "capacity",
       "expected an integer in [1, 1000000000], got \"three\""});
  c.push_back(
      {"scenario-unknown-key",
       "scenario",
       {{"s.json", scenario_line(5, "  \"capacity\": 3, \"speeed\": 1.5, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       18,
       "speeed",
       "did you mean 'speed'?"});
  c.push_back(
      {"scenario-duplicate-key",
       "scenario",
       {{"s.json",
         scenario_line(
             5, "  \"capacity\": 3, \"capacity\": 4, \"speed\": 1.5, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       18,
       "capacity",
       "duplicate key 'capacity' (first at line 5, column 3)"});
  c.push_back({"scenario-missing-key",
               "scenario",
               {{"s.json", scenario_line(5, "  \"capacity\": 3, \"service_time\": 2,")}},
               plan_cmd,
               "{in}/s.json",
               1,
               1,
               "speed",
               "missing required key 'speed'"});
  c.push_back(
      {"scenario-out-of-range",
       "scenario",
       {{"s.json", scenario_line(5, "  \"capacity\": 0, \"speed\": 1.5, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       15,
       "capacity",
       "expected an integer in [1, 1000000000], got 0"});
  c.push_back({"scenario-outside",
               "scenario",
               {{"s.json", scenario("[[10, 10], [180, 20]]")}},
               plan_cmd,
               "{in}/s.json",
               7,
               23,
               "goals[1]",
               "lies outside the workspace"});
  c.push_back(
      {"scenario-number-overflow",
       "scenario",
       {{"s.json", scenario_line(5, "  \"capacity\": 3, \"speed\": 1e400, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       27,
       "speed",
       "too large for a double"});
  c.push_back(
      {"scenario-nan",
       "scenario",
       {{"s.json", scenario_line(5, "  \"capacity\": 3, \"speed\": NaN, \"service_time\": 2,")}},
       plan_cmd,
       "{in}/s.json",
       5,
       27,
       "speed",
       "JSON has no NaN or Infinity"});
  c.push_back(
      {"scenario-zones-infeasible",
       "scenario",
       {{"s.json",
         scenario("[[90, 90]]",
                  ",\n  \"zones\": [{\"polygon\": [[0, 0], [50, 0], [50, 100], [0, 100]]},\n"
                  "            {\"polygon\": [[50, 0], [100, 0], [100, 100], [50, 100]]}]",
                  "[[10, 10]]")}},
       plan_cmd,
       "{in}/s.json",
       9,
       13,
       "zones[1]",
       "no method can deliver them"});
  // Rules found on the whole scenario (find_scenario_problems), located by their key.
  c.push_back({"scenario-goal-in-no-zone",
               "scenario",
               {{"s.json",
                 scenario("[[10, 10], [80, 20]]",
                          ",\n  \"zones\": [{\"polygon\": [[0, 0], [50, 0], [50, 100], [0, 100]]}]",
                          "[[1, 1], [2, 2]]")}},
               plan_cmd,
               "{in}/s.json",
               7,
               23,
               "goals[1]",
               "point (80, 20) lies in no zone; zones must cover every goal"});
  c.push_back(
      {"scenario-zone-overlap",
       "scenario",
       {{"s.json",
         scenario("[[10, 10], [80, 20]]",
                  ",\n  \"zones\": [{\"polygon\": [[0, 0], [60, 0], [60, 100], [0, 100]]},\n"
                  "            {\"polygon\": [[50, 0], [100, 0], [100, 100], [50, 100]]}]")}},
       plan_cmd,
       "{in}/s.json",
       9,
       25,
       "zones[1].polygon",
       "overlaps zones[0] (1000 m^2 in common); zones may share edges, not area"});
  // Scenario JSON: resource limits.
  c.push_back({"scenario-file-size",
               "scenario",
               {{"s.json", kSparseGiB}},
               plan_cmd,
               "{in}/s.json",
               0,
               0,
               "",
               "file is 1073741824 bytes (1024 MiB); a scenario is limited to 67108864 bytes",
               true});
  c.push_back({"scenario-deep-nesting",
               "scenario",
               {{"s.json", std::string(10000, '[')}},
               plan_cmd,
               "{in}/s.json",
               1,
               65,
               "",
               "nesting deeper than 64 levels",
               true});
  c.push_back(
      {"scenario-long-string",
       "scenario",
       {{"s.json",
         scenario_line(2, "  \"format\": \"relayfleet-scenario\", \"version\": 2, \"world\": \"" +
                              std::string(2 << 20, 'x') + "\",")}},
       plan_cmd,
       "{in}/s.json",
       2,
       59,
       "world",
       "string longer than 1048576 bytes",
       true});
  c.push_back({"scenario-too-many-goals",
               "scenario",
               {{"s.json", scenario(many_points(200001, 1e-4))}},
               plan_cmd,
               "{in}/s.json",
               7,
               12,
               "goals",
               "200001 goals, more than the limit of 200000",
               true});
  c.push_back({"scenario-too-many-robots",
               "scenario",
               {{"s.json", scenario("[]", "", many_points(10001, 0.05))}},
               plan_cmd,
               "{in}/s.json",
               6,
               13,
               "robots",
               "10001 robots, more than the limit of 10000",
               true});
  c.push_back({"scenario-coordinate",
               "scenario",
               {{"s.json", scenario("[[1e12, 10]]")}},
               plan_cmd,
               "{in}/s.json",
               7,
               14,
               "goals[0][0]",
               "expected a coordinate within +-1e7 m (the limit), got 1e12",
               true});
  c.push_back({"scenario-extent",
               "scenario",
               {{"s.json",
                 scenario_line(
                     3, "  \"workspace\": [[-9e6, -9e6], [9e6, -9e6], [9e6, 9e6], [-9e6, 9e6]],")}},
               plan_cmd,
               "{in}/s.json",
               3,
               16,
               "workspace",
               "workspace is 1.8e+07 m across, more than the limit of 1e+07 m",
               true});
  c.push_back({"scenario-service-time",
               "scenario",
               {{"s.json",
                 scenario_line(5, "  \"capacity\": 3, \"speed\": 1.5, \"service_time\": 1e308,")}},
               plan_cmd,
               "{in}/s.json",
               5,
               48,
               "service_time",
               "expected a service time <= 1e+09 s (the limit), got 1e+308",
               true});
  // World YAML.
  c.push_back({"world-truncated",
               "world",
               {{"w.yaml", "name: w\nworkspace:\n  rectangle: {width: 100, height: 1"}},
               world_cmd,
               "{in}/w.yaml",
               3,
               1,
               "workspace.rectangle",
               "invalid YAML: end of map flow not found"});
  c.push_back({"world-wrong-type",
               "world",
               {{"w.yaml", world("range: far\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               8,
               "range",
               "expected a number > 0 and <= 1e+09 (m), got \"far\""});
  c.push_back({"world-unknown-key",
               "world",
               {{"w.yaml", world("cpacity: 3\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               1,
               "cpacity",
               "did you mean 'capacity'?"});
  c.push_back({"world-duplicate-key",
               "world",
               {{"w.yaml", world("speed: 2\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               1,
               "speed",
               "duplicate key 'speed' (first at line 11, column 1)"});
  c.push_back({"world-missing-key",
               "world",
               {{"w.yaml", world("", "")}},
               world_cmd,
               "{in}/w.yaml",
               1,
               1,
               "goals",
               "missing required key 'goals'"});
  c.push_back({"world-nan",
               "world",
               {{"w.yaml", world("deadline: .nan\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               11,
               "deadline",
               "got .nan (not finite)"});
  c.push_back({"world-inf",
               "world",
               {{"w.yaml", world("", "goals:\n  count: .inf\n")}},
               world_cmd,
               "{in}/w.yaml",
               9,
               10,
               "goals.count",
               "expected an integer >= 0, got .inf"});
  c.push_back({"world-integer-overflow",
               "world",
               {{"w.yaml", world("", "goals:\n  count: 1e30\n")}},
               world_cmd,
               "{in}/w.yaml",
               9,
               10,
               "goals.count",
               "expected an integer >= 0, got 1e30"});
  c.push_back({"world-file-size",
               "world",
               {{"w.yaml", kSparseGiB}},
               world_cmd,
               "{in}/w.yaml",
               0,
               0,
               "",
               "a world file is limited to 16777216 bytes",
               true});
  c.push_back({"world-deep-block",
               "world",
               {{"w.yaml", deep_block(1000)}},
               world_cmd,
               "{in}/w.yaml",
               65,
               65,
               "",
               "nesting deeper than 64 levels",
               true});
  c.push_back({"world-deep-flow",
               "world",
               {{"w.yaml", "name: " + std::string(10000, '[')}},
               world_cmd,
               "{in}/w.yaml",
               1,
               70,
               "",
               "nesting deeper than 64 levels",
               true});
  std::string dashes;
  for (int i = 0; i < 10000; ++i) dashes += "- ";
  c.push_back({"world-deep-compact",
               "world",
               {{"w.yaml", dashes + "x\n"}},
               world_cmd,
               "{in}/w.yaml",
               1,
               127,
               "",
               "nesting deeper than 64 levels",
               true});
  c.push_back({"world-alias-bomb",
               "world",
               {{"w.yaml", billion_laughs()}},
               world_cmd,
               "{in}/w.yaml",
               5,
               45,
               "a4[7]",
               "aliases copy more than 100000 nodes",
               true});
  c.push_back({"world-too-many-goals",
               "world",
               {{"w.yaml", world("", "goals:\n  count: 1000000\n")}},
               world_cmd,
               "{in}/w.yaml",
               9,
               10,
               "goals.count",
               "1000000 goals, more than the limit of 200000",
               true});
  c.push_back({"world-extent",
               "world",
               {{"w.yaml", "name: w\nworkspace:\n  rectangle: {width: 1e12, height: 100}\n"}},
               world_cmd,
               "{in}/w.yaml",
               3,
               14,
               "workspace.rectangle",
               "more than the limit of 1e+07 m",
               true});
  // Rules of the sampled scenario, located at the world key that caused them.
  c.push_back({"world-outside",
               "world",
               {{"w.yaml",
                 world("", "goals:\n  placement: explicit\n  positions: [[10, 10], [150, 20]]\n")}},
               world_cmd,
               "{in}/w.yaml",
               10,
               25,
               "goals.positions[1]",
               "point (150, 20) lies outside the workspace"});
  c.push_back(
      {"world-goal-in-no-zone",
       "world",
       {{"w.yaml", world("zones: [{polygon: [[0, 0], [100, 0], [100, 50], [0, 50]]}]\n",
                         "goals:\n  placement: explicit\n  positions: [[10, 10], [80, 90]]\n")}},
       world_cmd,
       "{in}/w.yaml",
       10,
       25,
       "goals.positions[1]",
       "point (80, 90) lies in no zone; zones must cover every goal"});
  c.push_back({"world-zone-overlap",
               "world",
               {{"w.yaml", world("zones:\n  - polygon: [[0, 0], [60, 0], [60, 100], [0, 100]]\n"
                                 "  - polygon: [[50, 0], [100, 0], [100, 100], [50, 100]]\n")}},
               world_cmd,
               "{in}/w.yaml",
               15,
               14,
               "zones[1].polygon",
               "overlaps zones[0] (1000 m^2 in common)"});
  // Walls and shelves (docs/worlds.md, "Obstacles and grid maps").
  c.push_back(
      {"world-goal-in-obstacle",
       "world",
       {{"w.yaml", world("obstacles: [[[25, 25], [35, 25], [35, 35], [25, 35]]]\n",
                         "goals:\n  placement: explicit\n  positions: [[10, 10], [30, 30]]\n")}},
       world_cmd,
       "{in}/w.yaml",
       10,
       25,
       "goals.positions[1]",
       "point (30, 30) lies inside obstacle 0 (grown by the robot radius 0.3 m)"});
  c.push_back({"world-obstacle-not-simple",
               "world",
               {{"w.yaml", world("obstacles: [[[25, 25], [35, 35], [35, 25], [25, 35]]]\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               13,
               "obstacles[0]",
               "expected a simple polygon, but"});
  c.push_back({"world-map-unreadable",
               "world",
               {{"w.yaml", world("map: {file: missing.map, cell: 1}\n")}},
               world_cmd,
               "{in}/w.yaml",
               13,
               13,
               "map.file",
               "cannot read the map 'missing.map'"});
  c.push_back({"world-map-bad-cell",
               "grid map",
               {{"w.yaml", world("map: {file: m.map, cell: 1}\n")},
                {"m.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"}},
               world_cmd,
               "{in}/m.map",
               6,
               2,
               "map row 1",
               "found 'x'"});
  // Plan JSON.
  c.push_back(
      {"plan-unknown-action",
       "plan",
       {{"s.json", scenario()},
        {"p.json", plan("[{\"kind\": \"fly\", \"to\": [1, 1], \"t_start\": 0, \"t_end\": 1}]")}},
       "sim {in}/s.json {in}/p.json -o {out}/log.jsonl",
       "{in}/p.json",
       4,
       49,
       "timelines[0].actions[0].kind",
       "expected travel, pickup, deposit, deliver or wait"});
  c.push_back({"plan-too-many-relays",
               "plan",
               {{"s.json", scenario()}, {"p.json", plan("[]", many_points(200001, 1e-3))}},
               "sim {in}/s.json {in}/p.json -o {out}/log.jsonl",
               "{in}/p.json",
               3,
               11,
               "relays",
               "200001 relays, more than the limit of 200000",
               true});
  // Simulation log and summary.
  c.push_back({"log-truncated",
               "log",
               {{"s.json", scenario()}, {"p.json", plan("[]")}, {"l.jsonl", log_header}},
               "render {in}/s.json {in}/p.json {in}/l.jsonl -o {out}/replay.mp4",
               "{in}/l.jsonl",
               1,
               0,
               "type",
               "the log ends without its summary line"});
  c.push_back(
      {"log-nan",
       "log",
       {{"s.json", scenario()},
        {"p.json", plan("[]")},
        {"l.jsonl", log_header + "{\"type\": \"pose\", \"t\": NaN, \"pos\": [], \"load\": []}\n"}},
       "render {in}/s.json {in}/p.json {in}/l.jsonl -o {out}/replay.mp4",
       "{in}/l.jsonl",
       2,
       23,
       "t",
       "JSON has no NaN or Infinity"});
  c.push_back({"log-long-line",
               "log",
               {{"s.json", scenario()},
                {"p.json", plan("[]")},
                {"l.jsonl", log_header + "{\"type\": \"" + std::string(65 << 20, 'x') + "\"}\n"}},
               "render {in}/s.json {in}/p.json {in}/l.jsonl -o {out}/replay.mp4",
               "{in}/l.jsonl",
               2,
               0,
               "",
               "line longer than 67108864 bytes",
               true});
  c.push_back({"summary-wrong-type",
               "summary",
               {{"s.json", scenario()},
                {"p.json", plan("[]")},
                {"sum.json",
                 "{\"format\": \"relayfleet-summary\", \"version\": 1, \"method\": \"hungarian\",\n"
                 "\"fleet_distance\": \"far\"}\n"}},
               "check {in}/p.json {in}/sum.json",
               "{in}/sum.json",
               2,
               19,
               "fleet_distance",
               "expected a number"});
  c.push_back({"summary-file-size",
               "summary",
               {{"s.json", scenario()}, {"p.json", plan("[]")}, {"sum.json", kSparseGiB}},
               "check {in}/p.json {in}/sum.json",
               "{in}/sum.json",
               0,
               0,
               "",
               "a summary is limited to 16777216 bytes",
               true});
  // Inputs that do not belong together (docs/formats.md, "Provenance"): each names both files.
  const std::string other_plan = plan_of_scenario(1);
  c.push_back({"plan-other-scenario",
               "plan",
               {{"s.json", scenario()}, {"p.json", other_plan}},
               "validate {in}/s.json {in}/p.json",
               "{in}/p.json",
               0,
               0,
               "scenario_hash",
               "{in}/p.json was planned for scenario 0000000000000001 but {in}/s.json is "});
  c.push_back({"sim-plan-other-scenario",
               "plan",
               {{"s.json", scenario()}, {"p.json", other_plan}},
               "sim {in}/s.json {in}/p.json -o {out}/log.jsonl --summary {out}/sum.json",
               "{in}/p.json",
               0,
               0,
               "scenario_hash",
               "{in}/p.json was planned for scenario 0000000000000001 but {in}/s.json is "});
  c.push_back(
      {"summary-other-plan",
       "summary",
       {{"p.json", plan("[]")},
        {"sum.json", "{\"format\": \"relayfleet-summary\", \"version\": 2, \"plan_hash\": 1,\n" +
                         summary_body() + "}\n"}},
       "check {in}/p.json {in}/sum.json",
       "{in}/sum.json",
       0,
       0,
       "plan_hash",
       "{in}/sum.json is a run of plan 0000000000000001 but {in}/p.json is "});
  c.push_back({"log-other-plan",
               "log",
               {{"s.json", scenario()},
                {"p.json", plan("[]")},
                {"l.jsonl", replaced_once(log_header, "\"plan_hash\": 0", "\"plan_hash\": 1") +
                                "{\"type\": \"summary\", " + summary_body() + "}\n"}},
               "render {in}/s.json {in}/p.json {in}/l.jsonl -o {out}/replay.mp4",
               "{in}/l.jsonl",
               0,
               0,
               "plan_hash",
               "{in}/l.jsonl is a log of plan 0000000000000001 but {in}/p.json is "});
  // Run and batch configuration.
  c.push_back({"run-unknown-method",
               "run config",
               {{"w.yaml", world()}, {"r.yaml", "world: w.yaml\nmethods: [hungarain]\n"}},
               "run {in}/r.yaml -o {out}/run",
               "{in}/r.yaml",
               2,
               11,
               "methods[0]",
               "did you mean 'hungarian'?"});
  c.push_back({"batch-trials-overflow",
               "batch config",
               {{"w.yaml", world()},
                {"b.yaml", "name: b\nworlds: [w.yaml]\nmethods: [hungarian]\ntrials: 1e30\n"}},
               "batch {in}/b.yaml -o {out}/batch",
               "{in}/b.yaml",
               4,
               9,
               "trials",
               "expected an integer in [1, 1000000]"});
  c.push_back({"batch-alias-bomb",
               "batch config",
               {{"b.yaml", billion_laughs()}},
               "batch {in}/b.yaml -o {out}/batch",
               "{in}/b.yaml",
               5,
               45,
               "a4[7]",
               "aliases copy more than 100000 nodes",
               true});
  // CVRPLIB.
  c.push_back({"vrp-dimension",
               "CVRPLIB",
               {{"x.vrp", vrp("1000000000", "1 1")}},
               "cvrplib {in}/x.vrp",
               "{in}/x.vrp",
               3,
               13,
               "DIMENSION",
               "expected 1 to 200001 nodes",
               true});
  c.push_back({"vrp-coordinate",
               "CVRPLIB",
               {{"x.vrp", vrp("2", "1e12 1")}},
               "cvrplib {in}/x.vrp",
               "{in}/x.vrp",
               8,
               3,
               "NODE_COORD_SECTION",
               "expected a coordinate within +-1e7 m",
               true});
  c.push_back({"vrp-file-size",
               "CVRPLIB",
               {{"x.vrp", kSparseGiB}},
               "cvrplib {in}/x.vrp",
               "{in}/x.vrp",
               0,
               0,
               "",
               "a CVRPLIB file is limited to 67108864 bytes",
               true});
  // Command-line numbers and method parameters.
  c.push_back({"set-inf",
               "--set",
               {{"s.json", scenario()}},
               "plan {in}/s.json -m vcst-geo --set lambda_svc=inf -o {out}/plan.json",
               "command line (--set)",
               0,
               0,
               "lambda_svc",
               "expected a number in [0, 1e+06], got \"inf\""});
  c.push_back({"cli-inf",
               "CLI number",
               {{"s.json", scenario()}, {"p.json", plan("[]")}},
               "sim {in}/s.json {in}/p.json -o {out}/log.jsonl --dt inf",
               "--dt",
               0,
               0,
               "",
               "expected a finite number, got inf"});
  c.push_back({"cli-nan-tolerance",
               "CLI number",
               {{"p.json", plan("[]")}, {"sum.json", "{}"}},
               "check {in}/p.json {in}/sum.json --tol-distance nan",
               "--tol-distance",
               0,
               0,
               "",
               "expected a finite number >= 0, got nan"});
  return c;
}

}  // namespace relayfleet::testing
