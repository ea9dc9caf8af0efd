#include "planner/relay/rescue.hpp"

#include <algorithm>
#include <string>

#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::relay {
namespace {

Action make(ActionKind kind, Vec2 to, std::vector<int> packages, int relay) {
  Action a;
  a.kind = kind;
  a.to = to;
  a.packages = std::move(packages);
  a.relay = relay;
  return a;
}

struct Leg {
  int robot = -1;
  Vec2 from;
  Vec2 to;
  bool delivers = false;
};

}  // namespace

Plan rescue_unserved(const Scenario& s, const Plan& plan, int max_legs) {
  if (plan.unserved.empty() || s.has_zones()) return plan;
  const int m = s.fleet_size();
  // Where each robot ends and how much range it has left (a hair kept back for rounding).
  std::vector<Vec2> end(s.robots);
  std::vector<double> left(m, kUnlimited);
  for (int r = 0; r < m; ++r) {
    for (const Action& a : plan.timelines[r].actions) end[r] = a.to;
    const double b = s.range_of(r);
    if (b < kUnlimited) left[r] = b * (1.0 - 1e-9) - plan.predicted.robot_distance[r];
  }
  std::vector<int> order = plan.unserved;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return distance(s.depot, s.goals[a]) < distance(s.depot, s.goals[b]);
  });
  std::vector<Timeline> skeleton = plan.timelines;
  std::vector<Vec2> relays = plan.relays;
  std::vector<int> still;
  for (int k : order) {
    const Vec2 g = s.goals[k];
    std::vector<Leg> legs;
    std::vector<char> used(m, 0);
    std::vector<double> trial_left = left;
    Vec2 at = s.depot;
    bool done = false;
    while (!done && static_cast<int>(legs.size()) < max_legs) {
      // A robot that can finish at the least cost; else the one that gets the package farthest.
      int finisher = -1, mover = -1;
      double finish_cost = 0.0, progress = 0.0;
      const double rest = distance(at, g);
      for (int r = 0; r < m; ++r) {
        if (used[r]) continue;
        const double approach = distance(end[r], at);
        const double reach = trial_left[r] - approach;
        if (reach <= 0.0) continue;
        if (reach >= rest) {
          if (finisher < 0 || approach + rest < finish_cost) finisher = r, finish_cost = approach + rest;
        } else if (reach > progress) {
          mover = r, progress = reach;
        }
      }
      if (finisher >= 0) {
        legs.push_back({finisher, at, g, true});
        done = true;
      } else if (mover >= 0 && progress > 1e-6 * std::max(1.0, rest)) {
        const Vec2 h = at + (progress / rest) * (g - at);
        legs.push_back({mover, at, h, false});
        at = h;
      } else {
        break;
      }
      const Leg& leg = legs.back();
      used[leg.robot] = 1;
      trial_left[leg.robot] -= distance(end[leg.robot], leg.from) + distance(leg.from, leg.to);
    }
    if (!done) {
      still.push_back(k);
      continue;
    }
    // Commit: each leg picks up where the previous one handed the package on.
    int from_relay = -1;
    for (const Leg& leg : legs) {
      auto& acts = skeleton[leg.robot].actions;
      acts.push_back(make(ActionKind::kTravel, leg.from, {}, -1));
      acts.push_back(make(ActionKind::kPickup, leg.from, {k}, from_relay));
      acts.push_back(make(ActionKind::kTravel, leg.to, {}, -1));
      if (leg.delivers) {
        acts.push_back(make(ActionKind::kDeliver, leg.to, {k}, -1));
      } else {
        relays.push_back(leg.to);
        from_relay = static_cast<int>(relays.size()) - 1;
        acts.push_back(make(ActionKind::kDeposit, leg.to, {k}, from_relay));
      }
      left[leg.robot] -= distance(end[leg.robot], leg.from) + distance(leg.from, leg.to);
      end[leg.robot] = leg.to;
    }
  }
  Plan out = plan;
  out.timelines = schedule::retime(s, skeleton);
  out.relays = std::move(relays);
  out.predicted = schedule::predict(s, out.timelines);
  std::sort(still.begin(), still.end());
  out.unserved = std::move(still);
  if (out.unserved.empty()) {
    out.status = PlanStatus::kOk;
    out.reason.clear();
  } else {
    out.reason = std::to_string(out.unserved.size()) + " packages left unserved even by chains of robots with range to spare, the first package " + std::to_string(out.unserved.front());
  }
  return out;
}

}  // namespace relayfleet::relay
