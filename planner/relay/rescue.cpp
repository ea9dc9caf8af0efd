#include "planner/relay/rescue.hpp"

#include <algorithm>
#include <string>

#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::relay {
namespace {

constexpr double kRangeReserve = 1e-4;  // share of each range rescue legs leave unused

bool is_service(ActionKind k) {
  return k == ActionKind::kPickup || k == ActionKind::kDeposit || k == ActionKind::kDeliver;
}

// One robot's share of a ride: the package joins its pickup and leaves at its `drop` action.
struct RideStep {
  int robot = -1;
  std::size_t pickup = 0;
  std::size_t drop = 0;
};

// A ride along planned trips: from the depot through pickups and deposits that already move
// other packages, to the position of the last step's drop. No travel is added.
struct Ride {
  std::vector<RideStep> steps;
  Vec2 at;
};

// A leg appended to a robot's timeline: from where it ended to `from`, carrying to `to`.
struct Leg {
  int robot = -1;
  Vec2 from;
  Vec2 to;
  bool delivers = false;
};

class Rescue {
 public:
  Rescue(const Scenario& s, const Plan& plan, int max_legs)
      : s_(s), max_legs_(max_legs), skeleton_(plan.timelines), relays_(plan.relays) {
    const int m = s.fleet_size();
    end_ = s.robots;
    left_.assign(m, kUnlimited);
    for (int r = 0; r < m; ++r) {
      for (const Action& a : skeleton_[r].actions) end_[r] = a.to;
      const double b = s.range_of(r);
      // A tenth of a millimetre per metre kept back: the simulator's odometer sums single
      // precision positions.
      if (b < kUnlimited) left_[r] = b * (1.0 - kRangeReserve) - plan.predicted.robot_distance[r];
    }
  }

  // True when package k is now delivered by the skeleton.
  bool rescue(int k) {
    const Vec2 g = s_.goals[k];
    // Rides first (nearest their end to the goal first), then straight from the depot.
    std::vector<Ride> rides;
    for (int r = 0; r < s_.fleet_size(); ++r) {
      const auto& acts = skeleton_[r].actions;
      for (std::size_t i = 0; i < acts.size(); ++i) {
        if (acts[i].kind == ActionKind::kPickup && acts[i].relay < 0) collect(r, i, {}, 0, &rides);
      }
    }
    std::stable_sort(rides.begin(), rides.end(), [&](const Ride& a, const Ride& b) {
      return distance(a.at, g) < distance(b.at, g);
    });
    rides.push_back({{}, s_.depot});
    for (const Ride& ride : rides) {
      if (!ride.steps.empty() && distance(ride.at, g) >= distance(s_.depot, g)) continue;
      std::vector<Leg> legs;
      if (!find_legs(ride.at, g, &legs)) continue;
      commit(k, ride, legs);
      return true;
    }
    return false;
  }

  Plan finish(const Plan& plan, std::vector<int> still) {
    Plan out = plan;
    out.timelines = schedule::retime(s_, skeleton_);
    out.relays = relays_;
    out.predicted = schedule::predict(s_, out.timelines);
    std::sort(still.begin(), still.end());
    out.unserved = std::move(still);
    if (out.unserved.empty()) {
      out.status = PlanStatus::kOk;
      out.reason.clear();
      out.reason_kind = ReasonKind::kNone;
    } else {
      out.reason_kind = ReasonKind::kRange;
      out.reason = std::to_string(out.unserved.size()) +
                   " packages left unserved even by chains of robots with range to spare, the "
                   "first package " + std::to_string(out.unserved.front());
    }
    return out;
  }

 private:
  // Packages robot r has on board after each of its actions.
  std::vector<int> loads(int r) const {
    std::vector<int> on;
    int n = 0;
    for (const Action& a : skeleton_[r].actions) {
      if (a.kind == ActionKind::kPickup) n += static_cast<int>(a.packages.size());
      if (a.kind == ActionKind::kDeposit || a.kind == ActionKind::kDeliver)
        n -= static_cast<int>(a.packages.size());
      on.push_back(n);
    }
    return on;
  }

  // Every ride that joins robot r's pickup i: leaving at one of the services of that trip (until
  // the robot's next pickup) while it has room, and from a deposit on along the pickups there.
  void collect(int r, std::size_t i, std::vector<RideStep> prefix, int depth,
               std::vector<Ride>* out) const {
    const auto& acts = skeleton_[r].actions;
    const auto on = loads(r);
    int most = on[i];
    for (std::size_t j = i + 1; j < acts.size() && acts[j].kind != ActionKind::kPickup; ++j) {
      if (!is_service(acts[j].kind)) continue;
      most = std::max(most, j > 0 ? on[j - 1] : 0);
      if (most + 1 > s_.capacity) return;
      auto steps = prefix;
      steps.push_back({r, i, j});
      out->push_back({steps, acts[j].to});
      if (acts[j].kind != ActionKind::kDeposit || depth >= max_legs_) continue;
      for (int q = 0; q < s_.fleet_size(); ++q) {
        if (q == r) continue;
        const auto& qa = skeleton_[q].actions;
        for (std::size_t p = 0; p < qa.size(); ++p) {
          if (qa[p].kind == ActionKind::kPickup && qa[p].relay == acts[j].relay &&
              shares_package(acts[j], qa[p])) {
            collect(q, p, steps, depth + 1, out);
          }
        }
      }
    }
  }

  static bool shares_package(const Action& a, const Action& b) {
    for (int k : a.packages) {
      if (std::find(b.packages.begin(), b.packages.end(), k) != b.packages.end()) return true;
    }
    return false;
  }

  // Legs from `at` to the goal g by robots with range to spare: a robot that can finish at the
  // least cost; else the one that gets the package farthest towards g.
  bool find_legs(Vec2 at, Vec2 g, std::vector<Leg>* legs) const {
    std::vector<char> used(s_.fleet_size(), 0);
    std::vector<double> left = left_;
    std::vector<Vec2> end = end_;
    while (static_cast<int>(legs->size()) < max_legs_) {
      int finisher = -1, mover = -1;
      double finish_cost = 0.0, progress = 0.0;
      const double rest = distance(at, g);
      for (int r = 0; r < s_.fleet_size(); ++r) {
        if (used[r]) continue;
        const double approach = distance(end[r], at);
        const double reach = left[r] - approach;
        if (reach <= 0.0) continue;
        if (reach >= rest) {
          if (finisher < 0 || approach + rest < finish_cost) finisher = r, finish_cost = approach + rest;
        } else if (reach > progress) {
          mover = r, progress = reach;
        }
      }
      if (finisher >= 0) {
        legs->push_back({finisher, at, g, true});
        return true;
      }
      if (mover < 0 || progress <= 1e-6 * std::max(1.0, rest)) return false;
      const Vec2 h = lerp(at, g, progress / rest);
      legs->push_back({mover, at, h, false});
      used[mover] = 1;
      left[mover] -= distance(end[mover], at) + progress;
      end[mover] = h;
      at = h;
    }
    return false;
  }

  int new_relay(Vec2 p) {
    relays_.push_back(p);
    return static_cast<int>(relays_.size()) - 1;
  }

  void commit(int k, const Ride& ride, const std::vector<Leg>& legs) {
    auto add = [k](Action& a) {
      a.packages.push_back(k);
      std::sort(a.packages.begin(), a.packages.end());
    };
    int from_relay = -1;
    for (std::size_t i = 0; i < ride.steps.size(); ++i) {
      const RideStep& st = ride.steps[i];
      auto& acts = skeleton_[st.robot].actions;
      add(acts[st.pickup]);
      Action& drop = acts[st.drop];
      const bool last = i + 1 == ride.steps.size();
      if (!last) {
        add(drop);  // a deposit at the relay the next step picks up from
        continue;
      }
      if (drop.kind == ActionKind::kDeposit) {
        add(drop);
        from_relay = drop.relay;
      } else {
        // Left at a stop that serves another package: a deposit of its own after it.
        from_relay = new_relay(drop.to);
        acts.insert(acts.begin() + static_cast<std::ptrdiff_t>(st.drop) + 1,
                    make_action(ActionKind::kDeposit, drop.to, {k}, from_relay));
      }
    }
    for (const Leg& leg : legs) {
      auto& acts = skeleton_[leg.robot].actions;
      acts.push_back(make_action(ActionKind::kTravel, leg.from, {}, -1));
      acts.push_back(make_action(ActionKind::kPickup, leg.from, {k}, from_relay));
      acts.push_back(make_action(ActionKind::kTravel, leg.to, {}, -1));
      if (leg.delivers) {
        acts.push_back(make_action(ActionKind::kDeliver, leg.to, {k}, -1));
      } else {
        from_relay = new_relay(leg.to);
        acts.push_back(make_action(ActionKind::kDeposit, leg.to, {k}, from_relay));
      }
      left_[leg.robot] -= distance(end_[leg.robot], leg.from) + distance(leg.from, leg.to);
      end_[leg.robot] = leg.to;
    }
  }

  const Scenario& s_;
  int max_legs_;
  std::vector<Timeline> skeleton_;
  std::vector<Vec2> relays_;
  std::vector<Vec2> end_;     // where each robot ends
  std::vector<double> left_;  // m of range each robot has left
};

}  // namespace

Plan rescue_unserved(const Scenario& s, const Plan& plan, int max_legs) {
  if (plan.unserved.empty() || s.has_zones()) return plan;
  std::vector<int> order = plan.unserved;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return distance(s.depot, s.goals[a]) < distance(s.depot, s.goals[b]);
  });
  Rescue rescue(s, plan, max_legs);
  std::vector<int> still;
  for (int k : order) {
    if (!rescue.rescue(k)) still.push_back(k);
  }
  return rescue.finish(plan, std::move(still));
}

}  // namespace relayfleet::relay
