// Method budgets (docs/budgets.md): the time limit every searching method takes, the
// clock its solves share, and what a plan records of how its search ended.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "planner/baselines/cvrp_trips.hpp"
#include "planner/check/validator.hpp"
#include "planner/methods/registry.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

// `goals` uniform goals and 10 robots in a 600 m square around a central depot, capacity 4.
Scenario uniform_scenario(int goals, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 600.0);
  std::vector<Vec2> g, r;
  for (int i = 0; i < goals; ++i) g.push_back({u(rng), u(rng)});
  for (int i = 0; i < 10; ++i) r.push_back({u(rng), u(rng)});
  return testing::hand_scenario(testing::rectangle(600, 600), {300, 300}, g, r, 4);
}

methods::ParamValues params_of(const methods::MethodInfo& m, const ParamList& given) {
  std::vector<methods::ParamProblem> problems;
  const methods::ParamValues v = methods::resolve_params(m, given, &problems);
  REQUIRE(problems.empty());
  return v;
}

const methods::MethodInfo& method(const char* name) {
  const methods::MethodInfo* m = methods::find_method(name);
  REQUIRE(m != nullptr);
  return *m;
}

}  // namespace

TEST_CASE("budget: auto is 5 s plus 1 s per 400 goals, at most 50 s", "[budget][methods]") {
  CHECK(methods::auto_time_limit(uniform_scenario(0, 1)) == 5.0);
  CHECK(methods::auto_time_limit(uniform_scenario(400, 1)) == 6.0);
  CHECK(methods::auto_time_limit(uniform_scenario(1000, 1)) == 7.5);
  Scenario big = uniform_scenario(0, 1);
  big.goals.assign(20000, {1, 1});
  CHECK(methods::auto_time_limit(big) == 50.0);
}

TEST_CASE("budget: the methods that search take time_limit, auto by default", "[budget][methods]") {
  const Scenario s = uniform_scenario(40, 1);
  for (const auto& m : methods::all_methods()) {
    INFO(m.name);
    const bool searches = m.name == "cvrp" || m.name == "relay" || m.name == "pdp";
    CHECK((methods::find_param(m, "time_limit") != nullptr) == searches);
    const double limit = methods::time_limit_of(m, s, methods::default_params(m));
    CHECK(limit == (searches ? m.auto_scale * methods::auto_time_limit(s) : 0.0));
    // relay runs cvrp and pdp at their own auto limits, then searches.
    CHECK(m.auto_scale == (m.name == "relay" ? 3.0 : 1.0));
  }
}

TEST_CASE("budget: an iteration budget without a time limit is a run without one",
          "[budget][methods]") {
  for (const char* name : {"cvrp", "relay", "pdp"}) {
    INFO(name);
    const auto& m = method(name);
    CHECK(methods::default_params(m).is_word("time_limit", "auto"));
    CHECK(params_of(m, {{"iterations", 20LL}}).get_double("time_limit") == 0.0);
    // Both given: both hold, whichever comes first.
    CHECK(params_of(m, {{"iterations", 20LL}, {"time_limit", 3.0}}).get_double("time_limit") == 3.0);
    CHECK(params_of(m, {{"time_limit", 3.0}, {"iterations", 20LL}}).get_double("time_limit") == 3.0);
    CHECK(params_of(m, {{"time_limit", std::string("auto")}, {"iterations", 20LL}})
              .is_word("time_limit", "auto"));
  }
  std::vector<methods::ParamProblem> problems;
  methods::resolve_params(method("cvrp"), {{"time_limit", std::string("soon")}}, &problems);
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0].message, Catch::Contains("or auto"));
}

TEST_CASE("budget: a plan records its time limit and how its search ended", "[budget][methods]") {
  const Scenario s = uniform_scenario(300, 7);
  SECTION("no search") {
    const Plan p = methods::run_method(method("hungarian-batched"), s,
                                       methods::default_params(method("hungarian-batched")));
    CHECK(p.budget.stopped == "complete");
    CHECK(p.budget.time_limit == 0.0);
  }
  SECTION("converged on an iteration budget") {
    for (const char* name : {"cvrp", "relay"}) {
      INFO(name);
      const Plan p = methods::run_method(method(name), s, params_of(method(name), {{"iterations", 20LL}}));
      CHECK(p.budget.stopped == "converged");
      CHECK(p.budget.time_limit == 0.0);
    }
  }
  SECTION("stopped by a time limit far too short to converge: still every package, valid") {
    for (const char* name : {"cvrp", "relay"}) {
      INFO(name);
      const Plan p = methods::run_method(method(name), s, params_of(method(name), {{"time_limit", 1e-3}}));
      CHECK(p.budget.stopped == "time_limit");
      CHECK(p.budget.time_limit == 1e-3);
      CHECK(p.status == PlanStatus::kOk);
      CHECK(p.unserved.empty());
      CHECK(check::validate_plan(s, p).empty());
    }
  }
}

TEST_CASE("budget: the search reports its best cost as it goes", "[budget][methods]") {
  const Scenario s = uniform_scenario(200, 3);
  std::vector<SearchProgress> reports;
  const Plan p = methods::run_method(method("cvrp"), s, params_of(method("cvrp"), {{"iterations", 50LL}}),
                                     [&](const SearchProgress& r) { reports.push_back(r); });
  REQUIRE_FALSE(reports.empty());
  for (std::size_t i = 0; i < reports.size(); ++i) {
    CHECK(reports[i].stage == "route solver");
    CHECK(reports[i].limit == 0.0);
    CHECK(reports[i].best_cost > 0.0);
    if (i > 0) {
      CHECK(reports[i].elapsed >= reports[i - 1].elapsed);
      CHECK(reports[i].best_cost <= reports[i - 1].best_cost);  // one solve: the best only improves
    }
  }
  CHECK(p.budget.stopped == "converged");
}

TEST_CASE("budget: solves share the clock and never outlast it", "[budget][methods]") {
  const SearchClock none;
  CHECK_FALSE(none.limited());
  CHECK(std::isinf(none.remaining()));
  CHECK(none.share(4) == 0.0);
  CHECK_FALSE(none.expired());

  SearchClock clock(1000.0);
  CHECK(clock.share(4) <= 250.0);
  CHECK(clock.share(4) > 249.0);
  baselines::CvrpMethodParams p;
  p.clock = &clock;
  CHECK(baselines::solve_time_limit(p, 1) <= 1000.0);
  p.time_limit = 10.0;  // a call's own limit below the clock's share holds
  CHECK(baselines::solve_time_limit(p, 4) == 10.0);
  p.time_limit = 900.0;  // above it, the share holds
  CHECK(baselines::solve_time_limit(p, 4) <= 250.0);
  p.clock = nullptr;
  CHECK(baselines::solve_time_limit(p, 4) == 900.0);
  // Solves sharing one call's limit: an even share of the call's, within the method's clock.
  const SearchClock call(100.0);
  p.time_limit = 0.0;
  CHECK(baselines::shared_solve_time_limit(call, p, 4) <= 25.0);
  CHECK(baselines::shared_solve_time_limit(call, p, 4) > 24.0);
  CHECK(baselines::shared_solve_time_limit(SearchClock(), p, 4) == 0.0);  // no limit anywhere
  p.clock = &clock;
  CHECK(baselines::shared_solve_time_limit(SearchClock(), p, 4) <= 250.0);
  CHECK(baselines::shared_solve_time_limit(SearchClock(), p, 4) > 249.0);

  CHECK_FALSE(clock.stopped_by_time());
  clock.note_stopped_by_time();
  CHECK(clock.stopped_by_time());
  const SearchClock spent(1e-9);
  while (!spent.expired()) {
  }
  CHECK(spent.remaining() == 0.0);
  CHECK(spent.share(3) == 1e-3);  // a solve always gets a moment
}
