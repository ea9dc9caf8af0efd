#include "planner/schedule/retime.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::schedule {
namespace {

struct Availability {
  std::vector<int> relay;    // per package: relay of its latest deposit, -1 = none yet
  std::vector<double> time;  // s, end of that deposit
};

bool ready(const Action& a, const Availability& av) {
  if (a.kind != ActionKind::kPickup || a.relay < 0) return true;
  return std::all_of(a.packages.begin(), a.packages.end(),
                     [&](int k) { return av.relay[k] == a.relay; });
}

// Runs one action on the builder; relay pickups first wait for their packages.
void run(const Action& a, TimelineBuilder* b, Availability* av) {
  switch (a.kind) {
    case ActionKind::kTravel:
      b->travel(a.to);
      return;
    case ActionKind::kWait:
      return;
    case ActionKind::kPickup:
      if (a.relay >= 0) {
        double t = 0.0;
        for (int k : a.packages) t = std::max(t, av->time[k]);
        b->wait_until(t, a.packages, a.relay);
      }
      b->service(a.kind, a.packages, a.relay);
      return;
    case ActionKind::kDeposit:
      b->service(a.kind, a.packages, a.relay);
      for (int k : a.packages) {
        av->relay[k] = a.relay;
        av->time[k] = b->time();
      }
      return;
    case ActionKind::kDeliver:
      b->service(a.kind, a.packages, a.relay);
      return;
  }
}

}  // namespace

std::vector<Timeline> retime(const Scenario& s, const std::vector<Timeline>& skeleton) {
  const int m = s.fleet_size();
  std::vector<TimelineBuilder> builders;
  for (int r = 0; r < m; ++r)
    builders.emplace_back(r, s.robots[r], s.speed_of(r), s.service_time, paths::metric_of(s));
  Availability av{std::vector<int>(s.goals.size(), -1), std::vector<double>(s.goals.size(), 0.0)};
  std::vector<std::size_t> next(m, 0);
  auto actions_of = [&](int r) -> const std::vector<Action>& {
    return skeleton[static_cast<std::size_t>(r)].actions;
  };
  // Advance every robot while its next action is ready; a pass without progress is a deadlock.
  for (bool progress = true; progress;) {
    progress = false;
    for (int r = 0; r < m && r < static_cast<int>(skeleton.size()); ++r) {
      const auto& acts = actions_of(r);
      while (next[r] < acts.size() && ready(acts[next[r]], av)) {
        run(acts[next[r]], &builders[r], &av);
        ++next[r];
        progress = true;
      }
    }
  }
  for (int r = 0; r < m && r < static_cast<int>(skeleton.size()); ++r) {
    if (next[r] != actions_of(r).size()) {
      throw std::logic_error("retime: robot " + std::to_string(r) + " waits forever at action " +
                             std::to_string(next[r]) + " for a deposit that never comes");
    }
  }
  std::vector<Timeline> out;
  for (auto& b : builders) out.push_back(b.take());
  return out;
}

}  // namespace relayfleet::schedule
