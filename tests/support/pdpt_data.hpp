#pragma once
// The bundled PDPT benchmark (tests/data/pdpt/README.md), for tests: its files and the class a
// file name encodes.

#include <map>
#include <string>
#include <vector>

namespace relayfleet::testing {

/// tests/data/pdpt of the source tree.
std::string pdpt_dir();

/// Every instance file, sorted by name (full paths).
std::vector<std::string> pdpt_instance_files();

/// tests/data/pdpt/results-lyu-yu-2023.tsv.
std::string pdpt_results_file();

/// The no-transfer optimum of each 5- and 7-request instance (no-transfer-optima.tsv), by name.
std::map<std::string, double> pdpt_no_transfer_optima();

/// What "PDPT-R{n}-K{k}-T{t}-Q100-{i}.txt" says of its instance.
struct PdptClass {
  int requests = 0, vehicles = 0, stations = 0;
};
PdptClass pdpt_class(const std::string& name);

}  // namespace relayfleet::testing
