#include "sim/limit_watch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/limits/zones.hpp"
#include "sim/motion.hpp"
#include "sim/text.hpp"

namespace relayfleet::sim {
namespace {

// Millimetres matter next to a 1 cm tolerance.
std::string metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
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

double LimitWatch::zone_exit_along(int robot, Vec2 from, Vec2 dir, double length,
                                   double* end_excess) const {
  *end_excess = 0.0;
  const int zone = scenario_.zone_of_robot(robot);
  if (zone < 0 || length <= 0.0) return -1.0;
  const std::vector<Vec2>& poly = scenario_.zones[zone].polygon;
  // Outside an edge by g(s) = g0 + slope * s at s m along the line (zone_excess is the largest
  // of these, so the stretch within the tolerance is the interval where every one is).
  double lo = 0.0;
  double hi = length;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.size()];
    const double len = distance(a, b);
    if (len <= 0.0) continue;
    const double g0 = -cross(b - a, from - a) / len;
    const double slope = -cross(b - a, dir) / len;
    if (slope > 0.0) {
      hi = std::min(hi, (tolerance_ - g0) / slope);
    } else if (slope < 0.0) {
      lo = std::max(lo, (tolerance_ - g0) / slope);
    } else if (g0 > tolerance_) {
      hi = -1.0;
    }
  }
  *end_excess = limits::zone_excess(scenario_.zones[zone], from + length * dir);
  if (lo > hi || hi >= length) return -1.0;  // outside all along, or inside to the end
  return std::max(hi, 0.0);
}

Vec2 LimitWatch::keep_swerve_in_zone(int robot, Vec2 p, Vec2 planned, Vec2 steered,
                                     double dt) const {
  const int zone = scenario_.zone_of_robot(robot);
  if (zone < 0) return steered;
  const std::vector<Vec2>& poly = scenario_.zones[zone].polygon;
  const Vec2 a_end = p + dt * planned;
  const Vec2 b_end = p + dt * steered;
  const double bound = limits::zone_excess(scenario_.zones[zone], a_end);
  // Outside edge i by g_i(l) = ga + l (gb - ga) at the swerve share l: the largest l in [0, 1]
  // that keeps every g_i within the planned step's excess.
  double share = 1.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 u = poly[i];
    const Vec2 w = poly[(i + 1) % poly.size()];
    const double len = distance(u, w);
    if (len <= 0.0) continue;
    const double ga = -cross(u, w, a_end) / len;
    const double gb = -cross(u, w, b_end) / len;
    if (gb > bound && gb > ga) share = std::min(share, std::max(0.0, (bound - ga) / (gb - ga)));
  }
  return share >= 1.0 ? steered : planned + share * (steered - planned);
}

std::string LimitWatch::exhausted_message(int robot, Vec2 at, double t, int action,
                                          const Action* travel,
                                          const std::vector<int>& load) const {
  return "robot " + std::to_string(robot) + " used up its range of " +
         format_number(scenario_.range_of(robot)) + " m and stopped at " + point_text(at) +
         " at t = " + format_number(t) + " s" + action_text(action, travel) +
         "; its remaining actions are abandoned, " + load_text(load);
}

std::string LimitWatch::zone_left_text(int robot, double t, int action,
                                       const Action* current) const {
  return "robot " + std::to_string(robot) + " left its zone " +
         std::to_string(scenario_.zone_of_robot(robot)) + " at t = " + format_number(t) + " s" +
         action_text(action, current);
}

std::string LimitWatch::zone_message(int robot, Vec2 at, double t, double excess, int action,
                                     const Action* current, const std::vector<int>& load) const {
  return zone_left_text(robot, t, action, current) + ": at " + point_text(at) + ", " +
         metres(excess) + " m outside (tolerance " + metres(tolerance_) + " m), " + load_text(load);
}

std::string LimitWatch::zone_crossing_message(int robot, Vec2 at, double t, double excess,
                                              int action, const Action* current,
                                              const std::vector<int>& load) const {
  return zone_left_text(robot, t, action, current) +
         ": it crosses the zone's edge (plus the tolerance of " + metres(tolerance_) + " m) at " +
         point_text(at) + " on a leg that ends " + metres(excess) + " m outside, " +
         load_text(load);
}

}  // namespace relayfleet::sim
