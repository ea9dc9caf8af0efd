#include "render/handoffs.hpp"

#include <algorithm>
#include <numeric>

namespace relayfleet::render {

namespace {

// Event indices of the log in order of `key`, ties in log order.
template <typename Key>
std::vector<std::size_t> ordered_events(const sim::SimLog& log, Key key) {
  std::vector<std::size_t> order(log.events.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key(log.events[a]) < key(log.events[b]);
  });
  return order;
}

// A relay, or (relay -1) where package k waits from time 0: its origin, else the depot.
ChainStop place_stop(const Scenario& scenario, const Plan& plan, int relay, int k, double t) {
  if (relay >= 0) return {StopKind::kRelay, relay, plan.relays[relay], t};
  return {StopKind::kOrigin, -1, scenario.origin_of(k), t};
}

}  // namespace

std::vector<int> relay_points(const std::vector<Vec2>& relays) {
  const std::size_t n = relays.size();
  std::vector<int> point(n, -1);
  for (std::size_t r = 0; r < n; ++r) {
    if (point[r] >= 0) continue;
    const Vec2 c = relays[r];
    for (std::size_t q = r; q < n; ++q) {
      if (point[q] < 0 && distance(relays[q], c) <= 1e-9 * (1.0 + norm(c))) {
        point[q] = static_cast<int>(r);
      }
    }
  }
  return point;
}

std::vector<HandoffEvent> extract_handoffs(const Plan& plan, const sim::SimLog& log) {
  const std::vector<int> point = relay_points(plan.relays);
  std::vector<HandoffEvent> out;
  for (std::size_t i = 0; i < log.events.size(); ++i) {
    const sim::SimEvent& e = log.events[i];
    const bool deposit = e.kind == "deposit";
    if ((!deposit && e.kind != "pickup") || e.relay < 0 || e.packages.empty()) continue;
    out.push_back({.kind = deposit ? HandoffKind::kDeposit : HandoffKind::kPickup,
                   .robot = e.robot,
                   .relay = e.relay,
                   .point = point[e.relay],
                   .packages = e.packages,
                   .t_start = e.t_start,
                   .t = e.t,
                   .event = static_cast<int>(i)});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const HandoffEvent& a, const HandoffEvent& b) { return a.at() < b.at(); });
  return out;
}

std::vector<int> relay_throughput(const Plan& plan, const std::vector<HandoffEvent>& handoffs) {
  const std::vector<int> point = relay_points(plan.relays);
  std::vector<int> at_point(plan.relays.size(), 0);
  for (const HandoffEvent& h : handoffs) {
    if (h.kind == HandoffKind::kDeposit) at_point[h.point] += static_cast<int>(h.packages.size());
  }
  std::vector<int> out(plan.relays.size(), 0);
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at_point[point[r]];
  return out;
}

std::vector<PackageChain> extract_chains(const Scenario& scenario, const Plan& plan,
                                         const sim::SimLog& log) {
  std::vector<PackageChain> chains(scenario.packages());
  for (int k = 0; k < scenario.packages(); ++k) chains[k].package = k;
  std::vector<bool> open(chains.size(), false);  // the last leg has not ended yet
  for (const std::size_t i : ordered_events(log, [](const sim::SimEvent& e) { return e.t; })) {
    const sim::SimEvent& e = log.events[i];
    for (const int k : e.packages) {
      std::vector<ChainLeg>& legs = chains[k].legs;
      if (e.kind == "pickup") {
        const ChainStop from = place_stop(scenario, plan, e.relay, k, e.t_start);
        // A pickup while the package is on board (a log the simulator would not write): the
        // open leg ends where the new one starts.
        if (open[k]) legs.back().to = from;
        legs.push_back({e.robot, from, {}});
        open[k] = true;
      } else if ((e.kind == "deposit" || e.kind == "deliver") && open[k] &&
                 legs.back().robot == e.robot) {
        legs.back().to = e.kind == "deliver"
                             ? ChainStop{StopKind::kGoal, -1, scenario.goals[k], e.t}
                             : place_stop(scenario, plan, e.relay, k, e.t);
        open[k] = false;
      }
    }
  }
  // Packages still on board when the log ends: the leg ends at the carrier's last pose.
  for (std::size_t k = 0; k < chains.size(); ++k) {
    if (!open[k]) continue;
    ChainLeg& leg = chains[k].legs.back();
    const bool posed = !log.poses.empty();
    leg.to = {StopKind::kOnBoard, -1, posed ? log.poses.back().pos[leg.robot] : leg.from.pos,
              posed ? log.poses.back().t : leg.from.t};
  }
  return chains;
}

int pick_chain(const std::vector<PackageChain>& chains) {
  int best = -1;
  std::size_t most = 1;  // a chain of one leg has no handoff
  for (std::size_t k = 0; k < chains.size(); ++k) {
    if (chains[k].legs.size() > most) {
      most = chains[k].legs.size();
      best = static_cast<int>(k);
    }
  }
  return best;
}

namespace {

std::string chain_heading(const PackageChain& chain) {
  const std::size_t n = chain.legs.size();
  std::string text = "package " + std::to_string(chain.package) + ": " + std::to_string(n) +
                     (n == 1 ? " leg" : " legs");
  if (n > 0 && !chain.delivered()) text += ", not delivered";
  return text;
}

}  // namespace

std::vector<std::string> chain_caption(const PackageChain& chain, std::size_t max_chars) {
  std::vector<std::string> lines = {chain_heading(chain)};
  if (chain.legs.empty()) return lines;
  std::string line = chain.legs.size() == 1 ? "robot" : "robots";
  for (std::size_t i = 0; i < chain.legs.size(); ++i) {
    const std::string id = std::to_string(chain.legs[i].robot);
    const std::string piece = i == 0 ? " " + id : " -> " + id;
    if (i > 0 && line.size() + piece.size() > max_chars) {
      lines.push_back(line);
      line = piece.substr(1);  // the next line starts with the arrow
      continue;
    }
    line += piece;
  }
  lines.push_back(line);
  return lines;
}

std::string describe_chain(const PackageChain& chain) {
  const std::size_t n = chain.legs.size();
  std::string text = "package " + std::to_string(chain.package) + ": " + std::to_string(n) +
                     (n == 1 ? " leg" : " legs");
  for (std::size_t i = 0; i < n; ++i) {
    const char* sep = i > 0 ? " -> " : n == 1 ? ", robot " : ", robots ";
    text += sep + std::to_string(chain.legs[i].robot);
  }
  if (n > 0 && !chain.delivered()) text += ", not delivered";
  return text;
}

}  // namespace relayfleet::render
