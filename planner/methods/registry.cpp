#include "planner/methods/registry.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>

#include "planner/baselines/cvrp_method.hpp"
#include "planner/baselines/hungarian.hpp"
#include "planner/core/point_text.hpp"
#include "planner/core/suggest.hpp"
#include "planner/geometry/paths.hpp"
#include "planner/limits/trim.hpp"
#include "planner/pdp/pdp.hpp"
#include "planner/relay/relay.hpp"
#include "planner/vcst/vcst.hpp"

namespace relayfleet::methods {
namespace {

constexpr const char* kTimeLimit = "time_limit";
constexpr const char* kAuto = "auto";

ParamSpec make_time_limit_param() {
  return double_or_word_param(kTimeLimit, std::string(kAuto), 0.0, 1e6, {kAuto},
                              "s of planning wall time for the whole method; auto = 5 s + 1 s per "
                              "400 goals, at most 50 s; 0 = none (with a limit that stops the "
                              "search, results depend on machine speed)");
}

ParamSpec return_param() {
  return bool_param("return", false,
                    "after its last delivery each robot without an end drives back to the depot");
}

// Every feature of the general form: the direct baselines plan them all (no handoffs, so transfer
// points change nothing).
std::vector<Feature> all_features() {
  return {Feature::kOrigins,   Feature::kNoDepot,       Feature::kSizes,
          Feature::kEnds,      Feature::kRobotCapacity, Feature::kRobotSpeed,
          Feature::kTransferPoints};
}

baselines::HungarianParams hungarian_params(const ParamValues& v) {
  return {.return_to_depot = v.get_bool("return")};
}

std::vector<ParamSpec> vcst_param_specs(vcst::Variant variant) {
  std::vector<ParamSpec> p = {
      double_param("lambda_svc", 1.0, 0.0, 1e6,
                   "weight of relay service time in the trunk edge cost (each relay crossed adds "
                   "lambda_svc * T_s)"),
      choice_param("tour", "mst", {"mst", "2opt"},
                   "batch tour order: mst (MST preorder, as in the paper) or 2opt (then 2-opt and "
                   "Or-opt)"),
  };
  if (variant != vcst::Variant::kGeo) {
    p.push_back(int_param("gmm_k", 0, 0, 64,
                          "GMM components fitted to the goals; 0 = chosen by BIC over 1..gmm_k_max"));
    p.push_back(int_param("gmm_k_max", 8, 1, 64, "upper end of the BIC search"));
    p.push_back(int_param("gmm_points", 0, 0, 1e7,
                          "0 = fit the GMM to every goal; else to at most this many (a seeded "
                          "random subset)"));
    p.push_back(int_param("seed", 1, 0, 9007199254740992.0,
                          "seed of the EM initialisation and of Lloyd's Monte Carlo samples"));
  }
  if (variant == vcst::Variant::kGmmLloyd) {
    p.push_back(int_param("lloyd_iters", 20, 0, 10000, "Lloyd iterations"));
    p.push_back(int_param("lloyd_samples", 10000, 100, 1e7,
                          "Monte Carlo points drawn from the GMM to estimate weighted centroids"));
  }
  return p;
}

vcst::VcstParams vcst_params(vcst::Variant variant, const ParamValues& v) {
  vcst::VcstParams p;
  p.lambda_svc = v.get_double("lambda_svc");
  p.improve_tours = v.get_string("tour") == "2opt";
  if (variant != vcst::Variant::kGeo) {
    p.gmm_k = static_cast<int>(v.get_int("gmm_k"));
    p.gmm_k_max = static_cast<int>(v.get_int("gmm_k_max"));
    p.gmm_points = static_cast<int>(v.get_int("gmm_points"));
    p.seed = static_cast<std::uint64_t>(v.get_int("seed"));
  }
  if (variant == vcst::Variant::kGmmLloyd) {
    p.lloyd_iters = static_cast<int>(v.get_int("lloyd_iters"));
    p.lloyd_samples = static_cast<int>(v.get_int("lloyd_samples"));
  }
  return p;
}

MethodInfo cvrp_method() {
  std::vector<ParamSpec> p = {
      bool_param("return", false, "every robot's last trip also returns to the depot"),
      choice_param("fleet", "min", {"min", "all"},
                   "min: the robots that minimise total distance; all: every robot gets a trip "
                   "(shorter makespan)"),
      double_param("max_makespan", 0.0, 0.0, 1e12,
                   "s; when > 0, more robots are used until the makespan is at most this (0 = no "
                   "limit)"),
      int_param("seed", 1, 0, 9007199254740992.0, "route solver seed"),
      int_param("iterations", baselines::kDefaultCvrpIterations, 1, 1e9,
                "route solver: stop after this many iterations without improvement; given "
                "without time_limit, no time limit applies (deterministic)"),
      time_limit_spec(),
  };
  return {"cvrp",
          "multi-trip capacitated routing from the depot (hybrid genetic search; ruin and "
          "recreate above 600 goals), trips assigned to robots",
          std::move(p), [](const Scenario& s, const ParamValues& v, SearchClock& clock) {
            baselines::CvrpMethodParams c;
            c.return_to_depot = v.get_bool("return");
            c.fleet = v.get_string("fleet") == "all" ? baselines::CvrpFleet::kAll : baselines::CvrpFleet::kMinDistance;
            c.max_makespan = v.get_double("max_makespan");
            c.seed = static_cast<std::uint64_t>(v.get_int("seed"));
            c.iterations = v.get_int("iterations");
            c.clock = &clock;
            return baselines::plan_cvrp(s, c);
          }, "docs/cvrp.md", all_features(), baselines::cvrp_refusal};
}

MethodInfo vcst_method(const char* name, const char* summary, vcst::Variant variant) {
  return {name,
          summary,
          vcst_param_specs(variant),
          [variant](const Scenario& s, const ParamValues& v, SearchClock&) {
            return vcst::plan_vcst(s, variant, vcst_params(variant, v));
          },
          "docs/method.md",
          {},
          [name = std::string(name)](const Scenario& s) {
            // Voronoi cells, relays and the Steiner trunk are built by straight-line distance;
            // cells by path distance are not implemented (docs/design.md §12).
            return paths::has_obstacles(s)
                       ? name +
                             " plans in an open convex plane: its Voronoi cells, relays and "
                             "Steiner trunk are built by straight-line distance, and this "
                             "scenario has obstacles (or a workspace that is not convex); "
                             "plan it with relay, pdp, cvrp or hungarian"
                       : std::string();
          }};
}

MethodInfo relay_method() {
  std::vector<ParamSpec> p = {
      int_param("seed", 1, 0, 9007199254740992.0,
                "seed of the route solver and of the GMM, as cvrp's and vcst-rcp's seed"),
      int_param("iterations", baselines::kDefaultCvrpIterations, 1, 1e9,
                "the method's budget: route solver iterations without improvement in every "
                "routing solve (cvrp's iterations), 10 times as many pdp iterations for its pdp "
                "candidate and 8 times as many leg search iterations (stopping after twice as "
                "many without a new best); given without time_limit, no time limit applies "
                "(deterministic)"),
      time_limit_spec(),
      int_param("balance_rounds", 8, 1, 1000,
                "without zones but with ranges: rounds that reweight the robots' virtual zones "
                "until every robot is within its range"),
  };
  return {"relay",
          "requests carried whole or in two legs through transfer points, by a search over "
          "legs from the best of cvrp, pdp, hungarian-batched and vcst-rcp; zone trees under "
          "zones, range and deadline; never longer than those",
          std::move(p), [](const Scenario& s, const ParamValues& v, SearchClock& clock) {
            relay::RelayParams r;
            r.seed = static_cast<std::uint64_t>(v.get_int("seed"));
            r.iterations = v.get_int("iterations");
            r.pdp_iterations = relay::kPdpIterationsPer * r.iterations;
            r.leg_iterations = relay::kLegIterationsPer * r.iterations;
            r.leg_patience = relay::kLegPatiencePer * r.iterations;
            r.balance_rounds = static_cast<int>(v.get_int("balance_rounds"));
            return relay::plan_relay(s, r, clock);
          }, "docs/relay.md", all_features(), {}, 3.0};
}

// The shorter of a pdp plan and hungarian-batched's, when that plans the scenario (its status
// ok: every package delivered within the limits); the method's name and budget are stamped later.
Plan shorter_than_batched(const Scenario& s, Plan plan) {
  const MethodInfo* batched = find_method("hungarian-batched");
  if (batched == nullptr) return plan;
  Plan other = run_method(*batched, s, default_params(*batched));
  if (other.status == PlanStatus::kOk &&
      (plan.status != PlanStatus::kOk ||
       other.predicted.fleet_distance < plan.predicted.fleet_distance)) {
    plan.timelines = std::move(other.timelines);
    plan.predicted = other.predicted;
    plan.status = other.status;
    plan.reason.clear();
    plan.reason_kind = ReasonKind::kNone;
    plan.unserved.clear();
  }
  return plan;
}

MethodInfo pdp_method() {
  std::vector<ParamSpec> p = {
      int_param("seed", 1, 0, 9007199254740992.0, "seed of the ruin and recreate search"),
      int_param("iterations", pdp::kDefaultIterations, 1, 1e9,
                "ruin and recreate iterations in all; given without time_limit, no time limit "
                "applies (deterministic)"),
      time_limit_spec(),
  };
  return {"pdp",
          "pickup and delivery routes from each package's origin to its goal, no transfers "
          "(adaptive ruin and recreate with local search); never longer than hungarian-batched",
          std::move(p), [](const Scenario& s, const ParamValues& v, SearchClock& clock) {
            pdp::PdpParams d;
            d.seed = static_cast<std::uint64_t>(v.get_int("seed"));
            d.iterations = v.get_int("iterations");
            return shorter_than_batched(s, pdp::plan_pdp(s, d, clock));
          }, "docs/pdp.md",
          // No handoffs at all, so transfer points (which only restrict handoffs) change nothing.
          all_features(), {}};
}

std::vector<MethodInfo> make_methods() {
  std::vector<MethodInfo> m;
  m.push_back({"hungarian",
               "direct delivery, one package per trip, optimal assignment rounds",
               {return_param()},
               [](const Scenario& s, const ParamValues& v, SearchClock&) {
                 return baselines::plan_hungarian(s, hungarian_params(v));
               }, "docs/baselines.md", all_features(), {}});
  m.push_back({"hungarian-batched",
               "direct delivery, up to C nearby packages per trip, successive assignments",
               {return_param()},
               [](const Scenario& s, const ParamValues& v, SearchClock&) {
                 return baselines::plan_hungarian_batched(s, hungarian_params(v));
               }, "docs/baselines.md", all_features(), {}});
  m.push_back(cvrp_method());
  m.push_back(vcst_method("vcst-geo", "Voronoi relays at the geometric min-max point, Steiner trunk",
                          vcst::Variant::kGeo));
  m.push_back(vcst_method("vcst-rcp", "Voronoi relays placed by the goals' GMM, Steiner trunk (VCST-RCP)",
                          vcst::Variant::kRcp));
  m.push_back(vcst_method("gmm-lloyd", "GMM-weighted Lloyd partition, geometric relays, Steiner trunk",
                          vcst::Variant::kGmmLloyd));
  m.push_back(relay_method());
  m.push_back(pdp_method());
  return m;
}

// What a method must have to plan without `feature`, for unsupported_reason.
const char* feature_need(Feature feature) {
  switch (feature) {
    case Feature::kOrigins: return "needs one origin for every package";
    case Feature::kNoDepot: return "needs a depot";
    case Feature::kSizes: return "needs every package of size 1";
    case Feature::kEnds: return "needs robots that may stop anywhere";
    case Feature::kRobotCapacity: return "needs one capacity for every robot";
    case Feature::kRobotSpeed: return "needs one speed for every robot";
    case Feature::kTransferPoints: return "needs handoffs allowed anywhere";
  }
  return "needs a feature it lacks";
}

// A plan that serves nothing: an empty timeline per robot, every package unserved.
Plan unsupported_plan(const Scenario& scenario, std::string reason) {
  Plan plan;
  plan.status = PlanStatus::kUnsupported;
  plan.reason = std::move(reason);
  for (int k = 0; k < scenario.packages(); ++k) plan.unserved.push_back(k);
  for (int m = 0; m < scenario.fleet_size(); ++m) plan.timelines.push_back({m, {}});
  plan.predicted.robot_distance.assign(scenario.robots.size(), 0.0);
  plan.predicted.robot_finish.assign(scenario.robots.size(), 0.0);
  return plan;
}

}  // namespace

const std::vector<MethodInfo>& all_methods() {
  static const std::vector<MethodInfo> kMethods = make_methods();
  return kMethods;
}

const MethodInfo* find_method(const std::string& name) {
  for (const auto& m : all_methods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& m : all_methods()) names.push_back(m.name);
  return names;
}

std::string unknown_method_message(const std::string& name) {
  std::string msg = "unknown method '" + name + "'";
  const std::string near = closest_match(name, method_names());
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  std::string all;
  for (const auto& n : method_names()) all += (all.empty() ? "" : ", ") + n;
  return msg + "; expected one of: " + all;
}

ParamValues resolve_params(const MethodInfo& method, const ParamList& given,
                           std::vector<ParamProblem>* problems) {
  std::vector<std::string> known;
  for (const auto& spec : method.params) known.push_back(spec.name);
  ParamList resolved;
  for (const auto& spec : method.params) resolved.emplace_back(spec.name, spec.default_value);
  for (const auto& [key, value] : given) {
    auto it = std::find(known.begin(), known.end(), key);
    if (it == known.end()) {
      problems->push_back({key, unknown_param_message(method, key)});
      continue;
    }
    const auto index = static_cast<std::size_t>(it - known.begin());
    if (auto why = check_param_value(method.params[index], value)) {
      problems->push_back({key, *why});
      continue;
    }
    resolved[index].second = value;
  }
  // An iteration budget without a time limit is a deterministic run.
  const auto given_key = [&given](const char* key) {
    return std::any_of(given.begin(), given.end(), [key](const auto& kv) { return kv.first == key; });
  };
  if (given_key("iterations") && !given_key(kTimeLimit)) {
    for (auto& [key, value] : resolved) {
      if (key == kTimeLimit) value = 0.0;
    }
  }
  return ParamValues(std::move(resolved));
}

ParamValues default_params(const MethodInfo& method) {
  std::vector<ParamProblem> none;
  return resolve_params(method, {}, &none);
}

std::string unknown_param_message(const MethodInfo& method, const std::string& key) {
  std::vector<std::string> known;
  for (const auto& spec : method.params) known.push_back(spec.name);
  std::string msg = "method " + method.name + " has no parameter '" + key + "'";
  const std::string near = closest_match(key, known);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return msg + (known.empty() ? "; it takes none" : "; it takes: " + list);
}

const ParamSpec* find_param(const MethodInfo& method, const std::string& key) {
  for (const auto& spec : method.params) {
    if (spec.name == key) return &spec;
  }
  return nullptr;
}

const ParamSpec& time_limit_spec() {
  static const ParamSpec kSpec = make_time_limit_param();
  return kSpec;
}

double auto_time_limit(const Scenario& scenario) {
  return std::min(50.0, 5.0 + static_cast<double>(scenario.packages()) / 400.0);
}

double time_limit_of(const MethodInfo& method, const Scenario& scenario, const ParamValues& params) {
  if (find_param(method, kTimeLimit) == nullptr) return 0.0;
  if (params.is_word(kTimeLimit, kAuto)) return method.auto_scale * auto_time_limit(scenario);
  return params.get_double(kTimeLimit);
}

std::string unsupported_reason(const MethodInfo& method, const Scenario& scenario) {
  std::vector<FeatureUse> missing;
  for (FeatureUse& use : find_features(scenario)) {
    const auto& planned = method.features;
    if (std::find(planned.begin(), planned.end(), use.feature) == planned.end()) {
      missing.push_back(std::move(use));
    }
  }
  if (missing.empty()) return method.refuses ? method.refuses(scenario) : "";
  std::string reason =
      method.name + " " + feature_need(missing[0].feature) + ": " + missing[0].what;
  if (missing.size() > 1) {
    std::string rest;
    for (std::size_t i = 1; i < missing.size(); ++i) {
      rest += std::string(i > 1 ? ", " : "") + to_string(missing[i].feature);
    }
    reason += " (and " + std::to_string(missing.size() - 1) + " more: " + rest + ")";
  }
  return reason;
}

Plan run_method(const MethodInfo& method, const Scenario& scenario, const ParamValues& params,
                SearchClock::Callback on_progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SearchClock clock(time_limit_of(method, scenario, params), std::move(on_progress));
  Plan plan;
  if (std::string why = unsupported_reason(method, scenario); !why.empty()) {
    plan = unsupported_plan(scenario, std::move(why));
  } else {
    // The shortest paths around obstacles are built on the method's clock: its time limit
    // covers them (docs/design.md §12).
    paths::metric_of(scenario);
    plan = method.solve(scenario, params, clock);
    // The last word on the limits: a plan that breaks one is cut down to what it serves within
    // them and is infeasible, so the simulator executes every plan as predicted.
    limits::trim_to_limits(scenario, &plan);
  }
  const auto t1 = std::chrono::steady_clock::now();
  plan.method = method.name;
  plan.params = params.list();
  plan.budget.time_limit = clock.time_limit();
  plan.budget.stopped = find_param(method, kTimeLimit) == nullptr ? "complete"
                        : clock.stopped_by_time()                 ? "time_limit"
                                                                  : "converged";
  plan.planner_seconds = std::chrono::duration<double>(t1 - t0).count();
  return plan;
}

}  // namespace relayfleet::methods
