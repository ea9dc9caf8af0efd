// World keys of the general form (planner/io/world_general.hpp); schema in docs/worlds.md.

#include "planner/io/world_general.hpp"

#include <string>

#include "planner/io/input_limits.hpp"
#include "planner/io/limits_doc.hpp"
#include "planner/io/scenario_json.hpp"

namespace relayfleet::io {
namespace {

using world::Placement;

std::vector<std::string> with_point_keys(std::vector<std::string> keys) {
  for (const std::string& k : point_set_keys()) keys.push_back(k);
  return keys;
}

// `end:` start, depot or a point [x, y]; a point outside the workspace is a rule of the
// scenario (its ends[m]), located back here by world_key.
world::RobotEnd read_end(const Fields& f, bool has_depot) {
  world::RobotEnd end;
  const DocNode* node = f.optional("end");
  if (node == nullptr) return end;
  const Value v = f.value("end");
  if (node->kind == DocKind::kArray) {
    end.mode = world::EndMode::kPoint;
    end.point = v.point();
    return end;
  }
  if (node->kind != DocKind::kString) {
    v.fail("expected start, depot or a point [x, y], got " + describe_value(*node));
  }
  const std::string word = v.choice({"start", "depot"});
  if (word == "depot" && !has_depot)
    v.fail("expected start or a point [x, y]: the world has no depot");
  end.mode = word == "start" ? world::EndMode::kStart : world::EndMode::kDepot;
  return end;
}

world::FleetGroup read_group(const Document& doc, const DocNode& node, const std::string& path,
                             const Region& region, bool has_depot) {
  const Fields f(doc, node, path,
                 with_point_keys({"label", "placement", "capacity", "speed", "range", "end"}));
  world::FleetGroup g;
  f.read("label", &g.label);
  Placement placement = Placement::kUniform;
  if (f.optional("placement") != nullptr) {
    placement = placement_of(f, {"uniform", "clustered", "explicit", "shelf_faces"});
  }
  g.starts = read_point_spec(f, placement, {"robots", 1, kMaxRobots, true}, region);
  g.capacity = static_cast<int>(f.integer("capacity", 1, kMaxCapacity));
  g.speed = f.number("speed", {0.0, kUnlimited, "m/s", /*above_min=*/true});
  require_time_scales(doc, f, g.speed, 0.0);
  g.range = read_world_range(f);
  g.end = read_end(f, has_depot);
  return g;
}

// The point-set keys that do not apply to origins at the depot or at sites.
void forbid_point_keys(const Fields& f, const std::string& placement, bool sites) {
  const std::string here = " (here it is " + placement + ")";
  const std::string key = "'" + f.path_of("placement") + "'";
  for (const char* k : {"clusters", "spread", "centres"}) {
    f.forbid(k, "applies only when " + key + " is clustered" + here);
  }
  for (const char* k : {"offset", "spacing", "walls"}) {
    f.forbid(k, "applies only when " + key + " is shelf_faces" + here);
  }
  if (!sites) {
    f.forbid("positions", "applies only when " + key + " is explicit or sites" + here);
  }
}

}  // namespace

std::vector<world::FleetGroup> read_fleet(const Fields& f, const Region& region, bool has_depot) {
  const DocNode& list = f.required("fleet");
  const std::string path = f.path_of("fleet");
  if (list.kind != DocKind::kArray || list.items.empty()) {
    fail(f.doc(), list, path,
         "expected a list of fleet groups [{count, capacity, speed, ...}], at least one");
  }
  require_count_at_most(f.doc(), list, path, kMaxRobots, "fleet groups");
  std::vector<world::FleetGroup> fleet;
  long long robots = 0;
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    fleet.push_back(read_group(f.doc(), list.items[i], index_key(path, i), region, has_depot));
    robots += fleet.back().starts.count;
  }
  if (robots > kMaxRobots) {
    fail(f.doc(), list, path,
         std::to_string(robots) + " robots, more than the limit of " + std::to_string(kMaxRobots));
  }
  // A range is per robot or absent: one group without it beside others with it says nothing
  // about that group's robots, unless the world's range gives it theirs.
  if (f.optional("range") == nullptr) {
    for (std::size_t i = 1; i < fleet.size(); ++i) {
      const bool has = fleet[i].range.min < kUnlimited;
      if (has != (fleet[0].range.min < kUnlimited)) {
        fail(f.doc(), list.items[i], index_key(path, i),
             std::string("expected a 'range' in every group or in none (") +
                 (has ? "fleet[0] has none" : "fleet[0] has one") +
                 "), or a world 'range' for the groups without one");
      }
    }
  }
  return fleet;
}

world::OriginSpec read_origins(const Fields& root, const Region& region, int packages) {
  world::OriginSpec o;
  const DocNode* node = root.optional("origins");
  if (node == nullptr) return o;
  const Fields f(root.doc(), *node, root.path_of("origins"), with_point_keys({"placement"}));
  const std::string word =
      f.choice("placement", {"depot", "uniform", "clustered", "explicit", "sites", "shelf_faces"});
  f.forbid("count", "origins hold one point per package (" + std::to_string(packages) +
                        ", the goals' count); there is no count to give");
  if (word == "depot") {
    forbid_point_keys(f, word, /*sites=*/false);
    return o;
  }
  if (word == "sites") {
    forbid_point_keys(f, word, /*sites=*/true);
    o.mode = world::OriginMode::kSites;
    o.sites = read_fixed_points(f, "positions", region);
    if (o.sites.empty()) f.fail_at("positions", "expected at least one pickup site");
    return o;
  }
  o.mode = world::OriginMode::kPoints;
  o.points =
      read_point_spec(f, placement_of(f, {"uniform", "clustered", "explicit", "shelf_faces"}),
                      {"origins", 0, kMaxGoals, /*counted=*/false}, region);
  if (o.points.placement == Placement::kExplicit &&
      o.points.positions.size() != static_cast<std::size_t>(packages)) {
    f.fail_at("positions", "expected " + std::to_string(packages) +
                               " positions, one per package (the goals' count), got " +
                               std::to_string(o.points.positions.size()));
  }
  return o;
}

world::SizeSpec read_sizes(const Fields& f, int packages, int largest_capacity) {
  world::SizeSpec spec;
  const DocNode* node = f.optional("sizes");
  if (node == nullptr) return spec;
  const std::string too_big = ", more than any robot carries (the largest capacity is " +
                              std::to_string(largest_capacity) + ")";
  if (node->kind == DocKind::kArray) {
    const Value list = f.value("sizes");
    if (node->items.size() != static_cast<std::size_t>(packages)) {
      list.fail("expected " + std::to_string(packages) +
                " sizes, one per package (the goals' count), got " +
                std::to_string(node->items.size()));
    }
    for (std::size_t k = 0; k < node->items.size(); ++k) {
      const Value item = list.item(k);
      spec.values.push_back(static_cast<int>(item.integer(1, kMaxCapacity)));
      if (spec.values.back() > largest_capacity) {
        item.fail("size " + std::to_string(spec.values.back()) + too_big);
      }
    }
    return spec;
  }
  if (node->kind == DocKind::kObject) {
    const Fields m(f.doc(), *node, f.path_of("sizes"), {"min", "max"});
    spec.min = static_cast<int>(m.integer("min", 1, kMaxCapacity));
    spec.max = static_cast<int>(m.integer("max", 1, kMaxCapacity));
    if (spec.max < spec.min) m.fail_at("max", "expected max >= min");
    if (spec.max > largest_capacity) m.fail_at("max", "size " + std::to_string(spec.max) + too_big);
    return spec;
  }
  spec.min = spec.max = static_cast<int>(f.integer("sizes", 1, kMaxCapacity));
  if (spec.min > largest_capacity) f.fail_at("sizes", "size " + std::to_string(spec.min) + too_big);
  return spec;
}

}  // namespace relayfleet::io
