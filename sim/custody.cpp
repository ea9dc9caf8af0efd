#include "sim/custody.hpp"

#include <algorithm>
#include <cassert>

#include "sim/text.hpp"

namespace relayfleet::sim {

Custody::Custody(const Scenario& scenario)
    : state_(static_cast<std::size_t>(scenario.packages())),
      load_(static_cast<std::size_t>(scenario.fleet_size()), 0),
      weight_(static_cast<std::size_t>(scenario.fleet_size()), 0),
      scenario_(scenario) {}

bool Custody::available_at(int package, int place, double t) const {
  if (!exists(package)) return false;
  const PackageState& s = state_[package];
  if (place < 0) return s.holder == Holder::kDepot && s.available <= t;
  return s.holder == Holder::kRelay && s.index == place && s.available <= t;
}

bool Custody::carried_by(int package, int robot) const {
  return exists(package) && state_[package].holder == Holder::kRobot &&
         state_[package].index == robot;
}

std::vector<int> Custody::carried(int robot) const {
  std::vector<int> out;
  for (int k = 0; k < packages(); ++k) {
    if (carried_by(k, robot)) out.push_back(k);
  }
  return out;
}

std::optional<double> Custody::ready_time(const std::vector<int>& packages, int place) const {
  double ready = 0.0;
  for (int k : packages) {
    if (!exists(k)) return std::nullopt;
    const PackageState& s = state_[k];
    const bool here =
        place < 0 ? s.holder == Holder::kDepot : s.holder == Holder::kRelay && s.index == place;
    if (!here) return std::nullopt;
    ready = std::max(ready, s.available);
  }
  return ready;
}

void Custody::take(int package, int robot) {
  assert(exists(package) && state_[package].holder != Holder::kRobot);
  state_[package] = {Holder::kRobot, robot, 0.0};
  ++load_[robot];
  weight_[robot] += scenario_.size_of(package);
}

void Custody::put(int package, int place, double t) {
  PackageState& s = state_[package];
  assert(s.holder == Holder::kRobot);
  --load_[s.index];
  weight_[s.index] -= scenario_.size_of(package);
  s = place < 0 ? PackageState{Holder::kDepot, -1, t} : PackageState{Holder::kRelay, place, t};
}

void Custody::deliver(int package) {
  PackageState& s = state_[package];
  assert(s.holder == Holder::kRobot);
  --load_[s.index];
  weight_[s.index] -= scenario_.size_of(package);
  s = {Holder::kDelivered, -1, 0.0};
}

std::string Custody::describe(int package) const {
  if (!exists(package)) return "not a package of this scenario";
  const PackageState& s = state_[package];
  switch (s.holder) {
    case Holder::kDepot:
      if (scenario_.origins.empty()) return "at the depot";
      return "at its origin (" + format_number(scenario_.origin_of(package).x) + ", " +
             format_number(scenario_.origin_of(package).y) + ")";
    case Holder::kRelay:
      return "at relay " + std::to_string(s.index) +
             " (available from t = " + format_number(s.available) + " s)";
    case Holder::kRobot:
      return "on robot " + std::to_string(s.index);
    case Holder::kDelivered:
      return "delivered";
  }
  return "";
}

}  // namespace relayfleet::sim
