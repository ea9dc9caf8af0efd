#include "tests/tools/report_support.hpp"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/scenarios.hpp"

namespace relayfleet::testing {

namespace fs = std::filesystem;

int sh_in_source(const std::string& cmd) {
  const int status = std::system(("cd '" RELAYFLEET_SOURCE_DIR "' && " + cmd).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

study::ResultRow report_row(const std::string& world, int trial, const std::string& method,
                            const std::string& status, double distance, int delivered,
                            double range_use, const std::string& check) {
  study::ResultRow r;
  r.world = world;
  r.trial = trial;
  r.seed = 1 + static_cast<std::uint64_t>(trial);
  r.method = method;
  r.method_name = method;
  r.packages = 4;
  r.robots = 2;
  r.status = status;
  r.fleet_distance = distance;
  r.makespan = 600.0 + 10.0 * trial;
  r.packages_per_km = 1000.0 * delivered / distance;
  r.lower_bound = 40.0;
  r.simulated = true;
  r.sim_fleet_distance = distance;
  r.sim_makespan = r.makespan;
  r.check = check;
  r.delivered = delivered;
  r.unserved = 4 - delivered;
  r.range_use = range_use;
  if (status != "ok") {
    r.reason = "robot 0 is planned beyond its range";
    r.reason_kind = "range";
  }
  if (study::is_ok_row(r)) r.gap = (distance - 40.0) / 40.0;
  return r;
}

std::string report_on(const std::string& name, const std::vector<study::ResultRow>& rows) {
  const std::string dir = temp_path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/results.csv") << study::rows_to_csv(rows);
  REQUIRE(sh_in_source("/usr/bin/python3 tools/report/report.py " + dir + "/results.csv -o " + dir +
                       "/report >/dev/null 2>&1") == 0);
  return dir + "/report";
}

CsvTable read_table(const std::string& path, int key) {
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<std::string> header;
  CsvTable out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::string k;
    for (int i = 0; i < key; ++i) k += (i ? "/" : "") + cells[i];
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i)
      out[k][header[i]] = cells[i];
  }
  return out;
}

double num(const std::map<std::string, std::string>& rec, const std::string& col) {
  REQUIRE(rec.count(col));
  return std::stod(rec.at(col));
}

}  // namespace relayfleet::testing
