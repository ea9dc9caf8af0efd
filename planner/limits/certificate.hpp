#pragma once
// What the operating limits alone prove about a scenario, before any planning
// (docs/design.md §9, docs/bounds.md "Under operating limits"): the packages no direct plan can
// deliver and the zones no method can serve.

#include <string>
#include <vector>

#include "planner/core/scenario.hpp"

namespace relayfleet::limits {

inline constexpr int kListedReasons = 5;  // direct-reach reasons kept in a certificate

/// What a set of robots can carry within their ranges (docs/bounds.md, "Under operating limits").
/// With every package at the depot, the radial argument; with origins, a weaker one (below).
struct RangeBudget {
  double needed = 0.0;     // m, sum_k w_k |S - g_k| (w_k: size): how far the packages must move
                           // away from S; with origins sum_k w_k |o_k - g_k|
  double carriable = 0.0;  // m, sum_m C_m (B_m + R - min(|p_m - S|, R)) / 2 over the robots;
                           // with origins sum_m C_m B_m
  /// carriable / needed (1 without packages): below 1, these robots cannot deliver every
  /// package by any plan, with or without handoffs.
  double share() const;
};

struct LimitCertificate {
  int packages = 0;
  std::vector<int> needing_handoff;        // packages failing the direct-reach test, increasing
  std::vector<std::string> reasons;        // direct-reach reasons of the first of them
  std::vector<std::string> zone_problems;  // zone_infeasibility: no method can serve these
  bool has_range = false;                  // the scenario limits range; then range_budget is set
  RangeBudget range_budget;                // of the whole fleet
  /// Share of the packages needing a handoff, in [0, 1]; 0 without packages.
  double handoff_share() const;
};

/// The range budget of `robots` (indices into the scenario's robots; every robot's range must
/// be finite): R = max_k |S - g_k|, and robot m can raise the packages' capped distance from S
/// (weighted by size) by at most C_m (B_m + R - min(|p_m - S|, R)) / 2, the radial bound's
/// argument read backwards. When some package has an origin away from the depot (or there is no
/// depot), the distance between origin and goal, weighted by size, shrinks by at most C_m per
/// metre robot m drives, loaded or not: the budget is C_m B_m. Either way valid with handoffs and
/// robot ends (an end only adds driving).
RangeBudget range_budget(const Scenario& scenario, const std::vector<int>& robots);

/// Runs direct_reach and zone_infeasibility on `scenario`, keeping at most `listed_reasons`
/// direct-reach reasons, and the fleet's range budget when robots have ranges.
LimitCertificate certify_limits(const Scenario& scenario, int listed_reasons = kListedReasons);

}  // namespace relayfleet::limits
