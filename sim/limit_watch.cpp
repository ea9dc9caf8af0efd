#include "sim/limit_watch.hpp"

#include <cmath>
#include <cstdio>

#include "planner/limits/zones.hpp"
#include "sim/motion.hpp"
#include "sim/text.hpp"

namespace relayfleet::sim {
namespace {

std::string point_text(Vec2 p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

// " during action 3 (travel to (x, y))", or "" without an action.
std::string action_text(int action, const Action* a) {
  if (a == nullptr) return "";
  std::string out = " during action " + std::to_string(action) + " (" + to_string(a->kind);
  out += a->kind == ActionKind::kTravel ? " to " : " at ";
  return out + point_text(a->to) + ")";
}

// Millimetres matter next to a 1 cm tolerance.
std::string metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string load_text(const std::vector<int>& load) {
  return load.empty() ? "nothing on board" : "package(s) " + format_ids(load) + " on board";
}

}  // namespace

bool clamp_to_range(double left, double dt, Vec2* velocity) {
  const double step = dt * std::sqrt(dot(*velocity, *velocity));
  if (step <= left) return false;
  *velocity = left > 0.0 ? (left / step) * *velocity : Vec2{};
  return true;
}

LimitWatch::LimitWatch(const Scenario& scenario, double zone_tolerance)
    : scenario_(scenario),
      tolerance_(zone_tolerance),
      outside_(static_cast<std::size_t>(scenario.fleet_size()), 0) {}

double LimitWatch::range_left(int robot, double odometry) const {
  return scenario_.range_of(robot) - odometry;
}

bool LimitWatch::leaves_zone(int robot, Vec2 p, double* excess) {
  const int zone = scenario_.zone_of_robot(robot);
  if (zone < 0) return false;
  *excess = limits::zone_excess(scenario_.zones[zone], p);
  const bool out = *excess > tolerance_;
  const bool left = out && outside_[robot] == 0;
  outside_[robot] = out ? 1 : 0;
  return left;
}

std::string LimitWatch::exhausted_message(int robot, Vec2 at, double t, int action,
                                          const Action* travel,
                                          const std::vector<int>& load) const {
  return "robot " + std::to_string(robot) + " used up its range of " +
         format_number(scenario_.range_of(robot)) + " m and stopped at " + point_text(at) +
         " at t = " + format_number(t) + " s" + action_text(action, travel) +
         "; its remaining actions are abandoned, " + load_text(load);
}

std::string LimitWatch::zone_message(int robot, Vec2 at, double t, double excess, int action,
                                     const Action* current, const std::vector<int>& load) const {
  return "robot " + std::to_string(robot) + " left its zone " +
         std::to_string(scenario_.zone_of_robot(robot)) + " at t = " + format_number(t) + " s" +
         action_text(action, current) + ": at " + point_text(at) + ", " + metres(excess) +
         " m outside (tolerance " + metres(tolerance_) + " m), " + load_text(load);
}

}  // namespace relayfleet::sim
