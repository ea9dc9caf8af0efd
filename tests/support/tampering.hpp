#pragma once
// The catalog of tampered plans (docs/simulator.md, "Plans that lie"): corruptions of valid
// plans, each with the violation kind the validator and the simulator must report for it.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/plan.hpp"
#include "planner/core/scenario.hpp"

namespace relayfleet::testing {

/// What a corruption needs in the plan or scenario it is applied to.
/// kGeneral: a scenario of the general form (origins, sizes, robot speeds, ends, transfer
/// points); each such corruption applies only where the scenario uses what it lies about.
enum class TamperNeeds { kAny, kRelays, kZones, kRanges, kDeadline, kGeneral };

/// One kind of corruption of a valid plan.
struct Tampering {
  std::string name;         // short code, e.g. "teleport"
  std::string description;  // what the corruption does, one line
  TamperNeeds needs = TamperNeeds::kAny;
  std::string validator_kind;  // the violation kind check::validate_plan must report
  std::string sim_kind;        // the violation kind sim::simulate must report
  /// The tampered plan, or nullopt when the plan lacks what the corruption changes (no relay
  /// pickup, no robot with two trips, ...). Predictions are recomputed from the tampered
  /// timelines, as a liar would, so that only the corruption itself is wrong.
  std::function<std::optional<Plan>(const Scenario&, const Plan&)> apply;
};

/// Every corruption, in the order of docs/simulator.md.
const std::vector<Tampering>& tamperings();

/// The corruptions about the general form (tests/support/tampering_general.cpp), the last of
/// tamperings().
std::vector<Tampering> general_form_tamperings();

/// "any", "relays", "zones", "ranges", "deadline", "general".
const char* to_string(TamperNeeds needs);

}  // namespace relayfleet::testing
