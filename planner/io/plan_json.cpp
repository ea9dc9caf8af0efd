#include "planner/io/plan_json.hpp"

#include <limits>

#include "planner/io/fields.hpp"
#include "planner/io/input_limits.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/json_write.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/text_file.hpp"

namespace relayfleet::io {
namespace {

Json action_json(const Action& a) {
  Json j;
  j["kind"] = to_string(a.kind);
  j["to"] = point_json(a.to);
  j["packages"] = a.packages;
  j["relay"] = a.relay;
  j["t_start"] = a.t_start;
  j["t_end"] = a.t_end;
  return j;
}

Json predictions_json(const Predictions& p) {
  Json j;
  j["fleet_distance"] = p.fleet_distance;
  j["makespan"] = p.makespan;
  j["packages_per_km"] = p.packages_per_km;
  j["handoffs"] = p.handoffs;
  j["robot_distance"] = p.robot_distance;
  j["robot_finish"] = p.robot_finish;
  return j;
}

// An index or count of at least `lo` that fits in int.
int index_at(const Fields& f, const std::string& key, long long lo) {
  return static_cast<int>(f.integer(key, lo, std::numeric_limits<int>::max()));
}

// A parameter as the plan wrote it: a boolean, an integer (digits only), a number or a word.
ParamValue param_value_from(const Value& v) {
  const DocNode& n = v.node();
  if (n.kind == DocKind::kBool) return n.boolean;
  if (n.kind == DocKind::kNumber) {
    if (n.text.find_first_of(".eE") == std::string::npos) return v.integer();
    return v.number();
  }
  return v.text();
}

Action action_from(const Document& doc, const DocNode& n, const std::string& path) {
  const Fields f(doc, n, path, {"kind", "to", "packages", "relay", "t_start", "t_end"});
  Action a;
  if (!parse_action_kind(f.text("kind"), &a.kind)) {
    f.fail_at("kind", "expected travel, pickup, deposit, deliver or wait");
  }
  a.to = f.point("to");
  if (f.optional("packages") != nullptr) a.packages = f.integers("packages");
  if (f.optional("relay") != nullptr) a.relay = index_at(f, "relay", -1);
  a.t_start = f.number("t_start");
  a.t_end = f.number("t_end");
  return a;
}

Timeline timeline_from(const Document& doc, const DocNode& n, const std::string& path) {
  const Fields f(doc, n, path, {"robot", "actions"});
  Timeline t;
  t.robot = index_at(f, "robot", 0);
  const DocNode& actions = f.required("actions");
  if (actions.kind != DocKind::kArray) fail(doc, actions, f.path_of("actions"), "expected a list");
  t.actions.reserve(actions.items.size());
  for (std::size_t i = 0; i < actions.items.size(); ++i) {
    t.actions.push_back(
        action_from(doc, actions.items[i], f.path_of("actions") + "[" + std::to_string(i) + "]"));
  }
  return t;
}

}  // namespace

std::string plan_to_json(const Plan& plan) {
  Json j;
  j["format"] = "relayfleet-plan";
  const bool v2 = plan.source.scenario_hash != 0 || !plan.source.world_file.empty() ||
                  plan.reason_kind != ReasonKind::kNone;
  j["version"] = v2 ? 2 : 1;
  // Provenance (docs/formats.md): absent when not recorded, so such a plan keeps its old bytes.
  if (plan.source.scenario_hash != 0) j["scenario_hash"] = plan.source.scenario_hash;
  if (!plan.source.world_file.empty()) {
    j["world_file"] = plan.source.world_file;
    j["world_seed"] = plan.source.world_seed;
  }
  j["method"] = plan.method;
  Json params = Json::object();
  for (const auto& [k, v] : plan.params) params[k] = param_value_json(v);
  j["params"] = params;
  j["status"] = to_string(plan.status);
  if (!plan.reason.empty()) j["reason"] = plan.reason;
  if (plan.reason_kind != ReasonKind::kNone) j["reason_kind"] = to_string(plan.reason_kind);
  if (!plan.unserved.empty()) j["unserved"] = plan.unserved;
  if (!plan.budget.stopped.empty()) {
    j["budget"] = {{"time_limit", plan.budget.time_limit}, {"stopped", plan.budget.stopped}};
  }
  j["planner_seconds"] = plan.planner_seconds;
  j["predicted"] = predictions_json(plan.predicted);
  j["relays"] = points_json(plan.relays);
  Json trunk = Json::array();
  for (const TrunkEdge& e : plan.trunk) trunk.push_back({{"from", e.from}, {"to", e.to}, {"flow", e.flow}});
  j["trunk"] = trunk;
  if (!plan.generators.empty()) {
    j["generators"] = points_json(plan.generators);
    j["cell_robot"] = plan.cell_robot;
  }
  Json timelines = Json::array();
  for (const Timeline& t : plan.timelines) {
    Json actions = Json::array();
    for (const Action& a : t.actions) actions.push_back(action_json(a));
    timelines.push_back({{"robot", t.robot}, {"actions", actions}});
  }
  j["timelines"] = timelines;
  return to_json_text(j);
}

Plan plan_from_doc(const Document& doc) {
  check_format(doc, "relayfleet-plan", kPlanVersion);
  const Fields f(
      doc, doc.root, "",
      {"format", "version", "scenario_hash", "world_file", "world_seed", "method", "params",
       "status", "reason", "reason_kind", "unserved", "budget", "planner_seconds", "predicted",
       "relays", "trunk", "generators", "cell_robot", "timelines"});
  if (f.integer("version") < 2) {
    for (const char* key : {"scenario_hash", "world_file", "world_seed", "reason_kind"}) {
      f.forbid(key, std::string("'") + key + "' is a version-2 key; this file says version 1");
    }
  }
  Plan plan;
  // Absent in plans written before they recorded their scenario: then nothing is checked.
  f.read("scenario_hash", &plan.source.scenario_hash);
  if (f.read("world_file", &plan.source.world_file)) {
    plan.source.world_seed = f.uint64("world_seed");
  } else {
    f.forbid("world_seed", "'world_seed' goes with 'world_file', which this plan does not have");
  }
  plan.method = f.text("method");
  if (const DocNode* p = f.optional("params")) {
    const Fields pf = Fields::any_keys(doc, *p, "params");
    for (const auto& member : p->members) {
      plan.params.emplace_back(member.first, param_value_from(pf.value(member.first)));
    }
  }
  if (f.optional("status") != nullptr && !parse_plan_status(f.text("status"), &plan.status)) {
    f.fail_at("status", "expected ok, infeasible, timeout or unsupported");
  }
  f.read("reason", &plan.reason);
  if (f.optional("reason_kind") != nullptr &&
      !parse_reason_kind(f.text("reason_kind"), &plan.reason_kind)) {
    f.fail_at("reason_kind", "expected range, deadline, zone, makespan or method");
  }
  if (f.optional("unserved") != nullptr) plan.unserved = f.integers("unserved");
  if (const DocNode* b = f.optional("budget")) {
    const Fields bf(doc, *b, "budget", {"time_limit", "stopped"});
    plan.budget.time_limit = bf.number("time_limit", {0.0, 1e9});
    plan.budget.stopped = bf.text("stopped");
    if (plan.budget.stopped != "converged" && plan.budget.stopped != "time_limit" &&
        plan.budget.stopped != "complete") {
      bf.fail_at("stopped", "expected converged, time_limit or complete");
    }
  }
  f.read("planner_seconds", &plan.planner_seconds);
  {
    const DocNode& pn = f.required("predicted");
    const Fields pf(doc, pn, "predicted",
                    {"fleet_distance", "makespan", "packages_per_km", "handoffs", "robot_distance",
                     "robot_finish"});
    Predictions& p = plan.predicted;
    p.fleet_distance = pf.number("fleet_distance");
    p.makespan = pf.number("makespan");
    p.packages_per_km = pf.number("packages_per_km");
    p.handoffs = index_at(pf, "handoffs", 0);
    p.robot_distance = pf.numbers("robot_distance");
    if (pf.optional("robot_finish") != nullptr) p.robot_finish = pf.numbers("robot_finish");
  }
  if (const DocNode* r = f.optional("relays")) {
    require_count_at_most(doc, *r, "relays", kMaxRelays, "relays");
    plan.relays = f.points("relays");
  }
  if (const DocNode* tr = f.optional("trunk")) {
    if (tr->kind != DocKind::kArray) fail(doc, *tr, "trunk", "expected a list of edges");
    require_count_at_most(doc, *tr, "trunk", kMaxGoals + kMaxRelays, "edges");
    for (std::size_t i = 0; i < tr->items.size(); ++i) {
      const std::string path = "trunk[" + std::to_string(i) + "]";
      const Fields ef(doc, tr->items[i], path, {"from", "to", "flow"});
      plan.trunk.push_back(
          {index_at(ef, "from", 0), index_at(ef, "to", 0), index_at(ef, "flow", 0)});
    }
  }
  if (f.optional("generators") != nullptr) plan.generators = f.points("generators");
  if (f.optional("cell_robot") != nullptr) plan.cell_robot = f.integers("cell_robot");
  const DocNode& tls = f.required("timelines");
  if (tls.kind != DocKind::kArray) fail(doc, tls, "timelines", "expected a list, one per robot");
  require_count_at_most(doc, tls, "timelines", kMaxRobots, "timelines");
  // The actions of all timelines together, counted before any is read.
  long long actions = 0;
  for (const DocNode& t : tls.items) {
    const DocNode* a = t.find("actions");
    if (a != nullptr && a->kind == DocKind::kArray)
      actions += static_cast<long long>(a->items.size());
  }
  if (actions > kMaxActions) {
    fail(doc, tls, "timelines",
         std::to_string(actions) + " actions, more than the limit of " +
             std::to_string(kMaxActions));
  }
  for (std::size_t i = 0; i < tls.items.size(); ++i) {
    plan.timelines.push_back(timeline_from(doc, tls.items[i], "timelines[" + std::to_string(i) + "]"));
  }
  return plan;
}

Plan load_plan_file(const std::string& path) {
  return plan_from_doc(load_json_file(path, kPlanFileLimit));
}

}  // namespace relayfleet::io
