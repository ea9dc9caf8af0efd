// Scenario sampling from a world (docs/design.md §2). The procedure, draw by draw, is specified in
// docs/worlds.md so that it can be reproduced elsewhere; keep the two in step.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"
#include "planner/world/world.hpp"

namespace relayfleet::world {
namespace {

// Draws allowed for one point (or one cluster centre) before sampling gives up. A convex
// workspace accepts at least half of its bounding box only when it is a triangle or fatter,
// so this bound is only reached by a distribution that barely overlaps the workspace.
constexpr int kMaxDrawsPerPoint = 100000;

struct Region {
  std::vector<Vec2> ccw;  // workspace, counter-clockwise
  geometry::Box box;      // its bounding box
};

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

bool inside(const Region& region, Vec2 p) { return geometry::convex_contains(region.ccw, p, 0.0); }

[[noreturn]] void fail(const World& world, const std::string& key, const std::string& message) {
  InputLocation where;
  where.file = world.source;
  where.key = key;
  throw InputError(where, message);
}

// One point of the bounding box, x first, then y; rejected by the caller when outside.
Vec2 uniform_in_box(std::mt19937_64& rng, const geometry::Box& box) {
  const double x = box.lo.x + (box.hi.x - box.lo.x) * uniform01(rng);
  const double y = box.lo.y + (box.hi.y - box.lo.y) * uniform01(rng);
  return {x, y};
}

// Uniform in the workspace by rejection from its bounding box; not rounded (cluster centres).
Vec2 uniform_in_region(std::mt19937_64& rng, const Region& region, const World& world,
                       const std::string& key) {
  for (int draw = 0; draw < kMaxDrawsPerPoint; ++draw) {
    const Vec2 p = uniform_in_box(rng, region.box);
    if (inside(region, p)) return p;
  }
  fail(world, key,
       "could not draw a point inside the workspace in " + std::to_string(kMaxDrawsPerPoint) +
           " draws (is the workspace degenerate?)");
}

// One candidate point of `spec` before rounding: uniform in the bounding box, or a mixture
// draw (component index first, then a standard normal pair scaled by the spread).
Vec2 candidate(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
               const std::vector<Vec2>& centres) {
  if (spec.placement == Placement::kUniform) return uniform_in_box(rng, region.box);
  const std::size_t k =
      std::min(centres.size() - 1,
               static_cast<std::size_t>(uniform01(rng) * static_cast<double>(centres.size())));
  const Vec2 z = standard_normal2(rng);
  return centres[k] + spec.spread * z;
}

// Places spec.count distinct rounded points inside the workspace (uniform or clustered).
std::vector<Vec2> place_points(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
                               const std::vector<Vec2>& centres, const World& world,
                               const std::string& key) {
  std::vector<Vec2> points;
  points.reserve(spec.count);
  std::set<std::pair<double, double>> taken;
  for (int i = 0; i < spec.count; ++i) {
    bool placed = false;
    for (int draw = 0; draw < kMaxDrawsPerPoint && !placed; ++draw) {
      const Vec2 p = round_to_mm(candidate(rng, region, spec, centres));
      if (!inside(region, p) || !taken.insert({p.x, p.y}).second) continue;
      points.push_back(p);
      placed = true;
    }
    if (!placed) {
      std::string why = spec.placement == Placement::kClustered
                            ? "the clusters (spread " + number_text(spec.spread) +
                                  " m) lie mostly outside the workspace"
                            : "the workspace has too few distinct millimetre points";
      fail(world, key,
           "could not place point " + std::to_string(i) + " of " + std::to_string(spec.count) +
               " inside the workspace in " + std::to_string(kMaxDrawsPerPoint) + " draws: " + why);
    }
  }
  return points;
}

// Checks what sampling itself relies on; the rest is left to find_scenario_problems.
void check_spec(const World& world, const PointSpec& spec, const std::string& key) {
  // Explicit points (distinct goals, inside the workspace) are the scenario's points.
  if (spec.placement == Placement::kExplicit) return;
  if (spec.count < 0) fail(world, key + ".count", "expected an integer >= 0");
  if (spec.placement == Placement::kClustered) {
    if (spec.centres.empty() && spec.clusters < 1) {
      fail(world, key + ".clusters", "expected an integer >= 1");
    }
    if (!(spec.spread > 0.0) || !std::isfinite(spec.spread)) {
      fail(world, key + ".spread", "expected a finite number > 0 (m)");
    }
  }
}

// Cluster centres of a clustered spec: the fixed ones, or `clusters` uniform draws.
std::vector<Vec2> centres_of(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
                             const World& world, const std::string& key) {
  if (spec.placement != Placement::kClustered) return {};
  if (!spec.centres.empty()) return spec.centres;
  std::vector<Vec2> centres;
  for (int c = 0; c < spec.clusters; ++c) {
    centres.push_back(uniform_in_region(rng, region, world, key + ".clusters"));
  }
  return centres;
}

std::vector<Vec2> points_of(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
                            const World& world, const std::string& key) {
  if (spec.placement == Placement::kExplicit) return spec.positions;
  const std::vector<Vec2> centres = centres_of(rng, region, spec, world, key);
  return place_points(rng, region, spec, centres, world, key);
}

Vec2 depot_of(std::mt19937_64& rng, const Region& region, const World& world) {
  if (world.depot.placement == Placement::kExplicit) return world.depot.position;
  if (world.depot.placement != Placement::kUniform) {
    fail(world, "depot.placement", "expected explicit or uniform");
  }
  for (int draw = 0; draw < kMaxDrawsPerPoint; ++draw) {
    const Vec2 p = round_to_mm(uniform_in_box(rng, region.box));
    if (inside(region, p)) return p;
  }
  fail(world, "depot", "could not draw a depot inside the workspace");
}

// The key of `world` a scenario drawn from it owes `scenario_key` to: "goals[9]" is
// "goals.positions[9]" for explicit goals and "zones" for drawn ones (only the zones can be at
// fault for a drawn point), "depot" is "depot.position" for a fixed depot, "zones[1].polygon"
// stays itself for listed polygons and is "zones" for Voronoi or grid zones, "range[2]" is
// "range"; other keys are the same in both.
std::string world_key(const World& world, const std::string& scenario_key) {
  const std::size_t end = scenario_key.find_first_of(".[");
  const std::string top = scenario_key.substr(0, end);
  const std::string rest = end == std::string::npos ? "" : scenario_key.substr(end);
  if (top == "depot") {
    return world.depot.placement == Placement::kExplicit ? "depot.position" : "depot";
  }
  if (top == "robots" || top == "goals") {
    const PointSpec& spec = top == "robots" ? world.robots : world.goals;
    if (spec.placement == Placement::kExplicit && !rest.empty() && rest[0] == '[') {
      return top + ".positions" + rest;
    }
    // A drawn point lies inside the workspace and apart from the others; what can be wrong
    // with it is that the zones leave it uncovered.
    if (!rest.empty() && world.zones.mode != ZoneMode::kNone) return "zones";
    return top;
  }
  // Listed polygons keep their order; Voronoi and grid zones are made from one key.
  if (top == "zones") return world.zones.mode == ZoneMode::kPolygons ? scenario_key : top;
  if (top == "range") return top;
  return scenario_key;
}

}  // namespace

const char* to_string(Placement placement) {
  switch (placement) {
    case Placement::kUniform:
      return "uniform";
    case Placement::kClustered:
      return "clustered";
    case Placement::kExplicit:
      return "explicit";
  }
  return "?";
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Vec2 standard_normal2(std::mt19937_64& rng) {
  for (;;) {
    const double a = 2.0 * uniform01(rng) - 1.0;
    const double b = 2.0 * uniform01(rng) - 1.0;
    const double s = a * a + b * b;
    if (s > 0.0 && s < 1.0) {
      const double f = std::sqrt(-2.0 * std::log(s) / s);
      return {a * f, b * f};
    }
  }
}

Vec2 round_to_mm(Vec2 p) {
  return {std::round(p.x * 1000.0) / 1000.0, std::round(p.y * 1000.0) / 1000.0};
}

Scenario sample_scenario(const World& world, std::uint64_t seed) {
  if (const std::string problem = workspace_problem(world.workspace); !problem.empty()) {
    fail(world, "workspace", problem);
  }
  check_spec(world, world.robots, "robots");
  check_spec(world, world.goals, "goals");

  Region region;
  region.ccw = geometry::counter_clockwise(world.workspace);
  region.box = geometry::bounding_box(region.ccw);

  // One engine, one fixed order of draws: depot, robot centres, robots, goal centres, goals.
  std::mt19937_64 rng(seed);
  Scenario s;
  s.workspace = region.ccw;
  s.depot = depot_of(rng, region, world);
  s.robots = points_of(rng, region, world.robots, world, "robots");
  s.goals = points_of(rng, region, world.goals, world, "goals");
  s.capacity = world.capacity;
  s.speed = world.speed;
  s.service_time = world.service_time;
  s.seed = seed;
  s.world = world.name;

  // Operating limits: ranges are drawn after every point, so a world without them samples the
  // same scenario as before they existed.
  if (world.range.min < kUnlimited) {
    const double span = world.range.max - world.range.min;
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      const double b = span > 0.0 ? world.range.min + span * uniform01(rng) : world.range.min;
      s.range.push_back(span > 0.0 ? std::round(b * 1000.0) / 1000.0 : b);
    }
  }
  s.deadline = world.deadline;
  s.zone_kind = world.zones.mode == ZoneMode::kNone      ? ZoneKind::kNone
                : world.zones.mode == ZoneMode::kVoronoi ? ZoneKind::kVoronoi
                                                         : ZoneKind::kPolygons;
  s.zones = limits::resolve_zones(world.zones, s.robots, s.workspace);

  const std::vector<ScenarioProblem> problems = find_scenario_problems(s);
  if (!problems.empty()) {
    const ScenarioProblem& p = problems.front();
    const std::string key = world_key(world, p.key);
    std::string message = p.message;
    // A world key without the scenario's index (a drawn point, a Voronoi zone): name the point
    // or zone by its place in the scenario and the seed that drew it.
    if (key.find('[') == std::string::npos && p.key.find('[') != std::string::npos) {
      message = "sampled " + p.key + " (seed " + std::to_string(seed) + "): " + message;
    }
    if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more)";
    fail(world, key, message);
  }
  return s;
}

}  // namespace relayfleet::world
