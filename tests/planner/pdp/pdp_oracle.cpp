#include "tests/planner/pdp/pdp_oracle.hpp"

#include <algorithm>
#include <functional>

namespace relayfleet::testing {
namespace {

// The shortest order of robot m's packages, by depth-first search over its next stop.
double best_route(const Scenario& s, int m, const std::vector<int>& packages) {
  const int n = static_cast<int>(packages.size());
  std::vector<int> state(n, 0);  // 0 waiting, 1 on board, 2 delivered
  double best = kUnlimited;
  const double speed = s.speed_of(m);
  std::function<void(Vec2, double, double, int, int)> go = [&](Vec2 at, double length, double time,
                                                               int load, int done) {
    if (length >= best) return;
    if (done == n) {
      const auto end = s.end_of(m);
      const double total = length + (end ? distance(at, *end) : 0.0);
      if (total <= s.range_of(m) * (1 + 1e-9) && (n == 0 || time <= s.deadline * (1 + 1e-9))) {
        best = std::min(best, total);
      }
      return;
    }
    for (int i = 0; i < n; ++i) {
      const int k = packages[i];
      if (state[i] == 2) continue;
      const bool pick = state[i] == 0;
      if (pick && load + s.size_of(k) > s.capacity_of(m)) continue;
      const Vec2 to = pick ? s.origin_of(k) : s.goals[k];
      const double leg = distance(at, to);
      state[i] = pick ? 1 : 2;
      go(to, length + leg, time + leg / speed + s.service_time,
         load + (pick ? s.size_of(k) : -s.size_of(k)), done + (pick ? 0 : 1));
      state[i] = pick ? 0 : 1;
    }
  };
  go(s.robots[m], 0.0, 0.0, 0, 0);
  return best;
}

}  // namespace

double exact_no_transfer_optimum(const Scenario& s) {
  const int n = s.packages(), robots = s.fleet_size();
  std::vector<int> owner(n, 0);
  double best = kUnlimited;
  while (true) {
    double total = 0.0;
    for (int m = 0; m < robots && total < best; ++m) {
      std::vector<int> mine;
      for (int k = 0; k < n; ++k) {
        if (owner[k] == m) mine.push_back(k);
      }
      total += best_route(s, m, mine);
    }
    best = std::min(best, total);
    int i = 0;  // next assignment, counting in base `robots`
    while (i < n && ++owner[i] == robots) owner[i++] = 0;
    if (i == n) break;
  }
  return best;
}

std::vector<std::string> general_rule_breaches(const Scenario& s, const Plan& plan) {
  std::vector<std::string> out;
  const auto say = [&out](int m, const std::string& what) {
    out.push_back("robot " + std::to_string(m) + ": " + what);
  };
  std::vector<int> delivered(s.packages(), 0), carrier(s.packages(), -1);
  double last_delivery = 0.0;
  for (int m = 0; m < s.fleet_size(); ++m) {
    Vec2 at = s.robots[m];
    int load = 0;
    double length = 0.0;
    for (const Action& a : plan.timelines[m].actions) {
      if (a.t_end < a.t_start - 1e-9) say(m, "an action ends before it starts");
      if (a.kind == ActionKind::kTravel) {
        const double d = distance(at, a.to);
        length += d;
        if (a.t_end - a.t_start < d / s.speed_of(m) - 1e-6) say(m, "travels too fast");
        at = a.to;
        continue;
      }
      if (distance(a.to, at) > 1e-9) say(m, "serves away from where it is");
      for (int k : a.packages) {
        if (a.kind == ActionKind::kPickup) {
          if (a.relay != -1 || distance(a.to, s.origin_of(k)) > 1e-9) say(m, "pickup off origin");
          if (carrier[k] >= 0) say(m, "picks up package " + std::to_string(k) + " twice");
          carrier[k] = m;
          load += s.size_of(k);
          if (load > s.capacity_of(m)) say(m, "overweight");
        } else if (a.kind == ActionKind::kDeliver) {
          if (carrier[k] != m || delivered[k] > 0) say(m, "delivers a package it does not hold");
          if (distance(a.to, s.goals[k]) > 1e-9) say(m, "delivers off the goal");
          ++delivered[k];
          load -= s.size_of(k);
          last_delivery = std::max(last_delivery, a.t_end);
        } else {
          say(m, std::string("unexpected action ") + to_string(a.kind));
        }
      }
    }
    if (const auto end = s.end_of(m); end && distance(at, *end) > 1e-9) say(m, "misses its end");
    if (load != 0) say(m, "finishes with a load");
    if (length > s.range_of(m) * (1 + 1e-9)) say(m, "exceeds its range");
  }
  if (last_delivery > s.deadline * (1 + 1e-9)) out.push_back("a delivery after the deadline");
  for (int k = 0; k < s.packages(); ++k) {
    const bool left = std::binary_search(plan.unserved.begin(), plan.unserved.end(), k);
    if (delivered[k] != (left ? 0 : 1)) {
      out.push_back("package " + std::to_string(k) + " delivered " + std::to_string(delivered[k]) +
                    " times");
    }
  }
  return out;
}

}  // namespace relayfleet::testing
