// The tampered-plan catalog's lies about the general form (docs/simulator.md, "Plans that
// lie"): a pickup away from the package's origin, a load heavier than the robot's capacity in
// sizes, a robot that stops short of its end, a handoff off the fixed transfer points and a
// slow robot's travel stated at the fleet's speed. Each applies only to a plan whose scenario
// uses the feature it lies about.

#include <algorithm>
#include <numeric>

#include "planner/geometry/polygon.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "tests/support/tampering.hpp"

namespace relayfleet::testing {
namespace {

using Result = std::optional<Plan>;

constexpr double kFar = 1.0;  // m: places closer than this could be mistaken for one another

/// The tampered plan timed anew (schedule::retime) and its predictions recomputed: only the
/// corruption itself is wrong, its times are honest.
Plan retimed(const Scenario& s, Plan p) {
  p.timelines = schedule::retime(s, p.timelines);
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

Plan restamped(const Scenario& s, Plan p) {
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

bool is_origin_pickup(const Action& a) {
  return a.kind == ActionKind::kPickup && a.relay < 0 && !a.packages.empty();
}

int weight(const Scenario& s, const std::vector<int>& packages) {
  return std::accumulate(packages.begin(), packages.end(), 0,
                         [&](int sum, int k) { return sum + s.size_of(k); });
}

Vec2 position_before(const Scenario& s, const Timeline& tl, std::size_t i) {
  Vec2 at = s.robots[tl.robot];
  for (std::size_t j = 0; j < i; ++j) {
    if (tl.actions[j].kind == ActionKind::kTravel) at = tl.actions[j].to;
  }
  return at;
}

// The first pickup at an origin reached by a travel: both go halfway there instead.
Result wrong_origin(const Scenario& s, const Plan& plan) {
  if (s.origins.empty()) return std::nullopt;
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Timeline& tl = plan.timelines[r];
    for (std::size_t i = 1; i < tl.actions.size(); ++i) {
      const Action& travel = tl.actions[i - 1];
      if (!is_origin_pickup(tl.actions[i]) || travel.kind != ActionKind::kTravel) continue;
      const Vec2 from = position_before(s, tl, i - 1);
      if (distance(from, travel.to) <= 2.0 * kFar) continue;
      Plan p = plan;
      const Vec2 q = lerp(from, travel.to, 0.5);
      p.timelines[r].actions[i - 1].to = q;
      p.timelines[r].actions[i].to = q;
      return retimed(s, std::move(p));
    }
  }
  return std::nullopt;
}

// A later origin pickup at the same point loaded with an earlier one: no more packages than the
// robot's capacity, but more size.
Result overweight(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const auto& acts = plan.timelines[r].actions;
    const int capacity = s.capacity_of(static_cast<int>(r));
    for (std::size_t i = 0; i < acts.size(); ++i) {
      if (!is_origin_pickup(acts[i])) continue;
      for (std::size_t j = i + 1; j < acts.size(); ++j) {
        if (!is_origin_pickup(acts[j]) || distance(acts[i].to, acts[j].to) > 1e-9) continue;
        std::vector<int> both = acts[i].packages;
        both.insert(both.end(), acts[j].packages.begin(), acts[j].packages.end());
        if (static_cast<int>(both.size()) > capacity || weight(s, both) <= capacity) continue;
        Plan p = plan;
        auto& out = p.timelines[r].actions;
        out[i].packages = both;
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(j));
        return restamped(s, std::move(p));
      }
    }
  }
  return std::nullopt;
}

// The drive to a robot's end left out: it stops where its last service was.
Result missed_end(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const auto end = s.end_of(static_cast<int>(r));
    const auto& acts = plan.timelines[r].actions;
    if (!end || acts.size() < 2 || acts.back().kind != ActionKind::kTravel) continue;
    if (distance(position_before(s, plan.timelines[r], acts.size() - 1), *end) <= kFar) continue;
    Plan p = plan;
    p.timelines[r].actions.pop_back();
    return restamped(s, std::move(p));
  }
  return std::nullopt;
}

// A relay on a transfer point moved 3 m off every one, with the handoff there (the travels to
// it, its deposit, waits and pickups).
Result off_transfer_point(const Scenario& s, const Plan& plan) {
  if (s.transfer_points.empty()) return std::nullopt;
  const std::vector<Vec2> workspace = geometry::counter_clockwise(s.workspace);
  for (std::size_t b = 0; b < plan.relays.size(); ++b) {
    const Vec2 at = plan.relays[b];
    for (Vec2 step : {Vec2{3, 0}, Vec2{-3, 0}, Vec2{0, 3}, Vec2{0, -3}}) {
      const Vec2 q = at + step;
      const bool clear = std::all_of(s.transfer_points.begin(), s.transfer_points.end(),
                                     [&](Vec2 h) { return distance(h, q) > kFar; });
      if (!clear || !geometry::convex_contains(workspace, q, 0.0)) continue;
      Plan p = plan;
      p.relays[b] = q;
      for (Timeline& tl : p.timelines) {
        for (std::size_t i = 0; i < tl.actions.size(); ++i) {
          Action& a = tl.actions[i];
          if (a.relay != static_cast<int>(b) || a.kind == ActionKind::kTravel) continue;
          a.to = q;
          if (i > 0 && tl.actions[i - 1].kind == ActionKind::kTravel) tl.actions[i - 1].to = q;
        }
      }
      return retimed(s, std::move(p));
    }
  }
  return std::nullopt;
}

// A slower robot's last travel stated at the fleet's speed; what follows moves earlier.
Result too_fast_for_robot(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const double own = s.speed_of(static_cast<int>(r));
    if (!(own < s.speed)) continue;
    const Timeline& tl = plan.timelines[r];
    for (int i = static_cast<int>(tl.actions.size()) - 1; i >= 0; --i) {
      const Action& a = tl.actions[i];
      if (a.kind != ActionKind::kTravel) continue;
      const double d = distance(position_before(s, tl, i), a.to);
      if (d <= kFar) break;
      Plan p = plan;
      auto& acts = p.timelines[r].actions;
      const double saved = (a.t_end - a.t_start) - d / s.speed;
      for (std::size_t j = i; j < acts.size(); ++j) {
        if (j > static_cast<std::size_t>(i)) acts[j].t_start -= saved;
        acts[j].t_end -= saved;
      }
      return restamped(s, std::move(p));
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Tampering> general_form_tamperings() {
  using N = TamperNeeds;
  return {
      {"wrong-origin", "a pickup (and the travel to it) halfway to the package's origin",
       N::kGeneral, "wrong-origin", "wrong-origin", wrong_origin},
      {"overweight",
       "two origin pickups at one point merged: within capacity by count, over it "
       "by size",
       N::kGeneral, "over-capacity", "over-capacity", overweight},
      {"missed-end", "the drive to the robot's end left out", N::kGeneral, "missed-end",
       "missed-end", missed_end},
      {"off-transfer-point", "a handoff moved 3 m off the fixed transfer points", N::kGeneral,
       "off-transfer-point", "off-transfer-point", off_transfer_point},
      {"too-fast-for-robot", "a slower robot's last travel stated at the fleet's speed",
       N::kGeneral, "too-fast", "too-fast", too_fast_for_robot},
  };
}

}  // namespace relayfleet::testing
