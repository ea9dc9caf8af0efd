#include "planner/limits/certificate.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

#include "planner/geometry/paths.hpp"
#include "planner/geometry/vec2.hpp"
#include "planner/limits/reach.hpp"
#include "planner/limits/zones.hpp"

namespace relayfleet::limits {

double LimitCertificate::handoff_share() const {
  return packages == 0 ? 0.0 : static_cast<double>(needing_handoff.size()) / packages;
}

double RangeBudget::share() const { return needed > 0.0 ? carriable / needed : 1.0; }

namespace {

// True when every package waits at the depot: the radial argument from the depot applies.
bool all_at_depot(const Scenario& s) {
  if (!s.has_depot) return false;
  for (int k = 0; k < s.packages(); ++k) {
    if (!(s.origin_of(k) == s.depot)) return false;
  }
  return true;
}

}  // namespace

RangeBudget range_budget(const Scenario& s, const std::vector<int>& robots) {
  RangeBudget b;
  if (!all_at_depot(s)) {
    // Package k must move |o_k - g_k| while on board; a robot carries at most its capacity in
    // size units over at most its range, handoffs or not.
    for (int k = 0; k < s.packages(); ++k) {
      b.needed += s.size_of(k) * paths::travel_distance(s, s.origin_of(k), s.goals[k]);
    }
    for (int m : robots) {
      assert(s.range_of(m) < kUnlimited);
      b.carriable += s.capacity_of(m) * s.range_of(m);
    }
    return b;
  }
  double reach = 0.0;  // R, m
  for (int k = 0; k < s.packages(); ++k) {
    const double d = paths::travel_distance(s, s.goals[k], s.depot);
    b.needed += s.size_of(k) * d;
    reach = std::max(reach, d);
  }
  for (int m : robots) {
    assert(s.range_of(m) < kUnlimited);
    b.carriable +=
        0.5 * s.capacity_of(m) *
        (s.range_of(m) + reach - std::min(paths::travel_distance(s, s.robots[m], s.depot), reach));
  }
  return b;
}

LimitCertificate certify_limits(const Scenario& scenario, int listed_reasons) {
  LimitCertificate c;
  c.packages = scenario.packages();
  const std::vector<PackageReach> reach = direct_reach(scenario);
  c.needing_handoff = packages_needing_handoff(reach);
  for (int k : c.needing_handoff) {
    if (static_cast<int>(c.reasons.size()) >= listed_reasons) break;
    c.reasons.push_back(reach[k].reason);
  }
  c.zone_problems = zone_infeasibility(scenario);
  c.has_range = !scenario.range.empty();
  if (c.has_range) {
    std::vector<int> fleet(scenario.robots.size());
    std::iota(fleet.begin(), fleet.end(), 0);
    c.range_budget = range_budget(scenario, fleet);
  }
  return c;
}

}  // namespace relayfleet::limits
