#pragma once
// What a method returns: per-robot timelines with predictions (docs/design.md §3.7–3.8, plan keys in §8).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/param_value.hpp"
#include "planner/geometry/vec2.hpp"

namespace relayfleet {

enum class ActionKind { kTravel, kPickup, kDeposit, kDeliver, kWait };

/// "travel", "pickup", "deposit", "deliver", "wait".
const char* to_string(ActionKind kind);
/// Inverse of to_string; false when `name` is not an action kind.
bool parse_action_kind(const std::string& name, ActionKind* kind);

/// One step of a robot's timeline. A travel moves to `to`; every other action happens at `to`,
/// which is the robot's position at that moment.
struct Action {
  ActionKind kind = ActionKind::kTravel;
  Vec2 to;                    // m
  std::vector<int> packages;  // package ids picked up, deposited or delivered; for wait, awaited
  int relay = -1;             // relay id for deposit/pickup/wait at a relay, -1 = the depot or none
  double t_start = 0.0;       // s, predicted
  double t_end = 0.0;         // s, predicted
};

/// An action with no times set yet (schedule::retime sets them).
Action make_action(ActionKind kind, Vec2 to, std::vector<int> packages = {}, int relay = -1);

struct Timeline {
  int robot = -1;
  std::vector<Action> actions;
};

/// A trunk edge between two graph nodes, with its flow (docs/design.md §3.5–3.6). Node ids: 0 is
/// the depot, 1..N are goals 0..N-1, N+1+r is relay r.
struct TrunkEdge {
  int from = -1;
  int to = -1;
  int flow = 0;  // packages crossing the edge from `from` towards `to`
};

struct Predictions {
  double fleet_distance = 0.0;          // m, sum of robot_distance
  double makespan = 0.0;                // s, end of the last delivery
  double packages_per_km = 0.0;         // delivered packages per km of fleet travel
  int handoffs = 0;                     // relay deposits
  std::vector<double> robot_distance;   // m, per robot
  std::vector<double> robot_finish;     // s, end of each robot's last action
};

/// kUnsupported: the method does not plan a feature the scenario uses (docs/design.md §1); the
/// plan then holds no action and its reason names the feature and its first use.
enum class PlanStatus { kOk, kInfeasible, kTimeout, kUnsupported };
const char* to_string(PlanStatus status);
bool parse_plan_status(const std::string& name, PlanStatus* status);

/// What a plan's `reason` is about, a closed set so that a batch can count its runs that are not
/// ok by cause (docs/formats.md, "Reason kinds"): a robot's range, the deadline, the zones (a goal
/// no robot's zone reaches from the depot, or a handoff between zones that cannot be made), the
/// cvrp method's max_makespan, or the method itself (it left out a package a robot could still
/// deliver within every limit). kNone while the plan is ok, and for an unsupported plan (its
/// status says what the reason is about).
enum class ReasonKind { kNone, kRange, kDeadline, kZone, kMakespan, kMethod };
/// "range", "deadline", "zone", "makespan", "method"; "" for kNone.
const char* to_string(ReasonKind kind);
/// Inverse of to_string ("" gives kNone); false when `name` is not a reason kind.
bool parse_reason_kind(const std::string& name, ReasonKind* kind);

/// Which scenario a plan was made for (docs/formats.md, "Provenance"). Set by whoever plans a
/// scenario it read or sampled (the command line, the study pipeline), never by a method: the
/// hash is of the scenario's JSON, which only the I/O layer writes (planner/io/hashes.hpp).
struct PlanSource {
  std::uint64_t scenario_hash = 0;  // FNV-1a of the scenario JSON; 0 = not recorded (older plans)
  std::string world_file;           // the world YAML the scenario was sampled from; "" = none
  std::uint64_t world_seed = 0;     // the seed it was sampled with (with world_file only)
};

/// What a method was allowed and why it stopped (docs/budgets.md).
struct PlanBudget {
  double time_limit = 0.0;  // s of planning wall time the method had, 0 = none
  std::string stopped;      // "converged", "time_limit" or "complete" (no search); "" = unknown
};

struct Plan {
  std::string method;
  ParamList params;                 // resolved parameters, in declaration order
  PlanStatus status = PlanStatus::kOk;
  std::string reason;               // why the status is not ok: package, robot and amount
  ReasonKind reason_kind = ReasonKind::kNone;  // what the reason is about, set with it
  std::vector<int> unserved;        // packages the plan does not deliver (infeasible plans), increasing
  std::vector<Timeline> timelines;  // one per robot, timelines[m].robot == m
  std::vector<Vec2> relays;         // relay positions by relay id, m
  std::vector<TrunkEdge> trunk;
  std::vector<Vec2> generators;     // Voronoi generators of the cells, m (relay methods only)
  std::vector<int> cell_robot;      // robot serving the cell of generator c (relay methods only)
  Predictions predicted;
  PlanBudget budget;
  double planner_seconds = 0.0;     // s, wall clock; with budget.stopped "time_limit" the plan
                                    // itself depends on machine speed too
  PlanSource source;                // the scenario it was made for
};

}  // namespace relayfleet
