#pragma once
// Custody of every package during a simulation (docs/design.md §5): at its origin (the depot
// unless the scenario gives origins), at a relay depot with the time it became available there,
// on a robot, or delivered.

#include <optional>
#include <string>
#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::sim {

/// kDepot: where the package waits from time 0, its origin (the depot without origins).
enum class Holder { kDepot, kRelay, kRobot, kDelivered };

struct PackageState {
  Holder holder = Holder::kDepot;
  int index = -1;  // relay id for kRelay, robot for kRobot, -1 otherwise
  double available =
      0.0;  // s, when it became available where it lies (depot: 0, relay: deposit end)
};

/// Place ids: -1 is the package's origin (the depot without origins), r >= 0 is relay r.
class Custody {
 public:
  /// Every package at its origin; sizes and origins are the scenario's.
  explicit Custody(const Scenario& scenario);

  int packages() const { return static_cast<int>(state_.size()); }
  bool exists(int package) const { return package >= 0 && package < packages(); }
  const PackageState& state(int package) const { return state_[package]; }
  /// Packages the robot carries (their count, as pose samples log it).
  int load(int robot) const { return load_[robot]; }
  const std::vector<int>& loads() const { return load_; }
  /// The sum of the sizes of the packages the robot carries, in capacity units.
  int weight(int robot) const { return weight_[robot]; }
  /// The packages on the robot, increasing.
  std::vector<int> carried(int robot) const;

  /// True when the package lies at `place` and was available there at time t (s) or earlier.
  bool available_at(int package, int place, double t) const;
  bool carried_by(int package, int robot) const;
  /// The time (s) from which all `packages` lie at `place`, or nullopt while one of them is not
  /// there (still on its way, taken, delivered, or not a package at all).
  std::optional<double> ready_time(const std::vector<int>& packages, int place) const;

  void take(int package, int robot);
  /// Puts a package down at `place`, available from time t (s).
  void put(int package, int place, double t);
  void deliver(int package);

  /// "at the depot" (or "at its origin (x, y)"), "at relay 2 (available from t = 31.5 s)", "on robot 1", "delivered" or
  /// "not a package of this scenario", for violation messages.
  std::string describe(int package) const;

 private:
  std::vector<PackageState> state_;
  std::vector<int> load_;
  std::vector<int> weight_;
  const Scenario& scenario_;
};

}  // namespace relayfleet::sim
