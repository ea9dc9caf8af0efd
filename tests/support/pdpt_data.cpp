#include "tests/support/pdpt_data.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace relayfleet::testing {

std::string pdpt_dir() { return RELAYFLEET_SOURCE_DIR "/tests/data/pdpt"; }

std::vector<std::string> pdpt_instance_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(pdpt_dir() + "/instances")) {
    if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string pdpt_results_file() { return pdpt_dir() + "/results-lyu-yu-2023.tsv"; }

std::map<std::string, double> pdpt_no_transfer_optima() {
  std::ifstream in(pdpt_dir() + "/no-transfer-optima.tsv");
  REQUIRE(in);
  std::map<std::string, double> optima;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    double value = 0.0;
    REQUIRE(fields >> name >> value);
    optima[name] = value;
  }
  return optima;
}

PdptClass pdpt_class(const std::string& name) {
  PdptClass c;
  REQUIRE(std::sscanf(name.c_str(), "PDPT-R%d-K%d-T%d-", &c.requests, &c.vehicles, &c.stations) ==
          3);
  return c;
}

}  // namespace relayfleet::testing
