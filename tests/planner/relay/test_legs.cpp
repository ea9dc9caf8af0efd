// The relay method's leg search (docs/relay.md, "The leg search"): timing across robots, plans
// read back as solutions, and transfers found where the PDPT optima need them.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "planner/check/validator.hpp"
#include "planner/io/pdpt.hpp"
#include "planner/methods/registry.hpp"
#include "planner/pdp/pdp.hpp"
#include "planner/pdp/problem.hpp"
#include "planner/relay/legs.hpp"
#include "planner/relay/relay.hpp"
#include "tests/support/general_checks.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/pdpt_data.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

// Two robots at the west and east ends of a 100 m corridor, a transfer point in its middle, and
// two packages that each cross it: package 0 from west to east, package 1 from east to west.
// Service 1 s, speed 1 m/s.
Scenario corridor() {
  Scenario s;
  s.workspace = testing::rectangle(100, 20);
  s.has_depot = false;
  s.robots = {{0, 10}, {100, 10}};
  s.origins = {{10, 10}, {90, 10}};
  s.goals = {{90, 10}, {10, 10}};
  s.transfer_points = {{50, 10}};
  s.capacity = 2;
  s.service_time = 1.0;
  return s;
}

pdp::Route route_of(const pdp::Problem& p, int robot, std::vector<pdp::Stop> stops) {
  pdp::Route r;
  r.robot = robot;
  r.stops = std::move(stops);
  pdp::refresh(p, &r);
  return r;
}

// Both packages in two legs through the hub: robot 0 carries 0's first leg and 1's second,
// robot 1 the others; `cross` puts each robot's pickup at the hub before its own drop there.
pdp::Solution both_split(const pdp::Problem& p, bool cross) {
  pdp::Solution s = pdp::empty_solution(p);
  const pdp::Stop pick0{0, true, 1, 0}, drop0{0, false, 1, 0};
  const pdp::Stop pick0b{0, true, 2, 0}, drop0b{0, false, 2, 0};
  const pdp::Stop pick1{1, true, 1, 0}, drop1{1, false, 1, 0};
  const pdp::Stop pick1b{1, true, 2, 0}, drop1b{1, false, 2, 0};
  if (cross) {
    s.routes[0] = route_of(p, 0, {pick0, pick1b, drop0, drop1b});
    s.routes[1] = route_of(p, 1, {pick1, pick0b, drop1, drop0b});
  } else {
    s.routes[0] = route_of(p, 0, {pick0, drop0, pick1b, drop1b});
    s.routes[1] = route_of(p, 1, {pick1, drop1, pick0b, drop0b});
  }
  s.route_of = {0, 1};
  s.second_of = {1, 0};
  s.unassigned.clear();
  pdp::update_distance(&s);
  return s;
}

Plan run(const char* method, const Scenario& s, long long iterations) {
  const methods::MethodInfo& m = *methods::find_method(method);
  std::vector<methods::ParamProblem> problems;
  const auto params = methods::resolve_params(m, {{"iterations", iterations}}, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(m, s, params);
}

void require_sound(const Scenario& s, const Plan& plan) {
  for (const auto& b : testing::general_form_problems(s, plan, testing::Handoffs::kAtTransferPoints)) {
    UNSCOPED_INFO(b);
  }
  REQUIRE(testing::general_form_problems(s, plan, testing::Handoffs::kAtTransferPoints).empty());
  const auto v = check::validate_plan(s, plan);
  for (const auto& x : v) UNSCOPED_INFO(x.kind << ": " << x.message);
  REQUIRE(v.empty());
}

}  // namespace

TEST_CASE("legs: routes that wait on each other's drops in a cycle have no schedule", "[relay]") {
  const Scenario s = corridor();
  const pdp::Problem p = pdp::make_problem(s, 5, s.transfer_points);
  CHECK(relay::timed_ok(p, both_split(p, false)));
  // Robot 0 waits at the hub for package 1, which robot 1 drops only after it has picked up
  // package 0, which robot 0 drops only after its pickup there: a deadlock.
  CHECK_FALSE(relay::timed_ok(p, both_split(p, true)));
}

TEST_CASE("legs: a wait at the hub counts against the deadline", "[relay]") {
  const Scenario s = corridor();
  pdp::Problem p = pdp::make_problem(s, 5, s.transfer_points);
  pdp::Solution sol = pdp::empty_solution(p);
  // Robot 0 takes package 0 to the hub and drops it there at 10 + 1 + 40 + 1 = 52 s. Robot 1
  // reaches the hub at 50 s, waits 2 s, and delivers it at 90: its last stop ends at
  // 52 + 1 + 40 + 1 = 94 s (92 s without the wait). Package 1 is left out.
  sol.routes[0] = route_of(p, 0, {{0, true, 1, 0}, {0, false, 1, 0}});
  sol.routes[1] = route_of(p, 1, {{0, true, 2, 0}, {0, false, 2, 0}});
  sol.route_of = {0, -1};
  sol.second_of = {1, -1};
  sol.unassigned = {1};
  CHECK(relay::timed_ok(p, sol));
  p.deadline = 93.0;
  CHECK_FALSE(relay::timed_ok(p, sol));
  p.deadline = 94.5;
  CHECK(relay::timed_ok(p, sol));
}

TEST_CASE("legs: a plan with handoffs at the hubs reads back as the same solution", "[relay]") {
  const Scenario s = corridor();
  const pdp::Problem p = pdp::make_problem(s, 5, s.transfer_points);
  const pdp::Solution sol = both_split(p, false);
  const Plan plan = pdp::plan_of(s, p, sol);
  require_sound(s, plan);
  REQUIRE(plan.relays.size() == 1);
  CHECK(plan.predicted.fleet_distance == Approx(sol.distance));
  const auto back = relay::solution_of(p, plan);
  REQUIRE(back.has_value());
  CHECK(back->distance == Approx(sol.distance));
  CHECK(back->route_of == sol.route_of);
  CHECK(back->second_of == sol.second_of);
  for (int m = 0; m < 2; ++m) {
    REQUIRE(back->routes[m].stops.size() == sol.routes[m].stops.size());
    for (std::size_t i = 0; i < sol.routes[m].stops.size(); ++i) {
      const pdp::Stop& a = back->routes[m].stops[i];
      const pdp::Stop& b = sol.routes[m].stops[i];
      CHECK((a.request == b.request && a.pickup == b.pickup && a.leg == b.leg && a.hub == b.hub));
    }
  }
  // A relay that is not a hub cannot be read: the problem without hubs refuses the plan.
  const pdp::Problem no_hubs = pdp::make_problem(s, 5);
  CHECK_FALSE(relay::solution_of(no_hubs, plan).has_value());
}

TEST_CASE("relay: a transfer where both robots pass the hub anyway, simulated as planned",
          "[relay]") {
  // Robot 0 drives from the west end to the middle, robot 1 from the middle to the east end; one
  // package goes from near the west end to near the east end. Handed over in the middle, it
  // costs nothing beyond the two drives (50 + 50 m); carried whole it costs 130 + 50 m.
  Scenario s = corridor();
  s.robots = {{0, 10}, {50, 10}};
  s.ends = {Vec2{50, 10}, Vec2{100, 10}};
  s.origins = {{10, 10}};
  s.goals = {{90, 10}};
  REQUIRE(find_scenario_problems(s).empty());
  const Plan plan = run("relay", s, 200);
  REQUIRE(plan.status == PlanStatus::kOk);
  require_sound(s, plan);
  CHECK(plan.predicted.handoffs == 1);
  CHECK(plan.predicted.fleet_distance == Approx(100.0));
  CHECK(run("pdp", s, 2000).predicted.fleet_distance == Approx(180.0));
  testing::check_simulates_as_planned(s, plan, 0.05);
}

TEST_CASE("relay: on the 5- and 7-request PDPT instances, a transfer wherever one pays",
          "[relay][pdpt][slow]") {
  // Where the published optimum is below the exact no-transfer optimum (the oracle of
  // tests/support/pdp_oracle), relay's plan must use a transfer and beat it; elsewhere it must
  // reach the no-transfer optimum. Never longer than pdp; every plan sound and simulated.
  const std::map<std::string, double> no_transfer = testing::pdpt_no_transfer_optima();
  const auto published = io::read_pdpt_results(testing::pdpt_results_file());
  REQUIRE(no_transfer.size() == 42);
  int pays = 0;
  for (const auto& [name, direct] : no_transfer) {
    INFO(name);
    const io::PdptInstance inst = io::read_pdpt_instance(testing::pdpt_dir() + "/instances/" + name);
    const Plan relay = run("relay", inst.scenario, 1000);
    const Plan pdp = run("pdp", inst.scenario, relay::kPdpIterationsPer * 1000);
    REQUIRE(relay.status == PlanStatus::kOk);
    require_sound(inst.scenario, relay);
    CHECK(relay.predicted.fleet_distance <= pdp.predicted.fleet_distance + 1e-9);
    CHECK(relay.predicted.fleet_distance <= direct + 1e-6);
    const double best = published.at(name).objective;
    INFO("relay " << relay.predicted.fleet_distance << ", no-transfer " << direct << ", published "
                  << best);
    CHECK(relay.predicted.fleet_distance >= best - 1e-3);  // the published optimum is a bound
    if (best < direct - 1e-3) {
      ++pays;
      CHECK(relay.predicted.handoffs >= 1);
      CHECK(relay.predicted.fleet_distance < direct - 1e-6);
      testing::check_simulates_as_planned(inst.scenario, relay, 0.05);
    }
  }
  CHECK(pays >= 5);  // transfers pay in about one instance in five
}
