#include "tests/support/tampering.hpp"

#include <algorithm>
#include <cmath>

#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::testing {
namespace {

using Actions = std::vector<Action>;
using Result = std::optional<Plan>;

constexpr double kFar = 1.0;  // m: places closer than this could be mistaken for one another

bool is_depot_pickup(const Action& a) {
  return a.kind == ActionKind::kPickup && a.relay < 0 && !a.packages.empty();
}

double duration(const Action& a) { return a.t_end - a.t_start; }

/// Moves the actions from index `from` on by dt s.
void shift(Actions* actions, std::size_t from, double dt) {
  for (std::size_t i = from; i < actions->size(); ++i) {
    (*actions)[i].t_start += dt;
    (*actions)[i].t_end += dt;
  }
}

/// Where the plan has the robot when action i begins (m).
Vec2 position_before(const Scenario& s, const Timeline& tl, std::size_t i) {
  Vec2 at = s.robots[tl.robot];
  for (std::size_t j = 0; j < i; ++j) {
    if (tl.actions[j].kind == ActionKind::kTravel) at = tl.actions[j].to;
  }
  return at;
}

/// The tampered plan with predictions recomputed from its timelines.
Plan restamp(const Scenario& s, Plan p) {
  p.predicted = schedule::predict(s, p.timelines);
  return p;
}

/// Index of the robot's last action satisfying `pred`, or -1.
template <class Pred>
int last_index(const Timeline& tl, Pred pred) {
  for (int i = static_cast<int>(tl.actions.size()) - 1; i >= 0; --i) {
    if (pred(tl.actions[i])) return i;
  }
  return -1;
}

template <class Pred>
int first_index(const Timeline& tl, Pred pred) {
  for (int i = 0; i < static_cast<int>(tl.actions.size()); ++i) {
    if (pred(tl.actions[i])) return i;
  }
  return -1;
}

bool is_delivery(const Action& a) { return a.kind == ActionKind::kDeliver && !a.packages.empty(); }

/// The robot's last delivery when nothing but travel follows it, or -1: changing it then
/// moves no hand-over, so nothing but the corruption itself is wrong.
int final_delivery(const Timeline& tl) {
  const int i = last_index(tl, is_delivery);
  if (i < 0) return -1;
  for (std::size_t j = static_cast<std::size_t>(i) + 1; j < tl.actions.size(); ++j) {
    if (tl.actions[j].kind != ActionKind::kTravel) return -1;
  }
  return i;
}

/// The mean of a polygon's vertices: inside a convex polygon (m).
Vec2 centre(const std::vector<Vec2>& polygon) {
  Vec2 c;
  for (Vec2 v : polygon) c = c + v;
  return (1.0 / static_cast<double>(polygon.size())) * c;
}

/// The vertex of `polygon` farthest from p, moved 2% of the way to the centre so that robots
/// reach it (m).
Vec2 far_point(const std::vector<Vec2>& polygon, Vec2 p) {
  Vec2 best = polygon.front();
  for (Vec2 v : polygon) {
    if (distance(v, p) > distance(best, p)) best = v;
  }
  return best + 0.02 * (centre(polygon) - best);
}

/// The area the robot may move in: its zone, or the workspace.
const std::vector<Vec2>& area_of(const Scenario& s, int robot) {
  const int z = s.zone_of_robot(robot);
  return z >= 0 ? s.zones[z].polygon : s.workspace;
}

/// Inserts n round trips at full speed between where the robot is before action i and q,
/// honestly timed; the actions from i on move later.
void insert_shuttles(const Scenario& s, Timeline* tl, std::size_t i, Vec2 q, int n) {
  const Vec2 home = position_before(s, *tl, i);
  const double leg = distance(home, q) / s.speed;
  double t = i > 0 ? tl->actions[i - 1].t_end : 0.0;
  Actions trips;
  for (int k = 0; k < n; ++k) {
    for (Vec2 to : {q, home}) {
      Action a = make_action(ActionKind::kTravel, to);
      a.t_start = t;
      a.t_end = t + leg;
      t = a.t_end;
      trips.push_back(a);
    }
  }
  shift(&tl->actions, i, 2.0 * n * leg);
  tl->actions.insert(tl->actions.begin() + static_cast<std::ptrdiff_t>(i), trips.begin(),
                     trips.end());
}

// --- the corruptions, one function each -------------------------------------------------------

// A pickup somewhere the robot never travelled to: the travel before it is dropped.
Result teleport(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Timeline& tl = plan.timelines[r];
    for (std::size_t i = 0; i + 1 < tl.actions.size(); ++i) {
      const Action& a = tl.actions[i];
      if (a.kind != ActionKind::kTravel || tl.actions[i + 1].kind != ActionKind::kPickup) continue;
      if (distance(position_before(s, tl, i), a.to) <= kFar) continue;
      Plan p = plan;
      auto& acts = p.timelines[r].actions;
      acts.erase(acts.begin() + static_cast<std::ptrdiff_t>(i));
      return restamp(s, std::move(p));
    }
  }
  return std::nullopt;
}

// The robot's last leg stated at ten times the speed; what follows moves earlier.
Result speeding(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Timeline& tl = plan.timelines[r];
    const int i = last_index(tl, [](const Action& a) { return a.kind == ActionKind::kTravel; });
    if (i < 0 || distance(position_before(s, tl, i), tl.actions[i].to) <= kFar) continue;
    Plan p = plan;
    auto& acts = p.timelines[r].actions;
    const double saved = 0.9 * duration(acts[i]);
    acts[i].t_end -= saved;
    shift(&acts, i + 1, -saved);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// A later depot pickup's packages taken on with an earlier one, beyond the capacity.
Result overload(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Actions& acts = plan.timelines[r].actions;
    for (std::size_t i = 0; i < acts.size(); ++i) {
      if (!is_depot_pickup(acts[i])) continue;
      for (std::size_t j = i + 1; j < acts.size(); ++j) {
        if (!is_depot_pickup(acts[j])) continue;
        if (static_cast<int>(acts[i].packages.size() + acts[j].packages.size()) <= s.capacity) {
          continue;
        }
        Plan p = plan;
        auto& out = p.timelines[r].actions;
        out[i].packages.insert(out[i].packages.end(), out[j].packages.begin(),
                               out[j].packages.end());
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(j));
        return restamp(s, std::move(p));
      }
    }
  }
  return std::nullopt;
}

// The plan without the first robot's action that `find` picks in its timeline (-1: none).
template <class Find>
Result erase_action(const Scenario& s, const Plan& plan, Find find) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = find(plan.timelines[r]);
    if (i < 0) continue;
    Plan p = plan;
    auto& acts = p.timelines[r].actions;
    acts.erase(acts.begin() + i);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// A depot pickup left out: the robot calls at the depot and leaves empty-handed.
Result skipped_service(const Scenario& s, const Plan& plan) {
  return erase_action(s, plan, [](const Timeline& tl) { return first_index(tl, is_depot_pickup); });
}

// The robot's final delivery stated to last 0 s; what follows moves earlier.
Result short_service(const Scenario& s, const Plan& plan) {
  if (s.service_time <= 0.0) return std::nullopt;
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = final_delivery(plan.timelines[r]);
    if (i < 0) continue;
    Plan p = plan;
    auto& acts = p.timelines[r].actions;
    const double saved = duration(acts[i]);
    acts[i].t_end = acts[i].t_start;
    shift(&acts, i + 1, -saved);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// The longest wait at a relay dropped: the pickup after it starts before the deposit ends.
Result early_relay_pickup(const Scenario& s, const Plan& plan) {
  int best_r = -1;
  int best_i = -1;
  double longest = 1.0;  // s: shorter waits could be lost in the simulator's rounding
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Actions& acts = plan.timelines[r].actions;
    for (std::size_t i = 0; i + 1 < acts.size(); ++i) {
      const Action& w = acts[i];
      const Action& next = acts[i + 1];
      if (w.kind != ActionKind::kWait || next.kind != ActionKind::kPickup || w.relay < 0 ||
          next.relay != w.relay || duration(w) <= longest) {
        continue;
      }
      longest = duration(w);
      best_r = static_cast<int>(r);
      best_i = static_cast<int>(i);
    }
  }
  if (best_r < 0) return std::nullopt;
  Plan p = plan;
  auto& acts = p.timelines[best_r].actions;
  acts.erase(acts.begin() + best_i);
  shift(&acts, best_i, -longest);
  return restamp(s, std::move(p));
}

// A relay pickup naming the relay farthest from the one where the package lies.
Result wrong_relay(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = first_index(plan.timelines[r], [](const Action& a) {
      return a.kind == ActionKind::kPickup && a.relay >= 0;
    });
    if (i < 0) continue;
    const int at = plan.timelines[r].actions[i].relay;
    int other = -1;
    for (int b = 0; b < static_cast<int>(plan.relays.size()); ++b) {
      const double d = distance(plan.relays[b], plan.relays[at]);
      if (d > kFar && (other < 0 || d > distance(plan.relays[other], plan.relays[at]))) other = b;
    }
    if (other < 0) continue;
    Plan p = plan;
    p.timelines[r].actions[i].relay = other;
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// The robot's final delivery done again straight after.
Result delivered_twice(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = final_delivery(plan.timelines[r]);
    if (i < 0) continue;
    Plan p = plan;
    auto& acts = p.timelines[r].actions;
    Action again = acts[i];
    again.t_start = acts[i].t_end;
    again.t_end = again.t_start + s.service_time;
    shift(&acts, i + 1, s.service_time);
    acts.insert(acts.begin() + i + 1, again);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// Two deliveries of one trip swap their packages: each is handed over at the other's goal.
Result wrong_goal(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Actions& acts = plan.timelines[r].actions;
    int previous = -1;  // the trip's last delivery so far
    for (int i = 0; i < static_cast<int>(acts.size()); ++i) {
      if (acts[i].kind == ActionKind::kPickup) previous = -1;
      if (!is_delivery(acts[i])) continue;
      if (previous >= 0 && distance(s.goals[acts[previous].packages.front()],
                                    s.goals[acts[i].packages.front()]) > kFar) {
        Plan p = plan;
        auto& out = p.timelines[r].actions;
        std::swap(out[previous].packages, out[i].packages);
        return restamp(s, std::move(p));
      }
      previous = i;
    }
  }
  return std::nullopt;
}

// The robot's final delivery left out: the package stays on board.
Result never_delivered(const Scenario& s, const Plan& plan) {
  return erase_action(s, plan, final_delivery);
}

// A depot pickup also takes a package another robot carries at the time.
Result stolen_package(const Scenario& s, const Plan& plan) {
  const double margin = 1.0;  // s either side, beyond the simulator's rounding
  for (const Timeline& holder : plan.timelines) {
    for (std::size_t i = 0; i < holder.actions.size(); ++i) {
      if (!is_depot_pickup(holder.actions[i])) continue;
      const int k = holder.actions[i].packages.front();
      const double taken = holder.actions[i].t_end;
      double released = taken;
      for (std::size_t j = i + 1; j < holder.actions.size(); ++j) {
        const Action& a = holder.actions[j];
        if (a.kind != ActionKind::kTravel && a.kind != ActionKind::kWait &&
            std::count(a.packages.begin(), a.packages.end(), k) > 0) {
          released = a.t_start;
          break;
        }
      }
      for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
        if (static_cast<int>(r) == holder.robot) continue;
        const Actions& acts = plan.timelines[r].actions;
        for (std::size_t j = 0; j < acts.size(); ++j) {
          if (!is_depot_pickup(acts[j]) || acts[j].t_start < taken + margin ||
              acts[j].t_end > released - margin) {
            continue;
          }
          Plan p = plan;
          p.timelines[r].actions[j].packages.push_back(k);
          return restamp(s, std::move(p));
        }
      }
    }
  }
  return std::nullopt;
}

// A round trip to the middle of another zone before the robot's final delivery.
Result zone_excursion(const Scenario& s, const Plan& plan) {
  if (s.zones.size() < 2) return std::nullopt;
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int z = s.zone_of_robot(static_cast<int>(r));
    const int i = final_delivery(plan.timelines[r]);
    if (z < 0 || i < 0) continue;
    const std::vector<Vec2>& away = s.zones[(z + 1) % s.zones.size()].polygon;
    Plan p = plan;
    insert_shuttles(s, &p.timelines[r], i, centre(away), 1);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// Round trips within robot r's area, to its farthest point and back, inserted before its final
// delivery: `count(r, delivery, trip)` of them, a trip being that round trip's length (m); the
// first robot whose round trip is longer than kFar is chosen.
template <class Count>
Result shuttles_before_final_delivery(const Scenario& s, const Plan& plan, Count count) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Timeline& tl = plan.timelines[r];
    const int i = final_delivery(tl);
    if (i < 0) continue;
    const Vec2 home = position_before(s, tl, i);
    const Vec2 q = far_point(area_of(s, static_cast<int>(r)), home);
    const double trip = 2.0 * distance(home, q);
    if (trip <= kFar) continue;
    Plan p = plan;
    insert_shuttles(s, &p.timelines[r], i, q, count(r, tl.actions[i], trip));
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// Round trips within the robot's area before its final delivery, beyond its range.
Result range_overrun(const Scenario& s, const Plan& plan) {
  if (s.range.empty()) return std::nullopt;
  return shuttles_before_final_delivery(s, plan, [&](std::size_t r, const Action&, double trip) {
    return static_cast<int>(std::ceil(s.range[r] / trip)) + 1;
  });
}

// Round trips within the robot's area before its final delivery, until it is 30 s late.
Result late_delivery(const Scenario& s, const Plan& plan) {
  if (!(s.deadline < kUnlimited)) return std::nullopt;
  return shuttles_before_final_delivery(s, plan, [&](std::size_t, const Action& delivery,
                                                     double trip) {
    const double behind = s.deadline + 30.0 - delivery.t_end;  // s
    return std::max(1, static_cast<int>(std::ceil(behind / (trip / s.speed))));
  });
}

// A travel whose stated end comes before its stated start.
Result ends_before_start(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = first_index(plan.timelines[r], [](const Action& a) {
      return a.kind == ActionKind::kTravel && duration(a) > 1.0;
    });
    if (i < 0) continue;
    Plan p = plan;
    Action& a = p.timelines[r].actions[i];
    std::swap(a.t_start, a.t_end);
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// The robot's last action stated to start 5 s before the one before it ends.
Result overlapping_actions(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Actions& acts = plan.timelines[r].actions;
    if (acts.size() < 2 || acts[acts.size() - 2].t_end < 5.0) continue;
    Plan p = plan;
    auto& out = p.timelines[r].actions;
    out.back().t_start = out[out.size() - 2].t_end - 5.0;
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// One timeline more, for a robot the scenario does not have (predictions left as they were).
Result ghost_robot(const Scenario& s, const Plan& plan) {
  if (plan.timelines.empty()) return std::nullopt;
  Plan p = plan;
  Timeline ghost = plan.timelines.front();
  ghost.robot = s.fleet_size();
  p.timelines.push_back(ghost);
  return p;
}

// Robot 1's timeline labelled robot 0: two timelines for one robot, none for another.
Result duplicate_robot(const Scenario& s, const Plan& plan) {
  if (s.fleet_size() < 2 || plan.timelines.size() < 2) return std::nullopt;
  Plan p = plan;
  p.timelines[1].robot = p.timelines[0].robot;
  return p;
}

// A depot pickup naming a package id one past the last.
Result unknown_package(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = first_index(plan.timelines[r], is_depot_pickup);
    if (i < 0) continue;
    Plan p = plan;
    p.timelines[r].actions[i].packages.push_back(s.packages());
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

// A relay deposit naming a relay id past the plan's relays.
Result unknown_relay(const Scenario& s, const Plan& plan) {
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const int i = first_index(plan.timelines[r], [](const Action& a) {
      return a.kind == ActionKind::kDeposit && a.relay >= 0;
    });
    if (i < 0) continue;
    Plan p = plan;
    p.timelines[r].actions[i].relay = static_cast<int>(plan.relays.size()) + 2;
    return restamp(s, std::move(p));
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(TamperNeeds needs) {
  switch (needs) {
    case TamperNeeds::kAny:
      return "any";
    case TamperNeeds::kRelays:
      return "relays";
    case TamperNeeds::kZones:
      return "zones";
    case TamperNeeds::kRanges:
      return "ranges";
    case TamperNeeds::kDeadline:
      return "deadline";
    case TamperNeeds::kGeneral:
      return "general";
  }
  return "";
}

const std::vector<Tampering>& tamperings() {
  using N = TamperNeeds;
  static const std::vector<Tampering> all = [] {
    std::vector<Tampering> special = {
      {"teleport", "a pickup where the robot never travelled to (the travel before it dropped)",
       N::kAny, "off-position", "off-location", teleport},
      {"speeding", "the last leg stated at 10x the speed, what follows moved earlier", N::kAny,
       "too-fast", "too-fast", speeding},
      {"overload", "a later depot pickup's packages loaded with an earlier one, beyond capacity",
       N::kAny, "over-capacity", "over-capacity", overload},
      {"skipped-service", "a depot pickup left out", N::kAny, "never-picked", "not-carried",
       skipped_service},
      {"short-service", "the final delivery stated to last 0 s, what follows moved earlier",
       N::kAny, "short-service", "short-service", short_service},
      {"early-relay-pickup", "the longest wait at a relay dropped: the pickup precedes the deposit",
       N::kRelays, "not-yet-available", "absent-package", early_relay_pickup},
      {"wrong-relay", "a relay pickup naming the relay farthest from the package", N::kRelays,
       "not-at-relay", "off-location", wrong_relay},
      {"delivered-twice", "the final delivery repeated straight after", N::kAny, "delivered-twice",
       "delivered-twice", delivered_twice},
      {"wrong-goal", "two deliveries of one trip swap their packages", N::kAny, "wrong-goal",
       "wrong-goal", wrong_goal},
      {"never-delivered", "the final delivery left out", N::kAny, "undelivered", "undelivered",
       never_delivered},
      {"stolen-package", "a depot pickup of a package another robot carries then", N::kAny,
       "depot-twice", "absent-package", stolen_package},
      {"zone-excursion", "a round trip into another zone before the final delivery", N::kZones,
       "zone", "zone", zone_excursion},
      {"range-overrun", "round trips before the final delivery, beyond the robot's range",
       N::kRanges, "range", "battery_exhausted", range_overrun},
      {"late-delivery", "round trips before the final delivery, until 30 s past the deadline",
       N::kDeadline, "late", "late", late_delivery},
      {"ends-before-start", "a travel whose stated end precedes its start", N::kAny, "time-order",
       "time-order", ends_before_start},
      {"overlapping-actions", "the last action stated to start 5 s before the previous ends",
       N::kAny, "time-order", "time-order", overlapping_actions},
      {"ghost-robot", "a timeline for a robot the scenario does not have", N::kAny, "timelines",
       "bad-timeline", ghost_robot},
      {"duplicate-robot", "two timelines for robot 0, none for robot 1", N::kAny, "timelines",
       "bad-timeline", duplicate_robot},
      {"unknown-package", "a depot pickup naming a package id past the last", N::kAny, "package-id",
       "package-id", unknown_package},
      {"unknown-relay", "a relay deposit naming a relay id past the plan's relays", N::kRelays,
       "relay-id", "relay-id", unknown_relay},
    };
    for (Tampering& t : general_form_tamperings()) special.push_back(std::move(t));
    return special;
  }();
  return all;
}

}  // namespace relayfleet::testing
