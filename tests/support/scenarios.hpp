#pragma once
// Scenarios for tests: hand-written ones inline, sampled ones from the shipped worlds.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// A rectangle [0, w] x [0, h], counter-clockwise.
std::vector<Vec2> rectangle(double w, double h);

/// A hand scenario in a rectangle; speed 1.5 m/s and service 2 s unless given.
Scenario hand_scenario(std::vector<Vec2> workspace, Vec2 depot, std::vector<Vec2> goals,
                       std::vector<Vec2> robots, int capacity, double speed = 1.5,
                       double service_time = 2.0);

/// The shipped world files without operating limits or keys of the general form (the paper's
/// seven), sorted by name.
std::vector<std::string> world_files();

/// The shipped world files with operating limits (zones, range or deadline) and no key of the
/// general form, sorted by name.
std::vector<std::string> limit_world_files();
/// The shipped world files with a key of the general form (fleet, origins, sizes, transfer
/// points, no depot), sorted by name; kept out of world_files() and limit_world_files().
std::vector<std::string> general_world_files();
/// The shipped world files with walls and shelves (obstacles, a map, a workspace that is not
/// convex), sorted by name; kept out of the three lists above.
std::vector<std::string> walled_world_files();
/// Every world of worlds/, of any kind, sorted by name.
std::vector<std::string> shipped_world_files();
/// The large worlds of worlds/scale/, kept out of world_files() and limit_world_files().
std::vector<std::string> scale_world_files();

/// `per_world` scenarios of every world of world_files(), seeds first_seed, first_seed + 1, ...
std::vector<Scenario> sampled_scenarios(int per_world, std::uint64_t first_seed = 1);

/// The hand-written cases of the acceptance list: one robot, robots on one spot, collinear
/// goals and robots, a triangular workspace, more robots than packages, capacity above N.
std::vector<std::pair<std::string, Scenario>> hand_cases();

/// The bytes of the file at `path`, or "" when it cannot be read (tests compare outputs).
std::string read_file(const std::string& path);

/// A CSV table without the columns whose header starts with one of `names` (wall-clock times
/// differ between any two runs). Splits at every comma: for tables whose cells hold none.
std::string drop_csv_columns(const std::string& csv, const std::vector<std::string>& names);

/// A path in a fresh temporary folder (removed at exit is not promised; names are unique).
std::string temp_path(const std::string& name);

}  // namespace relayfleet::testing
