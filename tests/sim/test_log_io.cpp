#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "planner/baselines/hungarian.hpp"
#include "planner/core/error.hpp"
#include "planner/io/hashes.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/text_file.hpp"
#include "sim/io/log_jsonl.hpp"
#include "sim/simulate.hpp"
#include "tests/support/errors.hpp"
#include "tests/support/scenarios.hpp"

using namespace relayfleet;

namespace {

sim::SimLog sample_log() {
  const Scenario s = testing::hand_cases()[1].second;  // robots on one spot
  const Plan plan = baselines::plan_hungarian_batched(s, {});
  sim::SimLog log = sim::simulate(s, plan, {});
  log.scenario_hash = io::fnv1a64("scenario");
  log.plan_hash = 0xFFFFFFFFFFFFFFFFULL;  // the full unsigned range survives
  return log;
}

sim::SimLog log_with_violation() {
  Scenario s = testing::hand_cases()[0].second;
  Plan plan = baselines::plan_hungarian_batched(s, {});
  plan.method = "hungarian-batched";
  s.capacity = 1;
  return sim::simulate(s, plan, {});
}

/// The text with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The 1-based line number of the first line containing `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

}  // namespace

TEST_CASE("sim: a summary file records its run's hashes, the log's header alone holds them",
          "[sim][io][provenance]") {
  const Scenario s = testing::hand_cases()[1].second;
  Plan plan = baselines::plan_hungarian_batched(s, {});
  io::record_source(s, "", &plan);
  const sim::SimLog log = sim::io::stamped(sim::simulate(s, plan, {}), s, plan);
  CHECK(log.summary.plan_hash == io::plan_hash(plan));
  CHECK(log.summary.scenario_hash == io::scenario_hash(s));
  const std::string summary = sim::io::summary_to_json(log.summary);
  CHECK(summary.find("\"plan_hash\": " + std::to_string(io::plan_hash(plan))) != std::string::npos);
  const sim::SimSummary back = sim::io::summary_from_doc(io::parse_json(summary, "sum.json"));
  CHECK(back.plan_hash == log.summary.plan_hash);
  CHECK(sim::io::summary_to_json(back) == summary);
  const std::string text = sim::io::log_to_jsonl(log);
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  CHECK(last.find("hash") == std::string::npos);
  CHECK(sim::io::log_from_jsonl(text, "log.jsonl").summary.plan_hash == log.plan_hash);

  // check's tie: the summary of this plan's run, not of another plan's or scenario's.
  CHECK_NOTHROW(sim::io::require_summary_for(plan, "p.json", back, "sum.json"));
  Plan other = plan;
  other.predicted.fleet_distance += 1.0;
  const InputError e = testing::input_error_of(
      [&] { sim::io::require_summary_for(other, "other.json", back, "sum.json"); });
  CHECK(e.where().file == "sum.json");
  CHECK(e.where().key == "plan_hash");
  CHECK_THAT(e.detail(), Catch::Matchers::Contains("sum.json is a run of plan ") &&
                             Catch::Matchers::Contains(" but other.json is "));
  Plan elsewhere = plan;
  elsewhere.source.scenario_hash = 42;  // the same plan recorded for another scenario
  CHECK_THROWS_WITH(sim::io::require_summary_for(elsewhere, "p.json", back, "sum.json"),
                    Catch::Matchers::Contains("'scenario_hash'") &&
                        Catch::Matchers::Contains("but p.json was planned for scenario"));
  // A summary written before summaries recorded their plan is not checked.
  sim::SimSummary old = back;
  old.plan_hash = old.scenario_hash = 0;
  CHECK_NOTHROW(sim::io::require_summary_for(other, "other.json", old, "sum.json"));
  CHECK(sim::io::summary_to_json(old).find("hash") == std::string::npos);
}

TEST_CASE("sim: a log survives write, read, write byte for byte", "[sim][io]") {
  for (const sim::SimLog& log : {sample_log(), log_with_violation()}) {
    const std::string text = sim::io::log_to_jsonl(log);
    const sim::SimLog back = sim::io::log_from_jsonl(text, "log.jsonl");
    CHECK(sim::io::log_to_jsonl(back) == text);
    CHECK(back.events.size() == log.events.size());
    CHECK(back.poses.size() == log.poses.size());
    CHECK(back.plan_hash == log.plan_hash);
    CHECK(back.summary.violation_kinds == log.summary.violation_kinds);
    CHECK(back.summary.robot_distance == log.summary.robot_distance);
  }
  // The layout: header first, summary last, a line per event and per pose sample.
  const sim::SimLog log = sample_log();
  const std::string text = sim::io::log_to_jsonl(log);
  CHECK(text.rfind("{\"format\":\"relayfleet-simlog\",\"version\":1,", 0) == 0);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  CHECK(lines == 2 + log.events.size() + log.poses.size());
  const auto last = text.rfind('\n', text.size() - 2);
  CHECK(text.compare(last + 1, 17, "{\"type\":\"summary\"") == 0);
}

TEST_CASE("sim: log and summary files round-trip", "[sim][io]") {
  const sim::SimLog log = log_with_violation();
  const std::string log_path = testing::temp_path("log.jsonl");
  sim::io::save_log_file(log_path, log);
  CHECK(sim::io::log_to_jsonl(sim::io::load_log_file(log_path)) == sim::io::log_to_jsonl(log));

  const std::string summary_path = testing::temp_path("summary.json");
  sim::io::save_summary_file(summary_path, log.summary);
  const std::string text = io::read_text_file(summary_path);
  CHECK(text.find("\"format\": \"relayfleet-summary\"") != std::string::npos);
  for (const char* key : {"fleet_distance", "makespan", "delivered", "packages", "robot_distance",
                          "violations", "violation_kinds", "sim_seconds", "steps", "method"}) {
    CHECK(text.find("\"" + std::string(key) + "\"") != std::string::npos);
  }
  const sim::SimSummary back = sim::io::load_summary_file(summary_path);
  CHECK(sim::io::summary_to_json(back) == text);
  CHECK(back.violations == log.summary.violations);
  CHECK(back.method == "hungarian-batched");
}

TEST_CASE("sim: the log reader refuses other formats and newer versions", "[sim][io]") {
  const std::string text = sim::io::log_to_jsonl(sample_log());
  SECTION("newer version") {
    const std::string bad = replaced(text, "\"version\":1", "\"version\":2");
    try {
      sim::io::log_from_jsonl(bad, "run/log.jsonl");
      FAIL("accepted a newer version");
    } catch (const InputError& e) {
      CHECK(e.where().file == "run/log.jsonl");
      CHECK(e.where().line == 1);
      CHECK(e.where().key == "version");
      CHECK(std::string(e.what()).rfind("run/log.jsonl:1:", 0) == 0);
    }
  }
  SECTION("wrong format") {
    const std::string bad = replaced(text, "relayfleet-simlog", "relayfleet-plan");
    CHECK_THROWS_WITH(
        sim::io::log_from_jsonl(bad, "x.jsonl"),
        Catch::Matchers::StartsWith("x.jsonl:1:") && Catch::Matchers::Contains("'format'"));
  }
  SECTION("an unknown key on a later line names that line of the file") {
    const std::string bad =
        replaced(text, "\"type\":\"poses\",\"t\":", "\"type\":\"poses\",\"t\":\"x\",\"u\":");
    const int line = line_of(text, "\"type\":\"poses\"");
    REQUIRE(line > 1);
    try {
      sim::io::log_from_jsonl(bad, "x.jsonl");
      FAIL("accepted an unknown key");
    } catch (const InputError& e) {
      CHECK(e.where().line == line);
      CHECK(e.where().key == "u");
      CHECK_THAT(e.detail(), Catch::Matchers::Contains("unknown key 'u'"));
    }
  }
  SECTION("a syntax error names its line") {
    const int line = line_of(text, "\"type\":\"event\"");
    const std::string bad = replaced(text, "\"type\":\"event\"", "\"type\" \"event\"");
    try {
      sim::io::log_from_jsonl(bad, "x.jsonl");
      FAIL("accepted broken JSON");
    } catch (const InputError& e) {
      CHECK(e.where().line == line);
      CHECK(e.where().column > 1);
    }
  }
  SECTION("a log without its summary") {
    const std::string cut = text.substr(0, text.rfind("{\"type\":\"summary\""));
    CHECK_THROWS_AS(sim::io::log_from_jsonl(cut, "x.jsonl"), InputError);
  }
  SECTION("an unknown line type") {
    const std::string bad = replaced(text, "\"type\":\"event\"", "\"type\":\"evnt\"");
    CHECK_THROWS_WITH(sim::io::log_from_jsonl(bad, "x.jsonl"),
                      Catch::Matchers::Contains("expected event, poses or summary"));
  }
}

TEST_CASE("sim: the summary reader refuses a newer version", "[sim][io]") {
  const std::string text = sim::io::summary_to_json(sample_log().summary);
  const std::string bad = replaced(text, "\"version\": 1", "\"version\": 7");
  try {
    sim::io::summary_from_doc(io::parse_json(bad, "summary.json"));
    FAIL("accepted a newer version");
  } catch (const InputError& e) {
    CHECK(e.where().file == "summary.json");
    CHECK(e.where().line == 3);
    CHECK(e.where().key == "version");
  }
}

TEST_CASE("sim log: pose lines have the bytes nlohmann's serializer would give them", "[sim][io]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-2e3, 2e3);
  sim::SimLog log;
  log.robots = 4;
  for (int k = 0; k < 200; ++k) {
    sim::PoseSample p;
    p.t = k == 0 ? 0.0 : k * 0.5 + (k % 3 == 0 ? 1e-9 : 0.0);
    for (int r = 0; r < 4; ++r) {
      // Whole numbers, tiny and huge magnitudes, negative zero and plain ones.
      const double x = r == 0 ? std::round(coord(rng)) : r == 1 ? coord(rng) * 1e-7 : coord(rng);
      const double y = r == 2 ? -0.0 : r == 3 ? coord(rng) * 3e3 : coord(rng);
      p.pos.push_back({x, y});
      p.load.push_back((k + r) % 5);
    }
    log.poses.push_back(p);
  }
  const std::string text = sim::io::log_to_jsonl(log);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // header
  for (const sim::PoseSample& p : log.poses) {
    REQUIRE(std::getline(lines, line));
    nlohmann::ordered_json j;
    j["type"] = "poses";
    j["t"] = p.t;
    j["pos"] = nlohmann::ordered_json::array();
    for (const Vec2& q : p.pos) j["pos"].push_back(nlohmann::ordered_json::array({q.x, q.y}));
    j["load"] = p.load;
    CHECK(line == j.dump());
  }
  // And they read back to the same values.
  const sim::SimLog back = sim::io::log_from_jsonl(text, "log.jsonl");
  REQUIRE(back.poses.size() == log.poses.size());
  for (std::size_t k = 0; k < log.poses.size(); ++k) {
    CHECK(back.poses[k].t == log.poses[k].t);
    for (int r = 0; r < 4; ++r) CHECK(back.poses[k].pos[r] == log.poses[k].pos[r]);
  }
}
