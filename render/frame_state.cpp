// A run's state at one instant (FrameState, scene_parts.hpp) from its log: where the robots
// are, what they carry, which goals are delivered, what waits at each relay and which handoffs
// are highlighted. The layers (scene_layers.cpp) draw it.

#include <algorithm>
#include <utility>

#include "render/scene_parts.hpp"

namespace relayfleet::render {

namespace {

// Pose samples bracketing t: index of the last sample at or before t (clamped) and the
// interpolation fraction towards the next one.
std::pair<int, double> bracket(const std::vector<sim::PoseSample>& poses, double t) {
  const auto it = std::upper_bound(poses.begin(), poses.end(), t,
                                   [](double v, const sim::PoseSample& s) { return v < s.t; });
  const int i = std::max(0, static_cast<int>(it - poses.begin()) - 1);
  if (i + 1 >= static_cast<int>(poses.size()) || t <= poses[i].t) return {i, 0.0};
  const double span = poses[i + 1].t - poses[i].t;
  return {i, span > 0.0 ? (t - poses[i].t) / span : 0.0};
}

// Per relay: the packages waiting there at t and the robots that left them, in deposit order.
std::vector<std::vector<WaitingPackage>> waiting_at(const Plan& plan, const SceneCache& cache,
                                                    double t) {
  std::vector<std::vector<WaitingPackage>> waiting(plan.relays.size());
  for (const HandoffEvent& h : cache.handoffs) {
    if (h.at() > t) break;  // ordered by at()
    std::vector<WaitingPackage>& here = waiting[h.relay];
    for (const int k : h.packages) {
      if (h.kind == HandoffKind::kDeposit) {
        here.push_back({k, h.robot});
      } else {
        std::erase_if(here, [k](const WaitingPackage& w) { return w.package == k; });
      }
    }
  }
  return waiting;
}

}  // namespace

// The handoffs highlighted at t: from the moment the packages change hands for `seconds`.
std::vector<HandoffPulse> pulses_at(const SceneCache& cache, double t, double seconds) {
  std::vector<HandoffPulse> pulses;
  if (!(seconds > 0.0)) return pulses;
  for (std::size_t i = 0; i < cache.handoffs.size(); ++i) {
    const double age = t - cache.handoffs[i].at();
    if (age < 0.0) break;  // ordered by at()
    if (age <= seconds) pulses.push_back({static_cast<int>(i), 1.0 - age / seconds});
  }
  return pulses;
}

Vec2 robot_position(const sim::SimLog& log, int robot, double t) {
  const auto [i, f] = bracket(log.poses, t);
  if (f == 0.0) return log.poses[i].pos[robot];
  return lerp(log.poses[i].pos[robot], log.poses[i + 1].pos[robot], f);
}

FrameState state_at(const Scenario& scenario, const Plan& plan, const sim::SimLog& log,
                    const SceneCache& cache, double t) {
  FrameState s;
  s.delivered_by.assign(scenario.packages(), -1);
  s.relay_count.assign(plan.relays.size(), 0);
  if (log.poses.empty()) {
    s.pos = scenario.robots;
    s.load.assign(scenario.robots.size(), 0);
  } else {
    const auto [i, f] = bracket(log.poses, t);
    s.load = log.poses[i].load;
    for (int m = 0; m < scenario.fleet_size(); ++m) s.pos.push_back(robot_position(log, m, t));
    const double next = i + 1 < static_cast<int>(cache.fleet_odometry.size())
                            ? cache.fleet_odometry[i + 1]
                            : cache.fleet_odometry[i];
    s.fleet_distance = lerp(cache.fleet_odometry[i], next, f);
  }
  for (const sim::SimEvent& e : log.events) {
    const int n = static_cast<int>(e.packages.size());
    // Deposited packages wait from the end of the deposit; a pickup takes them at its start.
    if (e.kind == "deposit" && e.relay >= 0 && e.t <= t) s.relay_count[e.relay] += n;
    if (e.kind == "pickup" && e.relay >= 0 && e.t_start <= t) s.relay_count[e.relay] -= n;
    if (e.kind == "deliver" && e.t <= t) {
      for (int p : e.packages) s.delivered_by[p] = e.robot;
    }
  }
  for (int& c : s.relay_count) c = std::max(c, 0);
  if (!scenario.origins.empty()) {
    // A package leaves its origin when a pickup away from any relay starts.
    s.at_origin.assign(scenario.packages(), true);
    for (const sim::SimEvent& e : log.events) {
      if (e.kind != "pickup" || e.relay >= 0 || e.t_start > t) continue;
      for (int p : e.packages) s.at_origin[p] = false;
    }
  }
  if (!cache.handoffs.empty()) s.relay_waiting = waiting_at(plan, cache, t);
  s.delivered = static_cast<int>(
      std::count_if(s.delivered_by.begin(), s.delivered_by.end(), [](int r) { return r >= 0; }));
  if (scenario.has_limits()) {
    const auto [i, f] = log.poses.empty() ? std::pair<int, double>{-1, 0.0} : bracket(log.poses, t);
    limits_state_at(scenario, log, cache, t, i, f, &s);
  }
  return s;
}

}  // namespace relayfleet::render
