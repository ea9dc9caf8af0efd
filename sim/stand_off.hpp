#pragma once
// Where a solid robot confined to a zone stands to serve a place on or near an inner edge of its
// zone (docs/simulator.md, "Solid robots in zones"). Plans treat robots as points: a handoff
// between two zones lies on their shared edge, the only points both robots may be at. Two solid
// bodies cannot both stand there; each stands a body's depth inside its own zone instead, and the
// package passes across the edge within the service radius.

#include <vector>

#include "planner/core/scenario.hpp"
#include "sim/config.hpp"

namespace relayfleet::sim {

/// m: how deep inside its zone a solid robot's centre stands at a place on an inner edge, the
/// robot radius plus the arrival tolerance. A robot that arrived within the tolerance then has
/// its whole body inside its zone, so two robots serving one handoff from either side of a
/// shared edge stand at least two radii apart: they do not touch, and neither is pushed across.
double stand_off_depth(const SimConfig& config);

class StandOff {
 public:
  /// Stand points apply with collisions on, to robots confined to a zone; otherwise every place
  /// is its own stand point. The scenario must outlive this.
  StandOff(const Scenario& scenario, const SimConfig& config);

  /// Where `robot` drives to serve `place` (m): for a place in the robot's zone, the point
  /// nearest it that lies in the zone at least stand_off_depth from every inner edge (an edge
  /// not on the workspace boundary); when that point is farther than service_radius -
  /// arrival_tolerance from `place` (a narrow corner), the point that far towards it, so the
  /// service still counts. A place outside the zone is its own stand point: the plan's breach,
  /// which the zone watch reports.
  Vec2 point(int robot, Vec2 place) const;

  /// The part of `zone` (convex, counter-clockwise) at least `depth` m inside every edge that
  /// does not lie on the boundary of `workspace` (convex, counter-clockwise); empty when none
  /// is left. Exposed for tests.
  static std::vector<Vec2> inner_region(const std::vector<Vec2>& zone,
                                        const std::vector<Vec2>& workspace, double depth);

 private:
  const Scenario& scenario_;
  std::vector<std::vector<Vec2>> inner_;  // per zone, its inner_region; empty: no stand points
  double reach_ = 0.0;                    // m, the farthest a stand point lies from its place
  double tolerance_ = 0.0;                // m, limits::zone_tolerance: a place on the edge is in
};

}  // namespace relayfleet::sim
