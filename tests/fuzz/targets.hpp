#pragma once
// The fuzz targets (docs/reliability.md): one plain function per input format, fed arbitrary
// bytes. A target returns normally when the input is read or refused with an InputError; any
// other exception, an assertion, a sanitizer report or a broken round trip is a finding. The same
// functions run under libFuzzer (tests/fuzz/fuzz_main.cpp) and, over the regression inputs in
// tests/data/fuzz/<target>/, in the ordinary test suite (tests/fuzz/test_regression.cpp).
#include <string>
#include <vector>

namespace relayfleet::fuzz {

/// One target: `name` is its executable (fuzz_<name>) and its folder under tests/data/fuzz/.
struct FuzzTarget {
  const char* name;
  void (*run)(const std::string& data);
};

/// Every target, in a fixed order.
const std::vector<FuzzTarget>& fuzz_targets();

/// The target called `name`, or nullptr.
const FuzzTarget* find_fuzz_target(const std::string& name);

// The targets (targets_io.cpp, target_plan_sim.cpp).
void fuzz_world_yaml(const std::string& data);      // parse_yaml, load_world, a small sample
void fuzz_run_config(const std::string& data);      // parse_yaml, run_config_from_doc
void fuzz_batch_config(const std::string& data);    // parse_yaml, batch_config_from_doc
void fuzz_scenario_json(const std::string& data);   // scenario_from_doc, round trip
void fuzz_plan_json(const std::string& data);       // plan_from_doc, round trip
void fuzz_sim_log(const std::string& data);         // log_from_jsonl, round trip
void fuzz_summary_json(const std::string& data);    // summary_from_doc, round trip
void fuzz_cvrplib(const std::string& data);         // .vrp and .sol parsers on the same bytes
void fuzz_results_journal(const std::string& data); // journal rows, merge, CSV
void fuzz_plan_sim(const std::string& data);        // plan JSON -> validator + simulator

/// Aborts with `what` on stderr when `ok` is false: a broken invariant is a finding.
void require_invariant(bool ok, const char* target, const std::string& what);

}  // namespace relayfleet::fuzz
