// Scenario sampling from a world (docs/design.md §2). The procedure, draw by draw, is specified in
// docs/worlds.md so that it can be reproduced elsewhere; keep the two in step.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "planner/core/error.hpp"
#include "planner/core/scenario.hpp"
#include "planner/geometry/polygon.hpp"
#include "planner/limits/zones.hpp"
#include "planner/world/free_points.hpp"
#include "planner/world/shelf_faces.hpp"
#include "planner/world/world.hpp"
#include "planner/world/world_key.hpp"

namespace relayfleet::world {
namespace {

// Draws allowed for one point (or one cluster centre) before sampling gives up. A convex
// workspace accepts at least half of its bounding box only when it is a triangle or fatter,
// so this bound is only reached by a distribution that barely overlaps the workspace.
constexpr int kMaxDrawsPerPoint = 100000;

struct Region {
  std::vector<Vec2> ccw;  // workspace, counter-clockwise
  geometry::Box box;      // its bounding box
  // With obstacles or a workspace that is not convex: where a robot's centre may be.
  std::shared_ptr<const geometry::FreeSpace> free;
};

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// The acceptance test of every drawn point: inside the convex workspace, or in free space.
bool inside(const Region& region, Vec2 p) {
  if (region.free) return region.free->contains(p);
  return geometry::convex_contains(region.ccw, p, 0.0);
}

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
       "could not draw a point inside the workspace" +
           std::string(region.free ? "'s free space" : "") + " in " +
           std::to_string(kMaxDrawsPerPoint) + " draws (is the workspace degenerate?)");
}

// One of n choices (a mixture component, a pickup site, a size), uniformly from one draw.
std::size_t draw_index(std::mt19937_64& rng, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n)));
}

// One candidate point of `spec` before rounding: uniform in the bounding box, or a mixture
// draw (component index first, then a standard normal pair scaled by the spread).
Vec2 candidate(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
               const std::vector<Vec2>& centres) {
  if (spec.placement == Placement::kUniform) return uniform_in_box(rng, region.box);
  const std::size_t k = draw_index(rng, centres.size());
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
      if (region.free) why += " (or its free space is too small: obstacles cover it)";
      fail(world, key,
           "could not place point " + std::to_string(i) + " of " + std::to_string(spec.count) +
               " inside the workspace in " + std::to_string(kMaxDrawsPerPoint) + " draws: " + why);
    }
  }
  return points;
}

// Checks what sampling itself relies on; the rest is left to find_scenario_problems.
void check_spec(const World& world, const PointSpec& spec, const std::string& key) {
  // Explicit points (inside the workspace; two may coincide) are the scenario's points.
  if (spec.placement == Placement::kExplicit) return;
  if (spec.count < 0) fail(world, key + ".count", "expected an integer >= 0");
  if (spec.placement == Placement::kShelfFaces) {
    if (world.obstacles.empty()) {
      fail(world, key + ".placement",
           "shelf_faces needs obstacles: give the world 'obstacles' or a 'map'");
    }
    if (!(spec.face_offset > 0.0) || !std::isfinite(spec.face_offset)) {
      fail(world, key + ".offset", "expected a finite number > 0 (m)");
    }
    if (!(spec.face_spacing > 0.0) || !std::isfinite(spec.face_spacing)) {
      fail(world, key + ".spacing", "expected a finite number > 0 (m)");
    }
  }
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

// Shelf faces: spec.count distinct faces by a partial Fisher-Yates shuffle of the candidates
// (docs/worlds.md §3): for i = 0 .. count-1, j = i + draw_index(K - i), swap i and j, take i.
std::vector<Vec2> draw_faces(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
                             const World& world, const std::string& key) {
  FaceRule rule;
  rule.offset = spec.face_offset;
  rule.spacing = spec.face_spacing;
  rule.walls = spec.faces_of_walls;
  std::vector<Vec2> faces = shelf_faces(*region.free, region.ccw, world.obstacles, rule);
  const auto count = static_cast<std::size_t>(spec.count);
  if (faces.size() < count) {
    fail(world, key + ".count",
         "expected at most " + std::to_string(faces.size()) + " points: the obstacles have " +
             std::to_string(faces.size()) + " shelf faces in free space (offset " +
             number_text(spec.face_offset) + " m, spacing " + number_text(spec.face_spacing) +
             " m" + (spec.faces_of_walls ? "" : ", walls touching the outline left out") +
             "), fewer than " + std::to_string(count));
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + draw_index(rng, faces.size() - i);
    std::swap(faces[i], faces[j]);
  }
  faces.resize(count);
  return faces;
}

std::vector<Vec2> points_of(std::mt19937_64& rng, const Region& region, const PointSpec& spec,
                            const World& world, const std::string& key) {
  if (spec.placement == Placement::kExplicit) return spec.positions;
  if (spec.placement == Placement::kShelfFaces) return draw_faces(rng, region, spec, world, key);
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

// The fleet as groups: the world's own, or one group made of `robots`, `capacity` and `speed`,
// so that a world without `fleet` draws exactly as before groups existed.
std::vector<FleetGroup> groups_of(const World& world) {
  if (!world.fleet.empty()) return world.fleet;
  FleetGroup all;
  all.starts = world.robots;
  all.capacity = world.capacity;
  all.speed = world.speed;
  return {all};
}

std::string group_key(const World& world, std::size_t g) {
  return world.fleet.empty() ? "robots" : "fleet[" + std::to_string(g) + "]";
}

// One value per robot, written as one number when every robot has the same (docs/formats.md):
// `*one` is the fleet's value (the first robot's), `*each` stays empty unless robots differ.
template <typename T>
void set_per_robot(const std::vector<T>& values, T* one, std::vector<T>* each) {
  if (values.empty()) return;
  *one = values.front();
  if (std::any_of(values.begin(), values.end(), [&](T v) { return v != values.front(); })) {
    *each = values;
  }
}

// Starts, capacities and speeds, group by group; returns how many robots each group has.
std::vector<std::size_t> sample_fleet(std::mt19937_64& rng, const Region& region,
                                      const World& world, const std::vector<FleetGroup>& groups,
                                      Scenario* s) {
  std::vector<std::size_t> sizes;
  std::vector<int> capacities;
  std::vector<double> speeds;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<Vec2> starts =
        points_of(rng, region, groups[g].starts, world, group_key(world, g));
    s->robots.insert(s->robots.end(), starts.begin(), starts.end());
    capacities.insert(capacities.end(), starts.size(), groups[g].capacity);
    speeds.insert(speeds.end(), starts.size(), groups[g].speed);
    sizes.push_back(starts.size());
  }
  s->capacity = groups.front().capacity;
  s->speed = groups.front().speed;
  set_per_robot(capacities, &s->capacity, &s->capacities);
  set_per_robot(speeds, &s->speed, &s->speeds);
  return sizes;
}

// Step 6: a range drawn per robot when its group's (else the world's) is {min, max}.
void sample_ranges(std::mt19937_64& rng, const World& world, const std::vector<FleetGroup>& groups,
                   const std::vector<std::size_t>& sizes, Scenario* s) {
  bool limited = false, unlimited = false;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const RangeSpec& r = groups[g].range.min < kUnlimited ? groups[g].range : world.range;
    (r.min < kUnlimited ? limited : unlimited) = true;
  }
  if (!limited) return;
  if (unlimited) {
    fail(world, "fleet",
         "expected a range for every robot or for none: give every group its 'range' (or the "
         "world one for all)");
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const RangeSpec& r = groups[g].range.min < kUnlimited ? groups[g].range : world.range;
    const double span = r.max - r.min;
    for (std::size_t i = 0; i < sizes[g]; ++i) {
      const double b = span > 0.0 ? r.min + span * uniform01(rng) : r.min;
      s->range.push_back(span > 0.0 ? std::round(b * 1000.0) / 1000.0 : b);
    }
  }
}

// Robot ends consume no draws: a robot's start, the depot or a fixed point.
void set_ends(const World& world, const std::vector<FleetGroup>& groups,
              const std::vector<std::size_t>& sizes, Scenario* s) {
  std::vector<std::optional<Vec2>> ends;
  bool any = false;
  std::size_t m = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const RobotEnd& end = groups[g].end;
    if (end.mode == EndMode::kDepot && !world.has_depot) {
      fail(world, group_key(world, g) + ".end",
           "expected a point or 'start': the world has no depot");
    }
    for (std::size_t i = 0; i < sizes[g]; ++i, ++m) {
      std::optional<Vec2> e;
      if (end.mode == EndMode::kStart) e = s->robots[m];
      if (end.mode == EndMode::kDepot) e = s->depot;
      if (end.mode == EndMode::kPoint) e = end.point;
      any = any || e.has_value();
      ends.push_back(e);
    }
  }
  if (any) s->ends = std::move(ends);
}

// Step 7: where each package waits. Uniform and clustered origins are a point set of one point
// per package, drawn by the point rule; sites are drawn one index per package.
void sample_origins(std::mt19937_64& rng, const Region& region, const World& world, Scenario* s) {
  const OriginSpec& o = world.origins;
  const std::size_t n = s->goals.size();
  if (o.mode == OriginMode::kDepot) {
    if (!world.has_depot)
      fail(world, "origins", "expected origins for every package: the world has no depot");
    return;
  }
  if (o.mode == OriginMode::kSites) {
    if (o.sites.empty()) fail(world, "origins.positions", "expected at least one pickup site");
    for (std::size_t k = 0; k < n; ++k)
      s->origins.push_back(o.sites[draw_index(rng, o.sites.size())]);
    return;
  }
  PointSpec spec = o.points;
  if (spec.placement == Placement::kExplicit) {
    if (spec.positions.size() != n) {
      fail(world, "origins.positions",
           "expected one origin per package (" + std::to_string(n) + "), got " +
               std::to_string(spec.positions.size()));
    }
  } else {
    spec.count = static_cast<int>(n);
    check_spec(world, spec, "origins");
  }
  s->origins = points_of(rng, region, spec, world, "origins");
}

// Step 8: sizes, a constant, one integer in [min, max] drawn per package, or listed. All-ones
// is today's scenario and is written without sizes.
void sample_sizes(std::mt19937_64& rng, const World& world, Scenario* s) {
  const SizeSpec& spec = world.sizes;
  const std::size_t n = s->goals.size();
  if (!spec.values.empty()) {
    if (spec.values.size() != n) {
      fail(world, "sizes",
           "expected one size per package (" + std::to_string(n) + "), got " +
               std::to_string(spec.values.size()));
    }
    s->sizes = spec.values;
  } else if (spec.max > spec.min) {
    const auto choices = static_cast<std::size_t>(spec.max - spec.min) + 1;
    for (std::size_t k = 0; k < n; ++k) {
      s->sizes.push_back(spec.min + static_cast<int>(draw_index(rng, choices)));
    }
  } else if (spec.min != 1) {
    s->sizes.assign(n, spec.min);
  }
  if (std::all_of(s->sizes.begin(), s->sizes.end(), [](int q) { return q == 1; })) s->sizes.clear();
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
    case Placement::kShelfFaces:
      return "shelf_faces";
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

namespace {

// The obstacles and the radius, which free space is built from (its preconditions).
void check_obstacles(const World& world) {
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    if (const std::string problem = geometry::simplicity_problem(world.obstacles[i]);
        !problem.empty()) {
      fail(world, "obstacles[" + std::to_string(i) + "]",
           "expected a simple polygon, but " + problem);
    }
  }
  if (!(world.robot_radius >= 0.0) || !std::isfinite(world.robot_radius)) {
    fail(world, "robot_radius", "expected a finite number >= 0 (m)");
  }
  // Voronoi and grid cells are clipped to the workspace, which the clipping needs convex.
  if (world.zones.mode == ZoneMode::kVoronoi || world.zones.mode == ZoneMode::kGrid) {
    if (!geometry::is_convex(world.workspace)) {
      fail(world, "zones",
           "voronoi and grid zones need a convex workspace (their cells are clipped to it); "
           "with this one give the zones as convex polygons");
    }
  }
}

}  // namespace

bool has_obstacles(const World& world) {
  return !world.obstacles.empty() || !geometry::is_convex(world.workspace);
}

Scenario sample_scenario(const World& world, std::uint64_t seed) {
  if (const std::string problem = workspace_problem(world.workspace); !problem.empty()) {
    fail(world, "workspace", problem);
  }
  check_obstacles(world);
  const std::vector<FleetGroup> groups = groups_of(world);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    check_spec(world, groups[g].starts, group_key(world, g));
  }
  check_spec(world, world.goals, "goals");

  Region region;
  region.ccw = geometry::counter_clockwise(world.workspace);
  region.box = geometry::bounding_box(region.ccw);
  region.free = free_space_of(region.ccw, world.obstacles, world.robot_radius);

  // One engine, one fixed order of draws: depot, robot centres and robots (group by group),
  // goal centres, goals, ranges; then what only the general form draws: origins, sizes.
  std::mt19937_64 rng(seed);
  Scenario s;
  s.workspace = region.ccw;
  s.has_depot = world.has_depot;
  if (world.has_depot) s.depot = depot_of(rng, region, world);
  const std::vector<std::size_t> sizes = sample_fleet(rng, region, world, groups, &s);
  s.goals = points_of(rng, region, world.goals, world, "goals");
  s.service_time = world.service_time;
  s.seed = seed;
  s.world = world.name;

  // Operating limits: ranges are drawn after every point, so a world without them samples the
  // same scenario as before they existed.
  sample_ranges(rng, world, groups, sizes, &s);
  s.deadline = world.deadline;
  s.zone_kind = world.zones.mode == ZoneMode::kNone      ? ZoneKind::kNone
                : world.zones.mode == ZoneMode::kVoronoi ? ZoneKind::kVoronoi
                                                         : ZoneKind::kPolygons;
  s.zones = limits::resolve_zones(world.zones, s.robots, s.workspace);

  // The general form draws last, so a world that does not use it samples as before it existed.
  set_ends(world, groups, sizes, &s);
  sample_origins(rng, region, world, &s);
  sample_sizes(rng, world, &s);
  s.transfer_points = world.transfer_points;
  s.obstacles = world.obstacles;
  s.robot_radius = world.robot_radius;
  s.map_file = world.map_file;
  s.map_cell = world.map_cell;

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

int robot_count(const World& world) {
  const auto size = [](const PointSpec& spec) {
    return spec.placement == Placement::kExplicit ? static_cast<int>(spec.positions.size())
                                                  : spec.count;
  };
  if (world.fleet.empty()) return size(world.robots);
  int n = 0;
  for (const FleetGroup& g : world.fleet) n += size(g.starts);
  return n;
}

}  // namespace relayfleet::world
