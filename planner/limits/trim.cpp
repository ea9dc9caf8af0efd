#include "planner/limits/trim.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planner/geometry/paths.hpp"
#include "planner/limits/breaches.hpp"
#include "planner/limits/reach.hpp"
#include "planner/schedule/retime.hpp"
#include "planner/schedule/timeline_builder.hpp"

namespace relayfleet::limits {
namespace {

// Robot r's end, when the scenario gives it one (a timeline of an unknown robot has none).
std::optional<Vec2> end_of_robot(const Scenario& s, int r) {
  return r >= 0 && r < s.fleet_size() ? s.end_of(r) : std::nullopt;
}

// For a robot with an end, cut at most at `cut` and early enough that what it keeps plus the
// drive from there to its end is within its range: the latest such cut (0 when none is).
std::size_t cut_for_end(const Scenario& s, const Timeline& t, std::size_t cut) {
  const auto end = end_of_robot(s, t.robot);
  if (!end || s.range_of(t.robot) >= kUnlimited) return cut;
  std::vector<double> travelled(1, 0.0);  // travelled[i]: m driven by the first i actions
  std::vector<Vec2> at(1, s.robots[t.robot]);
  for (std::size_t i = 0; i < cut; ++i) {
    const Action& a = t.actions[i];
    const bool moves = a.kind == ActionKind::kTravel;
    travelled.push_back(travelled.back() + (moves ? distance(at.back(), a.to) : 0.0));
    at.push_back(moves ? a.to : at.back());
  }
  for (std::size_t i = cut + 1; i-- > 0;) {
    if (within_limit(travelled[i] + paths::travel_distance(s, at[i], *end), s.range_of(t.robot))) {
      return i;
    }
  }
  return 0;
}

// Per timeline, the index of its first breaching action (its size when it has none); for a
// robot with an end that breaks a limit, early enough to keep the range for the drive there.
std::vector<std::size_t> first_breaches(const Scenario& s, const Plan& plan,
                                        const std::vector<LimitBreach>& breaches) {
  std::vector<std::size_t> cut;
  for (const Timeline& t : plan.timelines) cut.push_back(t.actions.size());
  for (const LimitBreach& b : breaches) {
    if (b.robot < 0 || b.robot >= static_cast<int>(cut.size()) || b.action < 0) continue;
    cut[b.robot] = std::min(cut[b.robot], static_cast<std::size_t>(b.action));
  }
  for (std::size_t r = 0; r < cut.size(); ++r) {
    if (cut[r] < plan.timelines[r].actions.size()) {
      cut[r] = cut_for_end(s, plan.timelines[r], cut[r]);
    }
  }
  return cut;
}

// A robot with an end drives there after what it keeps (retime drops the drive when it is
// already there).
void drive_to_end(const Scenario& s, Timeline* t) {
  const auto end = end_of_robot(s, t->robot);
  if (!end) return;
  if (!t->actions.empty() && t->actions.back().kind == ActionKind::kTravel &&
      t->actions.back().to == *end) {
    return;
  }
  t->actions.push_back(make_action(ActionKind::kTravel, *end));
}

// The actions of every timeline, without times: what a round of cuts changes.
bool same_actions(const std::vector<Timeline>& a, const std::vector<Timeline>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    const auto& x = a[r].actions;
    const auto& y = b[r].actions;
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i].kind != y[i].kind || !(x[i].to == y[i].to) || x[i].packages != y[i].packages) {
        return false;
      }
    }
  }
  return true;
}

// Marks the packages a cut at action `cut` takes from timeline `t`: those on board when it
// stops and those any later action moves (their deposits and deliveries would never happen).
void mark_cut_packages(const Timeline& t, std::size_t cut, std::vector<bool>* lost) {
  std::set<int> carried;
  for (std::size_t i = 0; i < t.actions.size(); ++i) {
    const Action& a = t.actions[i];
    if (i >= cut) {
      if (a.kind != ActionKind::kTravel) {
        for (int k : a.packages) (*lost)[k] = true;
      }
      continue;
    }
    if (a.kind == ActionKind::kPickup) carried.insert(a.packages.begin(), a.packages.end());
    if (a.kind == ActionKind::kDeposit || a.kind == ActionKind::kDeliver) {
      for (int k : a.packages) carried.erase(k);
    }
  }
  if (cut < t.actions.size()) {
    for (int k : carried) (*lost)[k] = true;
  }
}

// Takes the lost packages out of every action; a service or wait left with none is dropped.
// Travel stays, so every robot still goes where it went and no distance grows.
void strip_lost(const std::vector<bool>& lost, Timeline* t) {
  std::vector<Action> kept;
  for (Action& a : t->actions) {
    if (a.kind != ActionKind::kTravel && !a.packages.empty()) {
      std::erase_if(a.packages, [&](int k) { return lost[k]; });
      if (a.packages.empty()) continue;
    }
    kept.push_back(std::move(a));
  }
  t->actions = std::move(kept);
}

// One round: cut every breaching robot (one with an end then drives there), strip the lost
// packages everywhere, re-time. Marks the robots that lost an action in `changed`.
void cut_round(const Scenario& s, const std::vector<LimitBreach>& breaches, Plan* plan,
               std::vector<bool>* lost, std::vector<bool>* changed) {
  const std::vector<std::size_t> cut = first_breaches(s, *plan, breaches);
  for (std::size_t r = 0; r < plan->timelines.size(); ++r) {
    mark_cut_packages(plan->timelines[r], cut[r], lost);
  }
  for (std::size_t r = 0; r < plan->timelines.size(); ++r) {
    Timeline& t = plan->timelines[r];
    const std::size_t before = t.actions.size();
    const bool cut_here = cut[r] < t.actions.size();
    t.actions.resize(std::min(t.actions.size(), cut[r]));
    strip_lost(*lost, &t);
    if (t.actions.size() != before) (*changed)[r] = true;
    if (cut_here) drive_to_end(s, &t);
  }
  plan->timelines = schedule::retime(s, plan->timelines);
}

// Travel after a robot's last service serves nothing once its later services are gone; the
// robot stops where its last service ends. Nothing else moves: no other action depends on it.
void drop_trailing_travel(Timeline* t) {
  while (!t->actions.empty() && t->actions.back().kind == ActionKind::kTravel) {
    t->actions.pop_back();
  }
}

// Travels left back to back once the services between them are gone go straight to the last
// target instead: shorter by the triangle inequality, inside a convex zone when both ends are,
// and a plan the simulator follows step for step (it starts each travel on the step after the
// previous one lands, so runs of travels fall behind their planned times at coarse steps).
void straighten_travel(Timeline* t) {
  std::vector<Action> kept;
  for (Action& a : t->actions) {
    if (a.kind == ActionKind::kTravel && !kept.empty() && kept.back().kind == ActionKind::kTravel) {
      kept.back() = std::move(a);
    } else {
      kept.push_back(std::move(a));
    }
  }
  t->actions = std::move(kept);
}

// The reason of a trimmed plan: the first original breach, how many more, what is left out.
std::string trimmed_reason(const std::string& before, const std::string& breaches, int unserved,
                           int packages) {
  std::string text = breaches + "; cut before each breach, the plan leaves " +
                     std::to_string(unserved) + " of " + std::to_string(packages) +
                     " packages unserved";
  if (!before.empty() && before != breaches) text = before + "; " + text;
  return text;
}

}  // namespace

bool trim_to_limits(const Scenario& s, Plan* plan) {
  if (!s.has_limits()) return false;
  const std::vector<LimitBreach> original = find_limit_breaches(s, *plan);
  if (original.empty()) return false;
  std::vector<bool> lost(s.goals.size(), false);
  std::vector<bool> changed(plan->timelines.size(), false);
  // Re-timing only makes actions earlier and keeps every travel, so one round is expected to
  // leave no breach; the loop stays for safety and ends, as every round removes an action.
  // A round that changes nothing (a robot whose start-to-end drive alone breaks its range or
  // leaves its zone) ends it too: the breach stays, and the plan is not ok.
  for (auto breaches = original; !breaches.empty(); breaches = find_limit_breaches(s, *plan)) {
    const std::vector<Timeline> before = plan->timelines;
    cut_round(s, breaches, plan, &lost, &changed);
    if (same_actions(before, plan->timelines)) break;
  }
  // Only the robots the cut changed: an untouched robot's final drive (a return) is its plan. A
  // changed robot with an end still finishes there.
  for (std::size_t r = 0; r < plan->timelines.size(); ++r) {
    if (!changed[r]) continue;
    drop_trailing_travel(&plan->timelines[r]);
    straighten_travel(&plan->timelines[r]);
    drive_to_end(s, &plan->timelines[r]);
  }
  plan->timelines = schedule::retime(s, plan->timelines);
  std::set<int> unserved(plan->unserved.begin(), plan->unserved.end());
  for (int k = 0; k < s.packages(); ++k) {
    if (lost[k]) unserved.insert(k);
  }
  plan->unserved.assign(unserved.begin(), unserved.end());
  plan->predicted = schedule::predict(s, plan->timelines);
  if (plan->status == PlanStatus::kOk) plan->status = PlanStatus::kInfeasible;
  // The reason leads with the plan's own when it had one, and so does its kind.
  if (plan->reason.empty() || plan->reason_kind == ReasonKind::kNone) {
    plan->reason_kind = breach_reason_kind(original);
  }
  plan->reason = trimmed_reason(plan->reason, breach_summary(original),
                                static_cast<int>(plan->unserved.size()), s.packages());
  return true;
}

}  // namespace relayfleet::limits
