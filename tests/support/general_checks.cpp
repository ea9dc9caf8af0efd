#include "tests/support/general_checks.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/support/scenarios.hpp"

namespace relayfleet::testing {
namespace {

constexpr double kEps = 1e-6;  // m and s

std::string at_text(Vec2 p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
}

// Where and when each package was deposited at a relay (one deposit each): relay -1 = never.
struct Deposit {
  int relay = -1;
  double at = 0.0;  // s, end of the deposit
  int count = 0;
};

std::vector<Deposit> deposits_of(const Scenario& s, const Plan& plan) {
  std::vector<Deposit> out(s.goals.size());
  for (const Timeline& t : plan.timelines) {
    for (const Action& a : t.actions) {
      if (a.kind != ActionKind::kDeposit) continue;
      for (int k : a.packages) {
        if (k < 0 || k >= s.packages()) continue;
        out[k].relay = a.relay;
        out[k].at = a.t_end;
        ++out[k].count;
      }
    }
  }
  return out;
}

// The problems of one robot's timeline; `delivered` and `picked` count per package (pickups at
// the origin). Returns the distance it travels (m).
double check_timeline(const Scenario& s, const Plan& plan, const Timeline& t, Handoffs handoffs,
                      const std::vector<Deposit>& deposits, std::vector<int>* picked,
                      std::vector<int>* delivered, std::vector<std::string>* out) {
  const int m = t.robot;
  const std::string who = "robot " + std::to_string(m) + ": ";
  Vec2 at = s.robots[m];
  double now = 0.0, travelled = 0.0, last_delivery = 0.0;
  int load = 0;
  std::vector<char> aboard(s.goals.size(), 0);
  for (std::size_t i = 0; i < t.actions.size(); ++i) {
    const Action& a = t.actions[i];
    const std::string where = who + "action " + std::to_string(i) + ": ";
    if (std::abs(a.t_start - now) > kEps) out->push_back(where + "starts when the last did not end");
    if (a.t_end < a.t_start - kEps) out->push_back(where + "ends before it starts");
    now = a.t_end;
    if (a.kind == ActionKind::kTravel) {
      const double d = distance(at, a.to);
      if (a.t_end - a.t_start < d / s.speed_of(m) - kEps) {
        out->push_back(where + "travels faster than the robot's speed");
      }
      travelled += d;
      at = a.to;
      continue;
    }
    if (distance(at, a.to) > kEps) out->push_back(where + "happens away from the robot");
    if (a.kind == ActionKind::kWait) continue;
    if (a.kind == ActionKind::kDeposit || a.relay != -1) {
      if (handoffs == Handoffs::kNone) {
        out->push_back(where + "is a handoff, which a direct plan has none of");
        continue;
      }
      // A handoff at a transfer point: a deposit of a package on board, or a pickup of one
      // deposited there, after its deposit ended.
      const bool known = a.relay >= 0 && a.relay < static_cast<int>(plan.relays.size());
      if (!known || distance(a.to, plan.relays[a.relay]) > kEps) {
        out->push_back(where + "is a handoff away from its relay");
        continue;
      }
      const bool at_point = std::any_of(s.transfer_points.begin(), s.transfer_points.end(),
                                        [&](Vec2 q) { return distance(q, a.to) <= kEps; });
      if (!s.transfer_points.empty() && !at_point) {
        out->push_back(where + "is a handoff off the transfer points");
      }
      for (int k : a.packages) {
        const Deposit& d = deposits[k];
        if (a.kind == ActionKind::kDeposit) {
          if (!aboard[k]) out->push_back(where + "deposits a package not on board");
          if (d.count != 1) out->push_back(where + "package " + std::to_string(k) + " is deposited more than once");
          aboard[k] = 0;
          load -= s.size_of(k);
        } else if (a.kind == ActionKind::kPickup) {
          if (d.relay != a.relay) {
            out->push_back(where + "picks up package " + std::to_string(k) + " where it was not deposited");
          }
          if (a.t_start < d.at - kEps) {
            out->push_back(where + "picks up package " + std::to_string(k) + " before its deposit ends");
          }
          if (aboard[k]) out->push_back(where + "picks up a package already on board");
          aboard[k] = 1;
          load += s.size_of(k);
        } else {
          out->push_back(where + "delivers at a relay");
        }
      }
      if (load > s.capacity_of(m)) {
        out->push_back(where + "carries " + std::to_string(load) + " size units, above capacity " +
                       std::to_string(s.capacity_of(m)));
      }
      continue;
    }
    for (int k : a.packages) {
      if (a.kind == ActionKind::kPickup) {
        if (distance(a.to, s.origin_of(k)) > kEps) {
          out->push_back(where + "picks up package " + std::to_string(k) + " away from its origin " +
                         at_text(s.origin_of(k)));
        }
        if (aboard[k]) out->push_back(where + "picks up a package already on board");
        aboard[k] = 1;
        load += s.size_of(k);
        ++(*picked)[k];
      } else {
        if (!aboard[k]) out->push_back(where + "delivers a package not on board");
        if (distance(a.to, s.goals[k]) > kEps) {
          out->push_back(where + "delivers package " + std::to_string(k) + " away from its goal");
        }
        aboard[k] = 0;
        load -= s.size_of(k);
        ++(*delivered)[k];
        last_delivery = std::max(last_delivery, a.t_end);
      }
    }
    if (load > s.capacity_of(m)) {
      out->push_back(where + "carries " + std::to_string(load) + " size units, above capacity " +
                     std::to_string(s.capacity_of(m)));
    }
  }
  if (load != 0) out->push_back(who + "finishes with packages on board");
  if (travelled > s.range_of(m) * (1.0 + 1e-9)) {
    out->push_back(who + "travels " + std::to_string(travelled) + " m, beyond its range " +
                   std::to_string(s.range_of(m)) + " m");
  }
  if (last_delivery > s.deadline * (1.0 + 1e-9)) {
    out->push_back(who + "delivers at " + std::to_string(last_delivery) + " s, after the deadline");
  }
  if (const auto end = s.end_of(m); end && distance(at, *end) > kEps) {
    out->push_back(who + "finishes at " + at_text(at) + ", not at its end " + at_text(*end));
  }
  return travelled;
}

}  // namespace

std::vector<std::string> general_form_problems(const Scenario& s, const Plan& plan,
                                               Handoffs handoffs) {
  std::vector<std::string> out;
  const std::vector<Deposit> deposits = deposits_of(s, plan);
  std::vector<int> picked(s.goals.size(), 0), delivered(s.goals.size(), 0);
  if (plan.timelines.size() != s.robots.size()) out.push_back("not one timeline per robot");
  double fleet = 0.0;
  for (std::size_t r = 0; r < plan.timelines.size(); ++r) {
    const Timeline& t = plan.timelines[r];
    if (t.robot != static_cast<int>(r)) {
      out.push_back("timeline " + std::to_string(r) + " is not robot " + std::to_string(r) + "'s");
      continue;
    }
    const double d = check_timeline(s, plan, t, handoffs, deposits, &picked, &delivered, &out);
    fleet += d;
    if (r >= plan.predicted.robot_distance.size() ||
        std::abs(plan.predicted.robot_distance[r] - d) > kEps) {
      out.push_back("robot " + std::to_string(r) + ": predicted distance is not the sum of legs");
    }
  }
  if (std::abs(plan.predicted.fleet_distance - fleet) > kEps * (1.0 + fleet)) {
    out.push_back("fleet distance is not the sum of the robots'");
  }
  std::vector<char> unserved(s.goals.size(), 0);
  for (int k : plan.unserved) unserved[k] = 1;
  for (int k = 0; k < s.packages(); ++k) {
    const int want = unserved[k] ? 0 : 1;
    if (delivered[k] != want || picked[k] != want) {
      out.push_back("package " + std::to_string(k) + " is picked up " + std::to_string(picked[k]) +
                    " and delivered " + std::to_string(delivered[k]) + " times, expected " +
                    std::to_string(want));
    }
  }
  return out;
}

Scenario general_scenario(std::uint64_t seed, bool no_depot) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const auto point = [&] { return Vec2{uniform(1.0, 39.0), uniform(1.0, 39.0)}; };
  Scenario s;
  s.workspace = rectangle(40, 40);
  s.depot = {20, 20};
  s.has_depot = !no_depot;
  s.capacity = 3;
  s.speed = 1.0;
  s.service_time = 1.0;
  s.seed = seed;
  std::vector<Vec2> sources;
  for (int i = integer(2, 4); i > 0; --i) sources.push_back(point());
  const int packages = integer(6, 12);
  for (int k = 0; k < packages; ++k) {
    s.goals.push_back(point());
    // Mostly at a shared source, sometimes a point of its own.
    s.origins.push_back(integer(0, 3) == 0 ? point()
                                           : sources[integer(0, static_cast<int>(sources.size()) - 1)]);
    s.sizes.push_back(integer(1, 3));
  }
  const int robots = integer(3, 5);
  for (int m = 0; m < robots; ++m) {
    s.robots.push_back(point());
    s.ends.emplace_back(integer(0, 2) == 0 ? s.robots.back() : point());
    s.capacities.push_back(integer(3, 6));
    s.speeds.push_back(uniform(0.5, 2.0));
  }
  return s;
}

}  // namespace relayfleet::testing
