#pragma once
// Lower bounds as JSON (docs/design.md §8 bound keys), with the limits' certificate when the
// scenario has limits (docs/bounds.md, "Under operating limits").

#include <string>

#include "planner/bounds/lower_bound.hpp"
#include "planner/limits/certificate.hpp"

namespace relayfleet::io {

/// `steiner`, `capacity`, `radial`, `lower_bound`, `emst`; then, when `limits` is given,
/// `direct_reach` {packages, needing_handoff, share, ids, reasons}, `zone_infeasibility` and,
/// with ranges, `range_budget` {needed, carriable, share}.
std::string bounds_to_json(const bounds::LowerBounds& b,
                           const limits::LimitCertificate* limits = nullptr);

}  // namespace relayfleet::io
