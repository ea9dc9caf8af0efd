#include "tests/support/scenarios.hpp"

#include <fstream>
#include <sstream>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <cstdlib>
#include <unistd.h>

#include "planner/io/world_yaml.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::testing {

std::vector<Vec2> rectangle(double w, double h) { return {{0, 0}, {w, 0}, {w, h}, {0, h}}; }

Scenario hand_scenario(std::vector<Vec2> workspace, Vec2 depot, std::vector<Vec2> goals,
                       std::vector<Vec2> robots, int capacity, double speed, double service_time) {
  Scenario s;
  s.workspace = std::move(workspace);
  s.depot = depot;
  s.goals = std::move(goals);
  s.robots = std::move(robots);
  s.capacity = capacity;
  s.speed = speed;
  s.service_time = service_time;
  s.world = "hand";
  return s;
}

namespace {

bool has_limits(const world::World& w) {
  return w.zones.mode != world::ZoneMode::kNone || w.range.min < kUnlimited ||
         w.deadline < kUnlimited;
}

// A world with a key of the general form (docs/worlds.md §1, "Packages, fleets and transfer
// points"): its scenarios are version 3, which not every method plans yet.
bool is_general(const world::World& w) {
  return !w.fleet.empty() || w.origins.mode != world::OriginMode::kDepot || !w.has_depot ||
         w.sizes.max != 1 || !w.sizes.values.empty() || !w.transfer_points.empty();
}

enum class Kind { kPlain, kLimited, kGeneral, kWalled };

// Worlds with walls and shelves (docs/worlds.md, "Obstacles and grid maps") are a kind of their
// own, whatever other keys they use: their scenarios are version 4.
Kind kind_of(const world::World& w) {
  if (world::has_obstacles(w)) return Kind::kWalled;
  return is_general(w) ? Kind::kGeneral : has_limits(w) ? Kind::kLimited : Kind::kPlain;
}

// The world files of a folder, sorted by name.
std::vector<std::string> yaml_files(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The shipped worlds of worlds/ of one kind, sorted by name.
std::vector<std::string> shipped_worlds(Kind kind) {
  std::vector<std::string> files;
  for (const auto& f : yaml_files(RELAYFLEET_SOURCE_DIR "/worlds")) {
    if (kind_of(io::load_world_file(f)) == kind) files.push_back(f);
  }
  return files;
}

}  // namespace

std::vector<std::string> world_files() { return shipped_worlds(Kind::kPlain); }

std::vector<std::string> limit_world_files() { return shipped_worlds(Kind::kLimited); }

std::vector<std::string> general_world_files() { return shipped_worlds(Kind::kGeneral); }

std::vector<std::string> walled_world_files() { return shipped_worlds(Kind::kWalled); }

std::vector<std::string> shipped_world_files() { return yaml_files(RELAYFLEET_SOURCE_DIR "/worlds"); }

std::vector<std::string> scale_world_files() { return yaml_files(RELAYFLEET_SOURCE_DIR "/worlds/scale"); }

std::vector<Scenario> sampled_scenarios(int per_world, std::uint64_t first_seed) {
  std::vector<Scenario> out;
  for (const auto& file : world_files()) {
    const world::World w = io::load_world_file(file);
    for (int i = 0; i < per_world; ++i) out.push_back(world::sample_scenario(w, first_seed + i));
  }
  return out;
}

std::vector<std::pair<std::string, Scenario>> hand_cases() {
  const auto box = rectangle(100, 60);
  std::vector<std::pair<std::string, Scenario>> c;
  c.emplace_back("one robot",
                 hand_scenario(box, {50, 30}, {{10, 10}, {90, 50}, {20, 55}, {80, 5}}, {{0, 0}}, 2));
  c.emplace_back("robots on one spot",
                 hand_scenario(box, {5, 5}, {{10, 10}, {90, 50}, {20, 55}, {80, 5}, {50, 30}},
                               {{40, 40}, {40, 40}, {40, 40}}, 2));
  c.emplace_back("collinear goals and robots",
                 hand_scenario(box, {0, 30}, {{10, 30}, {30, 30}, {50, 30}, {70, 30}, {90, 30}},
                               {{20, 30}, {60, 30}, {100, 30}}, 2));
  c.emplace_back("triangular workspace",
                 hand_scenario({{0, 0}, {120, 0}, {60, 100}}, {60, 10},
                               {{20, 5}, {100, 5}, {60, 90}, {60, 40}, {40, 30}}, {{10, 2}, {110, 2}}, 3));
  c.emplace_back("more robots than packages",
                 hand_scenario(box, {50, 30}, {{10, 10}, {90, 50}},
                               {{0, 0}, {100, 0}, {100, 60}, {0, 60}, {50, 0}}, 1));
  c.emplace_back("capacity above N",
                 hand_scenario(box, {50, 30}, {{10, 10}, {90, 50}, {20, 55}}, {{0, 0}, {100, 60}}, 10));
  return c;
}

std::string temp_path(const std::string& name) {
  // One fresh folder per test process, made by mkdtemp: a pid alone is reused within one run of
  // the suite (thousands of processes, pid_max 32768), and an old folder of the same name would
  // hand a test another test's files.
  static const std::filesystem::path root = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "relayfleet-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    // mkdtemp makes it 0700; tests that run a command as another user (setpriv) must reach
    // below it, as they did when every folder was made with the usual 0755.
    std::filesystem::permissions(pattern, std::filesystem::perms::owner_all |
                                              std::filesystem::perms::group_read |
                                              std::filesystem::perms::group_exec |
                                              std::filesystem::perms::others_read |
                                              std::filesystem::perms::others_exec);
    return std::filesystem::path(pattern);
  }();
  static std::atomic<int> counter{0};
  const auto dir = root / std::to_string(counter++);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string drop_csv_columns(const std::string& csv, const std::vector<std::string>& names) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (keep.empty()) {
      for (const auto& c : cells) {
        bool drop = false;
        for (const auto& n : names) drop = drop || c.rfind(n, 0) == 0;
        keep.push_back(!drop);
      }
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i < keep.size() && keep[i]) out += cells[i] + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace relayfleet::testing
