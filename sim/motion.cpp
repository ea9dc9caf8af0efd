#include "sim/motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace relayfleet::sim {
namespace {

// Local avoidance shape, in robot radii.
constexpr double kLookAhead = 8.0;      // robots farther than this are ignored
constexpr double kClearance = 2.3;      // lateral offset below which a robot ahead is in the way
constexpr double kFinalApproach = 2.0;  // no steering this close to the waypoint
constexpr double kMaxSteer = 2.0;       // tan of the largest swerve (about 63 degrees)
constexpr double kMinYield = 0.25;      // a yielding robot keeps at least this share of its speed
// Exact control may exceed the speed by this factor to absorb float rounding of positions.
constexpr double kSpeedMargin = 1.01;

}  // namespace

TravelStep track_leg(const Leg& leg, Vec2 p, double t0, double dt, double speed, double carry) {
  assert(dt > 0.0 && speed > 0.0 && carry >= 0.0);
  TravelStep out;
  out.carry = carry;
  const double length = fast_distance(leg.to, leg.from);
  out.land_time = leg.begin + length / speed;
  const double progress = std::clamp(speed * (t0 + dt - leg.begin), 0.0, length);
  out.lands = progress >= length;
  const Vec2 target = out.lands ? leg.to : lerp(leg.from, leg.to, progress / length);
  out.velocity = (1.0 / dt) * (target - p);
  const double cap = carry > 0.0 ? kSpeedMargin * speed * (dt + carry) / dt : kSpeedMargin * speed;
  if (const double v = std::sqrt(dot(out.velocity, out.velocity)); v > cap) {
    out.velocity = (cap / v) * out.velocity;
    out.lands = false;
  }
  return out;
}

TravelStep plan_travel_step(Vec2 p, Vec2 to, Vec2 previous_velocity, double t0, double start,
                            double dt, const TravelLimits& limits) {
  assert(dt > 0.0 && limits.speed > 0.0);
  TravelStep out;
  const Vec2 d = to - p;
  const double remaining = fast_distance(to, p);
  if (remaining == 0.0) {
    out.lands = true;
    out.land_time = std::max(t0, start);
    return out;
  }
  const Vec2 dir = (1.0 / remaining) * d;
  const double budget = std::clamp(t0 + dt - start, 0.0, dt);  // s of motion this step
  if (limits.max_acceleration <= 0.0) {
    const double reach = limits.speed * budget;
    const double s = std::min(reach, remaining);
    out.velocity = (s / dt) * dir;
    out.lands = remaining <= reach;
    out.land_time = std::max(t0, start) + remaining / limits.speed;
    return out;
  }
  // Top speed, then braking: at speed u the robot needs u^2 / (2a) to stop.
  const double a = limits.max_acceleration;
  double want =
      std::min({limits.speed * budget / dt, std::sqrt(2.0 * a * remaining), remaining / dt});
  Vec2 v = want * dir;
  const Vec2 change = v - previous_velocity;
  const double max_change = a * dt;
  if (const double c = norm(change); c > max_change) {
    v = previous_velocity + (max_change / c) * change;
  }
  out.velocity = v;
  out.lands = false;  // arrival is noticed at the end of the step
  return out;
}

double avoidance_reach(double radius) { return kLookAhead * radius; }

Vec2 avoid_robots(int self, Vec2 p, Vec2 desired, double remaining, const std::vector<int>& nearby,
                  const std::vector<Vec2>& positions, const std::vector<Vec2>& velocities,
                  double radius) {
  const double speed = std::sqrt(dot(desired, desired));
  if (speed < 1e-9 || remaining < kFinalApproach * radius) return desired;
  const Vec2 u = (1.0 / speed) * desired;
  const Vec2 right{u.y, -u.x};
  const double look = kLookAhead * radius;
  const double clear = kClearance * radius;
  double steer = 0.0;
  double slow = 1.0;
  for (const int j : nearby) {
    if (j == self) continue;
    const Vec2 rel = positions[j] - p;
    const double d2 = dot(rel, rel);
    if (d2 > look * look) continue;
    const double ahead = dot(rel, u);
    if (ahead <= 0.0 || ahead > remaining + radius) continue;
    const double lateral = dot(rel, right);
    if (std::abs(lateral) >= clear) continue;
    const double closeness = 1.0 - std::sqrt(d2) / look;
    // Pass on the free side, preferring the right (so two robots meeting head on both swerve
    // right and pass each other).
    const double side = lateral > 0.5 * clear ? -1.0 : 1.0;
    steer += side * closeness * (1.0 - std::abs(lateral) / clear) * kMaxSteer;
    const bool oncoming = dot(velocities[j], u) < -0.05 * speed;
    if (oncoming && self > j) {
      slow = std::min(slow, kMinYield + (1.0 - kMinYield) * (1.0 - closeness));
    }
  }
  if (steer == 0.0 && slow == 1.0) return desired;  // nobody in the way
  steer = std::clamp(steer, -kMaxSteer, kMaxSteer);
  const Vec2 turned = u + steer * right;
  return (speed * slow / std::sqrt(dot(turned, turned))) * turned;
}

}  // namespace relayfleet::sim
