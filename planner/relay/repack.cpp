#include "planner/relay/repack.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/limits/reach.hpp"

namespace relayfleet::relay {
namespace {

// The trips of a direct plan, or nothing when some action is not part of one.
std::optional<std::vector<baselines::Trip>> direct_trips(const Scenario& s, const Plan& p) {
  std::vector<baselines::Trip> trips;
  for (const Timeline& t : p.timelines) {
    std::vector<int> current;
    bool open = false;
    for (const Action& a : t.actions) {
      if (a.kind == ActionKind::kTravel) continue;
      if (a.kind == ActionKind::kPickup && a.relay < 0) {
        if (open && !current.empty()) trips.push_back(baselines::make_trip(s, current));
        current.clear();
        open = true;
      } else if (a.kind == ActionKind::kDeliver && open) {
        current.insert(current.end(), a.packages.begin(), a.packages.end());
      } else {
        return std::nullopt;
      }
    }
    if (open && !current.empty()) trips.push_back(baselines::make_trip(s, current));
  }
  return trips;
}

class Packing {
 public:
  Packing(const Scenario& s, const std::vector<baselines::Trip>& trips, std::vector<int> robots)
      : s_(s), trips_(trips), robots_(std::move(robots)), of_(robots_.size()) {}

  // Longest first onto the robot free earliest, then moves and swaps that lower the latest
  // finish.
  void pack() {
    std::vector<int> order(trips_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return trips_[a].duration > trips_[b].duration; });
    for (int t : order) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < robots_.size(); ++i) {
        if (finish(i, of_[i], t) < finish(best, of_[best], t)) best = i;
      }
      of_[best].push_back(t);
    }
    for (int guard = 0; guard < 1000 && improve(); ++guard) {
    }
  }

  // Robot i's time with trips `list` (plus `extra` when >= 0): drive to the depot, every trip
  // closed, less the return leg of the one saving most (its last, open).
  double finish(std::size_t i, const std::vector<int>& list, int extra = -1) const {
    double t = distance(s_.robots[robots_[i]], s_.depot) / s_.speed, saving = 0.0;
    auto add = [&](int k) {
      t += trips_[k].duration;
      saving = std::max(saving, trips_[k].saving);
    };
    for (int k : list) add(k);
    if (extra >= 0) add(extra);
    if (list.empty() && extra < 0) return 0.0;
    return t - saving / s_.speed;
  }

  double distance_of(std::size_t i) const {
    if (of_[i].empty()) return 0.0;
    double d = distance(s_.robots[robots_[i]], s_.depot), saving = 0.0;
    for (int k : of_[i]) {
      d += trips_[k].closed;
      saving = std::max(saving, trips_[k].saving);
    }
    return d - saving;
  }

  bool within_limits() const {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!limits::within_limit(finish(i, of_[i]), s_.deadline)) return false;
      if (!limits::within_limit(distance_of(i), s_.range_of(robots_[i]))) return false;
    }
    return true;
  }

  double total_distance() const {
    double d = 0.0;
    for (std::size_t i = 0; i < robots_.size(); ++i) d += distance_of(i);
    return d;
  }

  // Per robot of the scenario, its trip ids in order, the one saving most last.
  baselines::Schedule schedule() const {
    baselines::Schedule sch;
    sch.trips_of.assign(s_.fleet_size(), {});
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      auto list = of_[i];
      if (list.empty()) continue;
      auto last = std::max_element(list.begin(), list.end(), [&](int a, int b) {
        return trips_[a].saving < trips_[b].saving;
      });
      std::rotate(last, last + 1, list.end());
      sch.trips_of[robots_[i]] = std::move(list);
      sch.makespan = std::max(sch.makespan, finish(i, of_[i]));
    }
    return sch;
  }

 private:
  // One move or swap of a trip of the latest robot that lowers the pair's later finish.
  bool improve() {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < robots_.size(); ++i) {
      if (finish(i, of_[i]) > finish(worst, of_[worst])) worst = i;
    }
    const double top = finish(worst, of_[worst]);
    for (std::size_t a = 0; a < of_[worst].size(); ++a) {
      auto without = of_[worst];
      const int t = without[a];
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(a));
      for (std::size_t j = 0; j < robots_.size(); ++j) {
        if (j == worst) continue;
        if (std::max(finish(worst, without), finish(j, of_[j], t)) < top - 1e-9) {
          of_[worst] = without;
          of_[j].push_back(t);
          return true;
        }
        for (std::size_t b = 0; b < of_[j].size(); ++b) {
          auto other = of_[j];
          const int u = other[b];
          other[b] = t;
          auto mine = without;
          mine.push_back(u);
          if (std::max(finish(worst, mine), finish(j, other)) < top - 1e-9) {
            of_[worst] = std::move(mine);
            of_[j] = std::move(other);
            return true;
          }
        }
      }
    }
    return false;
  }

  const Scenario& s_;
  const std::vector<baselines::Trip>& trips_;
  std::vector<int> robots_;             // the robots used, nearest the depot first
  std::vector<std::vector<int>> of_;    // per used robot, its trip ids
};

}  // namespace

Plan repack_trips(const Scenario& s, const Plan& direct) {
  if (s.has_zones() || direct.status != PlanStatus::kOk || !direct.unserved.empty()) return direct;
  const auto trips = direct_trips(s, direct);
  if (!trips || trips->empty()) return direct;
  std::vector<int> by_approach(s.fleet_size());
  std::iota(by_approach.begin(), by_approach.end(), 0);
  std::stable_sort(by_approach.begin(), by_approach.end(), [&](int a, int b) {
    return distance(s.robots[a], s.depot) < distance(s.robots[b], s.depot);
  });
  std::optional<baselines::Schedule> best;
  double best_distance = direct.predicted.fleet_distance;
  for (std::size_t u = 1; u <= by_approach.size(); ++u) {
    Packing p(s, *trips, {by_approach.begin(), by_approach.begin() + static_cast<std::ptrdiff_t>(u)});
    p.pack();
    if (!p.within_limits()) continue;
    const double d = p.total_distance();
    if (d < best_distance * (1.0 - 1e-12)) best_distance = d, best = p.schedule();
  }
  if (!best) return direct;
  Plan plan = baselines::build_trip_plan(s, *trips, *best, false);
  return plan;
}

}  // namespace relayfleet::relay
