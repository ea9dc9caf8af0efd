// Event-driven runs against fixed Box2D steps, and the log handed to a sink while the run goes.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/io/world_yaml.hpp"
#include "planner/methods/registry.hpp"
#include "planner/schedule/timeline_builder.hpp"
#include "planner/world/world.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tests/support/limit_cases.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/tampering.hpp"

using namespace relayfleet;
using relayfleet::testing::violations_text;

namespace {

Plan plan_of(const std::string& name, const Scenario& s) {
  const methods::MethodInfo* m = methods::find_method(name);
  REQUIRE(m != nullptr);
  std::vector<methods::ParamProblem> problems;
  // The route solver's default budget is for quality; a small one keeps the sweep quick.
  const ParamList given = name == "cvrp"  ? ParamList{{"iterations", 30LL}}
                          : name == "pdp" ? ParamList{{"iterations", 500LL}}
                          : name == "relay" ? ParamList{{"iterations", 50LL}}
                                          : ParamList{};
  const auto params = methods::resolve_params(*m, given, &problems);
  REQUIRE(problems.empty());
  return methods::run_method(*m, s, params);
}

sim::SimLog run(const Scenario& s, const Plan& plan, bool fixed_steps, sim::LogSink* sink = nullptr) {
  sim::SimConfig config;
  config.fixed_steps = fixed_steps;
  return sim::simulate(s, plan, config, sink);
}

std::map<std::string, int> event_kinds(const sim::SimLog& log) {
  std::map<std::string, int> kinds;
  for (const sim::SimEvent& e : log.events) ++kinds[e.kind == "violation" ? e.violation : e.kind];
  return kinds;
}

std::vector<Scenario> parity_scenarios() {
  std::vector<Scenario> out = testing::sampled_scenarios(1, 2);
  for (const std::string& file : testing::limit_world_files()) {
    out.push_back(world::sample_scenario(io::load_world_file(file), 1));
  }
  return out;
}

// Collects what a sink is given, in order.
struct Collect : sim::LogSink {
  std::vector<sim::SimEvent> events;
  std::vector<sim::PoseSample> samples;
  std::vector<double> times;  // of every line, events and poses alike
  std::vector<bool> is_event;
  void event(const sim::SimEvent& e) override {
    events.push_back(e);
    times.push_back(e.t);
    is_event.push_back(true);
  }
  void poses(const sim::PoseSample& p) override {
    samples.push_back(p);
    times.push_back(p.t);
    is_event.push_back(false);
  }
};

}  // namespace

TEST_CASE("sim stepping: event to event agrees with fixed Box2D steps for every method",
          "[sim][stepping][slow]") {
  double worst_distance = 0.0;
  double worst_makespan = 0.0;
  int compared = 0;
  for (const Scenario& s : parity_scenarios()) {
    for (const std::string& name : methods::method_names()) {
      INFO(name << " on " << s.world << " seed " << s.seed);
      const Plan plan = plan_of(name, s);
      REQUIRE(sim::steps_by_events(s, plan, {}));
      const sim::SimLog events = run(s, plan, false);
      const sim::SimLog fixed = run(s, plan, true);
      INFO("event to event: " << violations_text(events));
      INFO("fixed steps: " << violations_text(fixed));
      CHECK(events.summary.steps == 0);
      CHECK(fixed.summary.steps > 0);
      // The same things happen, as many times each.
      CHECK(event_kinds(events) == event_kinds(fixed));
      CHECK(events.summary.delivered == fixed.summary.delivered);
      CHECK(events.summary.violation_kinds == fixed.summary.violation_kinds);
      CHECK(events.summary.late == fixed.summary.late);
      // Box2D keeps positions in floats; the legs are exact.
      const double d = std::abs(events.summary.fleet_distance / fixed.summary.fleet_distance - 1.0);
      const double m = std::abs(events.summary.makespan - fixed.summary.makespan);
      CHECK(d < 1e-5);
      CHECK(m < 0.05);
      worst_distance = std::max(worst_distance, d);
      worst_makespan = std::max(worst_makespan, m);
      ++compared;
    }
  }
  WARN(compared << " runs: worst relative fleet distance difference " << worst_distance
                << ", worst makespan difference " << worst_makespan << " s");
}

TEST_CASE("sim stepping: tampered plans show the same violations either way", "[sim][stepping]") {
  const Scenario s = testing::sampled_scenarios(1, 1)[3];
  int tried = 0;
  for (const std::string name : {"vcst-rcp", "hungarian-batched"}) {
    const Plan plan = plan_of(name, s);
    for (const testing::Tampering& t : testing::tamperings()) {
      const std::optional<Plan> bad = t.apply(s, plan);
      if (!bad) continue;
      INFO(name << " tampered: " << t.name);
      const sim::SimLog events = run(s, *bad, false);
      const sim::SimLog fixed = run(s, *bad, true);
      INFO("event to event: " << violations_text(events));
      INFO("fixed steps: " << violations_text(fixed));
      CHECK(events.summary.violation_kinds.count(t.sim_kind) == 1);
      CHECK(events.summary.violation_kinds == fixed.summary.violation_kinds);
      CHECK(events.summary.delivered == fixed.summary.delivered);
      ++tried;
    }
  }
  CHECK(tried >= 20);
}

TEST_CASE("sim stepping: Box2D is stepped where contacts, acceleration or walls need it",
          "[sim][stepping]") {
  const Scenario s = testing::sampled_scenarios(1, 1)[0];
  Plan plan = plan_of("hungarian", s);
  sim::SimConfig config;
  CHECK(sim::steps_by_events(s, plan, config));
  config.fixed_steps = true;
  CHECK_FALSE(sim::steps_by_events(s, plan, config));
  config = {};
  config.collisions = true;
  CHECK_FALSE(sim::steps_by_events(s, plan, config));
  config = {};
  config.max_acceleration = 2.0;
  CHECK_FALSE(sim::steps_by_events(s, plan, config));
  // A waypoint beyond the workspace: the wall stops the robot there, which only Box2D knows.
  for (Action& a : plan.timelines[0].actions) {
    if (a.kind == ActionKind::kTravel) {
      a.to.x += 1e4;
      break;
    }
  }
  CHECK_FALSE(sim::steps_by_events(s, plan, {}));
  const sim::SimLog log = sim::simulate(s, plan, {});
  CHECK(log.summary.steps > 0);
  CHECK(log.summary.violations > 0);
}

TEST_CASE("sim stepping: a sink gets the log's lines in order, and the file its bytes",
          "[sim][stepping]") {
  const Scenario s = testing::sampled_scenarios(1, 1)[3];
  const Plan plan = plan_of("vcst-rcp", s);
  for (const int mode : {0, 1, 2}) {  // event to event, fixed steps, solid robots
    INFO("mode " << mode);
    sim::SimConfig config;
    config.fixed_steps = mode == 1;
    config.collisions = mode == 2;
    const sim::SimLog kept = sim::simulate(s, plan, config);
    Collect sink;
    const sim::SimLog streamed = sim::simulate(s, plan, config, &sink);
    CHECK(streamed.poses.empty());
    REQUIRE(sink.samples.size() == kept.poses.size());
    REQUIRE(sink.events.size() == kept.events.size());
    CHECK(sink.samples.size() > 100);
    // By time, and at equal times events before poses.
    bool ordered = true;
    for (std::size_t i = 1; i < sink.times.size(); ++i) {
      if (sink.times[i] < sink.times[i - 1] ||
          (sink.times[i] == sink.times[i - 1] && sink.is_event[i] && !sink.is_event[i - 1])) {
        ordered = false;
      }
    }
    CHECK(ordered);
    // The same log either way, so a LogFileWriter writes log_to_jsonl's bytes.
    sim::SimLog rebuilt = streamed;
    rebuilt.poses = sink.samples;
    CHECK(sim::io::log_to_jsonl(rebuilt) == sim::io::log_to_jsonl(kept));

    const std::string path = testing::temp_path("streamed.jsonl");
    {
      sim::io::LogFileWriter writer(path, sim::io::log_header(s, plan, config));
      const sim::SimLog log = sim::simulate(s, plan, config, &writer);
      // Nothing is in place before the summary.
      CHECK_FALSE(std::filesystem::exists(path));
      writer.finish(log.summary);
    }
    CHECK(testing::read_file(path) ==
          sim::io::log_to_jsonl(sim::io::stamped(kept, s, plan)));
  }
}

TEST_CASE("sim stepping: an unfinished log file leaves nothing behind", "[sim][stepping]") {
  const std::string path = testing::temp_path("unfinished.jsonl");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const auto files = [&] {
    int n = 0;
    for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++n;
    return n;
  };
  const int before = files();
  {
    sim::io::LogFileWriter writer(path, sim::SimLog{});
    sim::SimEvent e;
    e.kind = "finish";
    writer.event(e);
  }
  CHECK_FALSE(std::filesystem::exists(path));
  CHECK(files() == before);
}
