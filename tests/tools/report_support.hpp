#pragma once
// What the report tests share: hand-made results rows, the report script run on them, and a
// reader for the small CSV tables it writes.

#include <map>
#include <string>
#include <vector>

#include "tools/study/results.hpp"

namespace relayfleet::testing {

/// Runs cmd with bash in the source tree; its exit code (-1 when it did not exit).
int sh_in_source(const std::string& cmd);

/// One run of `world` with 4 packages, 2 robots, lower bound 40 m and makespan 600 + 10 trial s;
/// simulated, with the given check, and the gap only when the row is ok (as make_row gives it).
study::ResultRow report_row(const std::string& world, int trial, const std::string& method,
                            const std::string& status, double distance, int delivered,
                            double range_use, const std::string& check = "pass");

/// Writes the rows as results.csv into a fresh folder named name, runs the report script from
/// the source tree on it, and returns the report folder.
std::string report_on(const std::string& name, const std::vector<study::ResultRow>& rows);

using CsvTable = std::map<std::string, std::map<std::string, std::string>>;
/// The records of a small CSV without quoting, keyed by the values of the first `key` columns
/// joined with '/'; each record maps column name to value.
CsvTable read_table(const std::string& path, int key);

/// The number in column col of a record (a test failure when the column is missing).
double num(const std::map<std::string, std::string>& rec, const std::string& col);

}  // namespace relayfleet::testing
