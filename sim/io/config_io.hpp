#pragma once
// The simulator's and the check's settings read from a document (`sim:` and `check:` in run and
// batch files, the `config` of a log header). Each key's name, range and unit is declared once,
// in sim_number_keys(), which the command line's flags use too.

#include <string>
#include <vector>

#include "planner/io/fields.hpp"
#include "sim/check.hpp"
#include "sim/config.hpp"

namespace relayfleet::sim::io {

/// One numeric SimConfig field.
struct SimNumberKey {
  const char* key;                 // as in files, e.g. "dt"; the flag is --dt
  double SimConfig::*member;
  relayfleet::io::Range range;     // accepted values and unit
  const char* doc;                 // one line for --help
};

/// Every numeric SimConfig field, in the order logs write them.
const std::vector<SimNumberKey>& sim_number_keys();
/// The SimConfig keys, numeric ones and "collisions".
std::vector<std::string> sim_config_keys();

/// Reads a `sim:` mapping: absent keys keep their defaults (docs/simulator.md).
SimConfig sim_config_from(const relayfleet::io::Fields& f);
/// Reads the `config` of a log header, where every key must be present.
SimConfig logged_sim_config_from(const relayfleet::io::Fields& f);

/// Reads a `check:` mapping {tol_distance, tol_makespan} (relative tolerances, both 0.01 when
/// absent).
CheckTolerances check_tolerances_from(const relayfleet::io::Fields& f);
/// The keys of a `check:` mapping.
std::vector<std::string> check_keys();

}  // namespace relayfleet::sim::io
