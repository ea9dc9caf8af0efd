#include "planner/io/bounds_json.hpp"

#include "planner/io/json_write.hpp"

namespace relayfleet::io {

std::string bounds_to_json(const bounds::LowerBounds& b, const limits::LimitCertificate* limits) {
  Json j;
  j["steiner"] = b.steiner;
  j["capacity"] = b.capacity;
  j["radial"] = b.radial;
  j["lower_bound"] = b.lower_bound;
  j["emst"] = b.emst;
  if (b.general) {
    j["drives"] = b.drives;
    j["package"] = b.package;
    j["stops"] = b.stops;
  }
  if (limits != nullptr) {
    j["direct_reach"] = {{"packages", limits->packages},
                         {"needing_handoff", limits->needing_handoff.size()},
                         {"share", limits->handoff_share()},
                         {"ids", limits->needing_handoff},
                         {"reasons", limits->reasons}};
    j["zone_infeasibility"] = limits->zone_problems;
    if (limits->has_range) {
      j["range_budget"] = {{"needed", limits->range_budget.needed},
                           {"carriable", limits->range_budget.carriable},
                           {"share", limits->range_budget.share()}};
    }
  }
  return to_json_text(j);
}

}  // namespace relayfleet::io
