// The cvrp method's repair step under range and deadline (docs/cvrp.md, "Operating limits").

#include <algorithm>
#include <deque>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/limits/reach.hpp"

namespace relayfleet::baselines {
namespace {

// What a robot's trips cost it: the distance it drives (m) and the end of its last delivery (s).
struct Load {
  double distance = 0.0;  // m
  double time = 0.0;      // s
};

class Repair {
 public:
  Repair(const Scenario& s, bool ret, std::vector<Trip>* trips, Schedule* sch)
      : s_(s), ret_(ret), trips_(*trips), sch_(*sch) {}

  std::vector<int> run() {
    std::deque<int> pool;
    for (int m = 0; m < s_.fleet_size(); ++m) unload(m, &pool);
    std::stable_sort(pool.begin(), pool.end(),
                     [&](int a, int b) { return trips_[a].closed > trips_[b].closed; });
    std::vector<int> unserved;
    while (!pool.empty()) {
      const int t = pool.front();
      pool.pop_front();
      if (place(t)) continue;
      const auto& ks = trips_[t].packages;
      if (ks.size() == 1) {
        unserved.push_back(ks.front());
        continue;
      }
      // No robot can take the trip whole: try its two halves.
      const auto mid = ks.begin() + static_cast<std::ptrdiff_t>((ks.size() + 1) / 2);
      Trip a = make_trip(s_, {ks.begin(), mid});
      Trip b = make_trip(s_, {mid, ks.end()});
      trips_.push_back(std::move(a));
      trips_.push_back(std::move(b));
      pool.push_front(static_cast<int>(trips_.size()) - 1);
      pool.push_front(static_cast<int>(trips_.size()) - 2);
    }
    sch_.makespan = 0.0;
    for (int m = 0; m < s_.fleet_size(); ++m) {
      if (!sch_.trips_of[m].empty())
        sch_.makespan = std::max(sch_.makespan, load(m, sch_.trips_of[m]).time);
    }
    std::sort(unserved.begin(), unserved.end());
    return unserved;
  }

 private:
  // Robot m doing `list` in order, its last trip open unless ret_.
  Load load(int m, const std::vector<int>& list) const {
    if (list.empty()) return {};
    const double start = paths::travel_distance(s_, s_.robots[m], s_.depot);
    Load l{start, start / s_.speed};
    for (int t : list) {
      l.distance += trips_[t].closed;
      l.time += trips_[t].duration;
    }
    const Trip& last = trips_[list.back()];
    if (!ret_) l.distance -= last.saving;
    l.time -= last.saving / s_.speed;
    return l;
  }

  bool fits(int m, const std::vector<int>& list) const {
    if (list.empty()) return true;
    const Load l = load(m, list);
    return limits::within_limit(l.distance, s_.range_of(m)) &&
           limits::within_limit(l.time, s_.deadline);
  }

  // `list` without its i-th trip; when that was the last, the trip saving most ends the list.
  std::vector<int> without(const std::vector<int>& list, std::size_t i) const {
    std::vector<int> out = list;
    const bool was_last = i + 1 == out.size();
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
    if (was_last && !out.empty()) {
      const auto best = std::max_element(out.begin(), out.end(), [&](int a, int b) {
        return trips_[a].saving < trips_[b].saving;
      });
      std::rotate(best, best + 1, out.end());
    }
    return out;
  }

  // Takes trips off robot m until it fits: the smallest trip whose removal alone is enough,
  // else the longest, and again.
  void unload(int m, std::deque<int>* pool) {
    auto& list = sch_.trips_of[m];
    while (!fits(m, list)) {
      std::size_t pick = list.size();
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (fits(m, without(list, i)) &&
            (pick == list.size() || trips_[list[i]].closed < trips_[list[pick]].closed)) {
          pick = i;
        }
      }
      if (pick == list.size()) {
        pick = static_cast<std::size_t>(
            std::max_element(list.begin(), list.end(),
                             [&](int a, int b) { return trips_[a].closed < trips_[b].closed; }) -
            list.begin());
      }
      pool->push_back(list[pick]);
      list = without(list, pick);
    }
  }

  // Gives trip t to the robot that can take it within its limits at the least extra distance
  // (then the earliest last delivery, then the lowest id): before its last trip, or as its new
  // last trip. False when no robot can.
  bool place(int t) {
    int best_robot = -1;
    std::vector<int> best_list;
    double best_extra = 0.0, best_time = 0.0;
    for (int m = 0; m < s_.fleet_size(); ++m) {
      const auto& list = sch_.trips_of[m];
      const double before = load(m, list).distance;
      std::vector<std::vector<int>> options;
      options.push_back(list);
      options.back().push_back(t);  // t last
      if (!list.empty()) {
        options.push_back(list);
        options.back().insert(options.back().end() - 1, t);  // t before the last trip
      }
      for (auto& option : options) {
        if (!fits(m, option)) continue;
        const Load l = load(m, option);
        const double extra = l.distance - before;
        if (best_robot < 0 || extra < best_extra || (extra == best_extra && l.time < best_time)) {
          best_robot = m, best_list = std::move(option), best_extra = extra, best_time = l.time;
        }
      }
    }
    if (best_robot < 0) return false;
    sch_.trips_of[best_robot] = std::move(best_list);
    return true;
  }

  const Scenario& s_;
  bool ret_;
  std::vector<Trip>& trips_;
  Schedule& sch_;
};

}  // namespace

std::vector<int> repair_schedule(const Scenario& scenario, bool ret, std::vector<Trip>* trips,
                                 Schedule* schedule) {
  return Repair(scenario, ret, trips, schedule).run();
}

}  // namespace relayfleet::baselines
