#include <catch2/catch.hpp>

#include "planner/baselines/hungarian.hpp"
#include "planner/core/error.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

Scenario read_scenario(const std::string& text) {
  return io::scenario_from_doc(io::parse_json(text, "s.json"));
}

const char* kGood = R"({
  "format": "relayfleet-scenario", "version": 1, "world": "hand", "seed": 3,
  "workspace": [[0, 0], [10, 0], [10, 10], [0, 10]],
  "depot": [5, 5],
  "capacity": 2, "speed": 1.5, "service_time": 2,
  "robots": [[0, 0], [10, 10]],
  "goals": [[1, 1], [9, 1]]
})";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("scenario JSON round-trips exactly", "[io][json]") {
  for (const Scenario& s : testing::sampled_scenarios(2)) {
    const std::string text = io::scenario_to_json(s);
    const Scenario back = read_scenario(text);
    CHECK(back.workspace == s.workspace);
    CHECK(back.depot == s.depot);
    CHECK(back.goals == s.goals);
    CHECK(back.robots == s.robots);
    CHECK(back.capacity == s.capacity);
    CHECK(back.speed == s.speed);
    CHECK(back.service_time == s.service_time);
    CHECK(back.seed == s.seed);
    CHECK(back.world == s.world);
    CHECK(io::scenario_to_json(back) == text);
  }
}

TEST_CASE("a hand-written scenario loads", "[io][json]") {
  const Scenario s = read_scenario(kGood);
  CHECK(s.goals.size() == 2);
  CHECK(s.robots[1] == Vec2{10, 10});
  CHECK(s.service_time == 2.0);
}

TEST_CASE("bad scenario JSON names file, line, column and key", "[io][json]") {
  auto fails_with = [](const std::string& text, const std::string& part) {
    try {
      read_scenario(text);
      FAIL("expected an InputError");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK_THAT(e.what(), Contains("s.json:"));
      CHECK_THAT(e.what(), Contains(part));
    }
  };
  fails_with(replace(kGood, R"("capacity": 2,)", ""), "capacity");
  fails_with(replace(kGood, R"("capacity": 2)", R"("capacity": 0)"), "'capacity'");
  fails_with(replace(kGood, R"("capacity": 2)", R"("capacity": "2")"), "'capacity'");
  fails_with(replace(kGood, R"("speed": 1.5)", R"("speed": -1)"), "'speed'");
  fails_with(replace(kGood, R"("service_time": 2)", R"("service_time": -2)"), "'service_time'");
  fails_with(replace(kGood, R"([9, 1]])", R"([19, 1]])"), "'goals[1]'");
  fails_with(replace(kGood, R"("robots": [[0, 0], [10, 10]])", R"("robots": [])"), "'robots'");
  fails_with(replace(kGood, R"([[0, 0], [10, 0], [10, 10], [0, 10]])", R"([[0, 0], [10, 10], [10, 0], [0, 10]])"),
             "'workspace'");
  fails_with(replace(kGood, R"("depot": [5, 5])", R"("depot": [5, 5, 5])"), "'depot'");
  fails_with(replace(kGood, R"("version": 1)", R"("version": 7)"), "'version'");
  // An unknown key is a typo (a newer writer would have a newer version), never ignored.
  fails_with(replace(kGood, R"("speed": 1.5)", R"("speeed": 1.5)"), "did you mean 'speed'");
  fails_with(replace(kGood, R"("depot": [5, 5],)", R"("depot": [5, 5], "comment": "x",)"),
             "unknown key 'comment'");
  fails_with(replace(kGood, R"("relayfleet-scenario")", R"("relayfleet-plan")"), "'format'");
  fails_with(replace(kGood, R"("depot": [5, 5],)", R"("depot": [5, 5])"), ":5:3:");  // syntax: the next key
}

TEST_CASE("scenario JSON limits: version 2 keys, refused in version 1 and checked", "[io][json][limits]") {
  const std::string v2 = replace(kGood, R"("version": 1)", R"("version": 2)");
  const Scenario s = read_scenario(replace(v2, R"("goals": [[1, 1], [9, 1]])",
                                           R"("goals": [[1, 1], [9, 1]], "range": [30, 40.5], "deadline": 600)"));
  CHECK(s.range == std::vector<double>{30, 40.5});
  CHECK(s.deadline == 600);
  CHECK(read_scenario(replace(v2, R"("service_time": 2,)", R"("service_time": 2, "range": 25,)")).range ==
        std::vector<double>{25, 25});

  auto fails_with = [](const std::string& text, const std::string& key, const std::string& part) {
    const std::string what = testing::input_error_of([&] { read_scenario(text); }).what();
    INFO(what);
    CHECK_THAT(what, Contains("s.json:"));
    CHECK_THAT(what, Contains("'" + key + "'"));
    CHECK_THAT(what, Contains(part));
  };
  // Version 1 knows no limits: its zones, range or deadline are refused, never ignored.
  fails_with(replace(kGood, R"("service_time": 2,)", R"("service_time": 2, "zones": "voronoi",)"),
             "zones", "version-2 key");
  fails_with(replace(kGood, R"("service_time": 2,)", R"("service_time": 2, "range": 50,)"), "range",
             "version-2 key");
  fails_with(replace(kGood, R"("service_time": 2,)", R"("service_time": 2, "deadline": 50,)"),
             "deadline", "version-2 key");
  // One range per robot or one for the fleet; two robots here.
  fails_with(replace(v2, R"("service_time": 2,)", R"("service_time": 2, "range": [30, 40, 50],)"),
             "range", "got a list of 3");
  fails_with(replace(v2, R"("service_time": 2,)", R"("service_time": 2, "range": [30, -1],)"),
             "range[1]", "> 0");
  fails_with(replace(v2, R"("service_time": 2,)", R"("service_time": 2, "deadline": 0,)"), "deadline",
             "> 0");
  fails_with(replace(v2, R"("service_time": 2,)", R"("service_time": 2, "zones": {"grid": [2, 1]},)"),
             "zones", "expected voronoi or a list");
}

TEST_CASE("plan JSON round-trips exactly", "[io][json]") {
  const auto scenarios = testing::sampled_scenarios(1);
  for (const Scenario& s : scenarios) {
    Plan p = baselines::plan_hungarian_batched(s, {});
    p.method = "hungarian-batched";
    p.params = {{"return", false}, {"iterations", 5000LL}, {"lambda_svc", 1.0}, {"tour", std::string("mst")}};
    p.relays = {{1.5, 2.25}};
    p.trunk = {{0, 1, 3}};
    const std::string text = io::plan_to_json(p);
    const Plan back = io::plan_from_doc(io::parse_json(text, "p.json"));
    CHECK(io::plan_to_json(back) == text);
    CHECK(back.timelines.size() == p.timelines.size());
    CHECK(back.predicted.fleet_distance == p.predicted.fleet_distance);
    CHECK(back.params == p.params);
  }
}

TEST_CASE("plan JSON: the budget round-trips and a bad one is refused", "[io][json][budget]") {
  Plan p = baselines::plan_hungarian_batched(testing::sampled_scenarios(1).front(), {});
  p.budget = {7.5, "time_limit"};
  const std::string text = io::plan_to_json(p);
  CHECK_THAT(text, Contains(R"("budget": {"time_limit":7.5,"stopped":"time_limit"})"));
  const Plan back = io::plan_from_doc(io::parse_json(text, "p.json"));
  CHECK(back.budget.time_limit == 7.5);
  CHECK(back.budget.stopped == "time_limit");
  // Without a budget (a plan written elsewhere) the key is absent and reads back empty.
  p.budget = {};
  CHECK_FALSE(Contains("budget").match(io::plan_to_json(p)));
  CHECK(io::plan_from_doc(io::parse_json(io::plan_to_json(p), "p.json")).budget.stopped.empty());
  try {
    io::plan_from_doc(io::parse_json(replace(text, R"("stopped":"time_limit")", R"("stopped":"soon")"), "p.json"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("budget.stopped"));
    CHECK_THAT(e.what(), Contains("expected converged, time_limit or complete"));
  }
}

TEST_CASE("bad plan JSON is refused with its location", "[io][json]") {
  const std::string good = R"({"format": "relayfleet-plan", "version": 1, "method": "x",
    "predicted": {"fleet_distance": 0, "makespan": 0, "packages_per_km": 0, "handoffs": 0,
                  "robot_distance": [0]},
    "timelines": [{"robot": 0, "actions": [
      {"kind": "travel", "to": [1, 1], "packages": [], "relay": -1, "t_start": 0, "t_end": 1}]}]})";
  CHECK(io::plan_from_doc(io::parse_json(good, "p.json")).timelines.size() == 1);
  try {
    io::plan_from_doc(io::parse_json(replace(good, R"("travel")", R"("teleport")"), "p.json"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("p.json:5:"));
    CHECK_THAT(e.what(), Contains("timelines[0].actions[0].kind"));
  }
}

TEST_CASE("plan JSON: the reason kind round-trips as version 2 and a bad one is refused",
          "[io][json]") {
  Plan plan = baselines::plan_hungarian_batched(testing::sampled_scenarios(1).front(), {});
  CHECK_THAT(io::plan_to_json(plan), Contains("\"version\": 1,"));  // no version-2 key
  plan.status = PlanStatus::kInfeasible;
  plan.reason = "goal 3 is far";
  plan.reason_kind = ReasonKind::kRange;
  plan.unserved = {3};
  const std::string text = io::plan_to_json(plan);
  CHECK_THAT(text, Contains("\"version\": 2,"));
  CHECK_THAT(text, Contains("\"reason_kind\": \"range\""));
  const Plan back = io::plan_from_doc(io::parse_json(text, "p.json"));
  CHECK(back.reason_kind == ReasonKind::kRange);
  CHECK(io::plan_to_json(back) == text);
  try {
    io::plan_from_doc(io::parse_json(
        replace(text, "\"reason_kind\": \"range\"", "\"reason_kind\": \"battery\""), "p.json"));
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().key == "reason_kind");
    CHECK_THAT(e.what(), Contains("expected range, deadline, zone, makespan or method"));
  }
  // A version-1 file has no version-2 key.
  CHECK_THROWS_WITH(io::plan_from_doc(io::parse_json(
                        replace(text, "\"version\": 2", "\"version\": 1"), "p.json")),
                    Contains("'reason_kind' is a version-2 key; this file says version 1"));
  for (ReasonKind k : {ReasonKind::kNone, ReasonKind::kRange, ReasonKind::kDeadline,
                       ReasonKind::kZone, ReasonKind::kMakespan, ReasonKind::kMethod}) {
    ReasonKind again = ReasonKind::kMethod;
    CHECK(parse_reason_kind(to_string(k), &again));
    CHECK(again == k);
  }
}
