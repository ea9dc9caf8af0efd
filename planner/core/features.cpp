// Which features of the general form a scenario uses (docs/design.md §1).

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <utility>

#include "planner/core/point_text.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet {
namespace {

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// The first package whose origin is not the depot, or -1.
int first_origin_away(const Scenario& s) {
  for (int k = 0; k < static_cast<int>(s.origins.size()); ++k) {
    if (!s.has_depot || !(s.origins[k] == s.depot)) return k;
  }
  return -1;
}

}  // namespace

const char* to_string(Feature feature) {
  static constexpr std::array<std::pair<Feature, const char*>, 7> kNames = {{
      {Feature::kOrigins, "origins"},
      {Feature::kNoDepot, "no depot"},
      {Feature::kSizes, "sizes"},
      {Feature::kEnds, "ends"},
      {Feature::kRobotCapacity, "robot capacity"},
      {Feature::kRobotSpeed, "robot speed"},
      {Feature::kTransferPoints, "transfer points"},
  }};
  for (const auto& [f, name] : kNames) {
    if (f == feature) return name;
  }
  return "?";
}

std::vector<FeatureUse> find_features(const Scenario& s) {
  std::vector<FeatureUse> uses;
  if (const int k = first_origin_away(s); k >= 0) {
    uses.push_back({Feature::kOrigins,
                    "package " + std::to_string(k) + " starts at " + point_text(s.origins[k])});
  }
  if (!s.has_depot) {
    uses.push_back({Feature::kNoDepot, "the scenario has no depot"});
  }
  for (int k = 0; k < static_cast<int>(s.sizes.size()); ++k) {
    if (s.sizes[k] != 1) {
      uses.push_back({Feature::kSizes,
                      "package " + std::to_string(k) + " has size " + std::to_string(s.sizes[k])});
      break;
    }
  }
  for (int m = 0; m < static_cast<int>(s.ends.size()); ++m) {
    if (s.ends[m]) {
      uses.push_back({Feature::kEnds,
                      "robot " + std::to_string(m) + " must end at " + point_text(*s.ends[m])});
      break;
    }
  }
  for (int m = 0; m < static_cast<int>(s.capacities.size()); ++m) {
    if (s.capacities[m] != s.capacity) {
      uses.push_back({Feature::kRobotCapacity,
                      "robot " + std::to_string(m) + " carries " + std::to_string(s.capacities[m]) +
                          " where the fleet's capacity is " + std::to_string(s.capacity)});
      break;
    }
  }
  for (int m = 0; m < static_cast<int>(s.speeds.size()); ++m) {
    if (s.speeds[m] != s.speed) {
      uses.push_back({Feature::kRobotSpeed,
                      "robot " + std::to_string(m) + " drives at " + number_text(s.speeds[m]) +
                          " m/s where the fleet's speed is " + number_text(s.speed) + " m/s"});
      break;
    }
  }
  if (!s.transfer_points.empty()) {
    uses.push_back({Feature::kTransferPoints,
                    "handoffs are limited to " + std::to_string(s.transfer_points.size()) +
                        " transfer points, the first at " + point_text(s.transfer_points[0])});
  }
  return uses;
}

std::vector<RobotKind> robot_kinds(const Scenario& s) {
  std::vector<RobotKind> kinds;
  for (int m = 0; m < s.fleet_size(); ++m) {
    const int c = s.capacity_of(m);
    const double v = s.speed_of(m);
    auto it = std::find_if(kinds.begin(), kinds.end(),
                           [&](const RobotKind& k) { return k.capacity == c && k.speed == v; });
    if (it == kinds.end()) {
      kinds.push_back({c, v, {}});
      it = kinds.end() - 1;
    }
    it->robots.push_back(m);
  }
  std::sort(kinds.begin(), kinds.end(), [](const RobotKind& a, const RobotKind& b) {
    return a.capacity != b.capacity ? a.capacity < b.capacity : a.speed < b.speed;
  });
  return kinds;
}

}  // namespace relayfleet
