#include "planner/core/plan.hpp"

#include <array>

namespace relayfleet {
namespace {

constexpr std::array<std::pair<ActionKind, const char*>, 5> kActionNames = {{
    {ActionKind::kTravel, "travel"},
    {ActionKind::kPickup, "pickup"},
    {ActionKind::kDeposit, "deposit"},
    {ActionKind::kDeliver, "deliver"},
    {ActionKind::kWait, "wait"},
}};

constexpr std::array<std::pair<PlanStatus, const char*>, 4> kStatusNames = {{
    {PlanStatus::kOk, "ok"},
    {PlanStatus::kInfeasible, "infeasible"},
    {PlanStatus::kTimeout, "timeout"},
    {PlanStatus::kUnsupported, "unsupported"},
}};

constexpr std::array<std::pair<ReasonKind, const char*>, 6> kReasonKindNames = {{
    {ReasonKind::kNone, ""},
    {ReasonKind::kRange, "range"},
    {ReasonKind::kDeadline, "deadline"},
    {ReasonKind::kZone, "zone"},
    {ReasonKind::kMakespan, "makespan"},
    {ReasonKind::kMethod, "method"},
}};

template <typename Enum, std::size_t N>
const char* name_of(const std::array<std::pair<Enum, const char*>, N>& names, Enum value) {
  for (const auto& [e, name] : names) {
    if (e == value) return name;
  }
  return "?";
}

template <typename Enum, std::size_t N>
bool value_of(const std::array<std::pair<Enum, const char*>, N>& names, const std::string& name,
              Enum* value) {
  for (const auto& [e, n] : names) {
    if (name == n) {
      *value = e;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* to_string(ActionKind kind) { return name_of(kActionNames, kind); }
bool parse_action_kind(const std::string& name, ActionKind* kind) {
  return value_of(kActionNames, name, kind);
}
const char* to_string(PlanStatus status) { return name_of(kStatusNames, status); }
bool parse_plan_status(const std::string& name, PlanStatus* status) {
  return value_of(kStatusNames, name, status);
}

const char* to_string(ReasonKind kind) { return name_of(kReasonKindNames, kind); }
bool parse_reason_kind(const std::string& name, ReasonKind* kind) {
  return value_of(kReasonKindNames, name, kind);
}

Action make_action(ActionKind kind, Vec2 to, std::vector<int> packages, int relay) {
  Action a;
  a.kind = kind;
  a.to = to;
  a.packages = std::move(packages);
  a.relay = relay;
  return a;
}

}  // namespace relayfleet
