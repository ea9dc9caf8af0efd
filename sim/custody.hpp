#pragma once
// Custody of every package during a simulation (docs/design.md §5): at the depot, at a relay depot
// with the time it became available there, on a robot, or delivered.

#include <optional>
#include <string>
#include <vector>

namespace relayfleet::sim {

enum class Holder { kDepot, kRelay, kRobot, kDelivered };

struct PackageState {
  Holder holder = Holder::kDepot;
  int index = -1;  // relay id for kRelay, robot for kRobot, -1 otherwise
  double available =
      0.0;  // s, when it became available where it lies (depot: 0, relay: deposit end)
};

/// Place ids: -1 is the depot, r >= 0 is relay r.
class Custody {
 public:
  Custody(int packages, int robots);

  int packages() const { return static_cast<int>(state_.size()); }
  bool exists(int package) const { return package >= 0 && package < packages(); }
  const PackageState& state(int package) const { return state_[package]; }
  /// Packages the robot carries.
  int load(int robot) const { return load_[robot]; }
  const std::vector<int>& loads() const { return load_; }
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

  /// "at the depot", "at relay 2 (available from t = 31.5 s)", "on robot 1", "delivered" or
  /// "not a package of this scenario", for violation messages.
  std::string describe(int package) const;

 private:
  std::vector<PackageState> state_;
  std::vector<int> load_;
};

}  // namespace relayfleet::sim
