// The loader targets (docs/reliability.md): each reads the bytes the way the command line reads
// the file, and where a writer exists checks that what it writes reads back to the same bytes.
#include <cstdio>
#include <cstdlib>

#include "planner/core/error.hpp"
#include "planner/io/cvrplib.hpp"
#include "planner/io/json_doc.hpp"
#include "planner/io/plan_json.hpp"
#include "planner/io/scenario_json.hpp"
#include "planner/io/world_yaml.hpp"
#include "planner/io/yaml_doc.hpp"
#include "planner/world/world.hpp"
#include "sim/io/log_jsonl.hpp"
#include "tests/fuzz/targets.hpp"
#include "tools/study/config.hpp"
#include "tools/study/results.hpp"

namespace relayfleet::fuzz {
namespace {

// Config files name worlds relative to their own folder; placing the fuzzed file in configs/
// lets the seed configs' "../worlds/..." paths resolve.
const std::string kConfigFile = std::string(RELAYFLEET_SOURCE_DIR) + "/configs/fuzz-input.yaml";

// Sampling draws every point: beyond this many robots or goals the run would measure the
// sampler's speed, not the loader's correctness (counts are the loader's limits to refuse).
constexpr int kMaxSampledPoints = 200;

// Runs `body`; an InputError is the normal refusal of bad input.
template <typename Body>
void refusing_bad_input(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  }
}

}  // namespace

void require_invariant(bool ok, const char* target, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_%s: invariant broken: %s\n", target, what.c_str());
  std::abort();
}

void fuzz_world_yaml(const std::string& data) {
  refusing_bad_input([&] {
    const world::World w = io::load_world(io::parse_yaml(data, "fuzz.yaml"));
    if (world::robot_count(w) > kMaxSampledPoints || w.goals.count > kMaxSampledPoints) return;
    const Scenario s = world::sample_scenario(w, 1);
    io::require_usable(s, nullptr, "fuzz.yaml");
  });
}

void fuzz_run_config(const std::string& data) {
  refusing_bad_input([&] { study::run_config_from_doc(io::parse_yaml(data, kConfigFile)); });
}

void fuzz_batch_config(const std::string& data) {
  refusing_bad_input([&] { study::batch_config_from_doc(io::parse_yaml(data, kConfigFile)); });
}

void fuzz_scenario_json(const std::string& data) {
  refusing_bad_input([&] {
    const io::Document doc = io::parse_json(data, "fuzz.json");
    const Scenario s = io::scenario_from_doc(doc);
    io::require_servable(s, &doc, "fuzz.json");
    const std::string text = io::scenario_to_json(s);
    const Scenario again = io::scenario_from_doc(io::parse_json(text, "written.json"));
    require_invariant(io::scenario_to_json(again) == text, "scenario_json",
                      "a written scenario reads back differently:\n" + text);
  });
}

void fuzz_plan_json(const std::string& data) {
  refusing_bad_input([&] {
    const Plan plan = io::plan_from_doc(io::parse_json(data, "fuzz.json"));
    const std::string text = io::plan_to_json(plan);
    const Plan again = io::plan_from_doc(io::parse_json(text, "written.json"));
    require_invariant(io::plan_to_json(again) == text, "plan_json",
                      "a written plan reads back differently:\n" + text);
  });
}

void fuzz_sim_log(const std::string& data) {
  refusing_bad_input([&] {
    const sim::SimLog log = sim::io::log_from_jsonl(data, "fuzz.jsonl");
    const std::string text = sim::io::log_to_jsonl(log);
    const sim::SimLog again = sim::io::log_from_jsonl(text, "written.jsonl");
    require_invariant(sim::io::log_to_jsonl(again) == text, "sim_log",
                      "a written log reads back differently:\n" + text);
  });
}

void fuzz_summary_json(const std::string& data) {
  refusing_bad_input([&] {
    const sim::SimSummary summary = sim::io::summary_from_doc(io::parse_json(data, "fuzz.json"));
    const std::string text = sim::io::summary_to_json(summary);
    const sim::SimSummary again = sim::io::summary_from_doc(io::parse_json(text, "written.json"));
    require_invariant(sim::io::summary_to_json(again) == text, "summary_json",
                      "a written summary reads back differently:\n" + text);
  });
}

void fuzz_cvrplib(const std::string& data) {
  // One target for both readers: they share the tokenizer, and each refuses the other's files
  // at the first line, so both kinds of seed reach the reader they are for.
  refusing_bad_input([&] { io::parse_cvrplib_instance(data, "fuzz.vrp"); });
  refusing_bad_input([&] { io::parse_cvrplib_solution(data, "fuzz.sol"); });
}

void fuzz_results_journal(const std::string& data) {
  refusing_bad_input([&] {
    const std::vector<study::ResultRow> rows = study::journal_from_text(data, "results.jsonl");
    // A journal merged with itself is the journal without its repeated keys.
    const std::vector<study::ResultRow> merged = study::merge_rows({rows, rows}, {"a", "b"});
    require_invariant(merged.size() <= rows.size(), "results_journal",
                      "merging a journal with itself added rows");
    std::string jsonl;
    for (const study::ResultRow& r : rows) jsonl += study::row_to_jsonl(r);
    const std::vector<study::ResultRow> again = study::journal_from_text(jsonl, "written.jsonl");
    require_invariant(study::rows_to_csv(again) == study::rows_to_csv(rows), "results_journal",
                      "written rows read back differently:\n" + jsonl);
  });
}

}  // namespace relayfleet::fuzz
