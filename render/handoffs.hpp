#pragma once
// The handoffs of a logged run (docs/renderer.md): the deposits and pickups at relays over time,
// and each package's chain of legs from its origin (the depot, unless it has one) through handoff points to its goal. Plain data
// derived from a SimLog and its Plan, GL-free; the scene builder draws it. Works for any number
// of handoff points, of legs per package and of robots sharing a point.

#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"
#include "sim/log.hpp"

namespace relayfleet::render {

enum class HandoffKind { kDeposit, kPickup };

/// One deposit or pickup at a relay (a handoff point), as the log recorded it.
struct HandoffEvent {
  HandoffKind kind = HandoffKind::kDeposit;
  int robot = -1;
  int relay = -1;             // relay id in Plan::relays
  int point = -1;             // the relay naming its point's marker (relay_points)
  std::vector<int> packages;  // packages moved
  double t_start = 0.0;       // s, the service starts
  double t = 0.0;             // s, the service ends
  int event = -1;             // index into SimLog::events

  /// s, when the packages change hands on the map: a deposit's packages wait from the end of
  /// its service, a pickup takes them at its start (as the relay counts do).
  double at() const { return kind == HandoffKind::kDeposit ? t : t_start; }
};

/// Per relay: the lowest id of the relays at the same point (within 1e-9 of its size), which
/// names the point's one marker. Relays at a Voronoi vertex are distinct nodes but one place.
std::vector<int> relay_points(const std::vector<Vec2>& relays);

/// The log's deposits and pickups at relays (relay >= 0, at least one package moved), ordered
/// by at(), ties in log order. Precondition: check_log_matches(scenario, plan, log) passed.
std::vector<HandoffEvent> extract_handoffs(const Plan& plan, const sim::SimLog& log);

/// Per relay: the packages deposited at its point over the whole run (the same number for every
/// relay of one point).
std::vector<int> relay_throughput(const Plan& plan, const std::vector<HandoffEvent>& handoffs);

/// Where a leg starts or ends.
enum class StopKind {
  kOrigin,  // where the package waits from time 0: its origin, else the depot
  kRelay,
  kGoal,
  kOnBoard,  // the package is still on the robot when the log ends (its last pose)
};

struct ChainStop {
  StopKind kind = StopKind::kOrigin;
  int relay = -1;  // for kRelay
  Vec2 pos;        // m
  double t = 0.0;  // s: a pickup's start where a leg starts, a deposit's or delivery's end
};

/// One robot carrying one package from a pickup to the next deposit or delivery.
struct ChainLeg {
  int robot = -1;
  ChainStop from;
  ChainStop to;
};

struct PackageChain {
  int package = -1;
  std::vector<ChainLeg> legs;  // in time order; empty for a package never picked up
  bool delivered() const { return !legs.empty() && legs.back().to.kind == StopKind::kGoal; }
};

/// Every package's chain (index = package id) from the log's pickups, deposits and deliveries,
/// taken in order of their end times. Positions: the packages' origins (or the depot) and goals, the plan's
/// relays, the carrier's last pose for a leg still open at the end.
/// Precondition: check_log_matches(scenario, plan, log) passed.
std::vector<PackageChain> extract_chains(const Scenario& scenario, const Plan& plan,
                                         const sim::SimLog& log);

/// The chain the still highlights: the most legs, ties to the lowest package id; -1 when no
/// package changes robots (every chain has fewer than two legs).
int pick_chain(const std::vector<PackageChain>& chains);

/// "package 17: 3 legs, robots 2 -> 5 -> 9", with ", not delivered" for an unfinished chain.
std::string describe_chain(const PackageChain& chain);

/// describe_chain as lines of at most max_chars (a longer robot id stands alone): "package 17:
/// 3 legs" first, then the robots, broken before an arrow.
std::vector<std::string> chain_caption(const PackageChain& chain, std::size_t max_chars);

}  // namespace relayfleet::render
