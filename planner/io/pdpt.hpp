#pragma once
// The PDPT benchmark (pickup and delivery with transfers; Rais et al. 2014, results of Lyu and
// Yu 2023; tests/data/pdpt/README.md): instance files read into a Scenario of the general form,
// and the published results table. The mapping is documented in docs/formats.md ("PDPT").

#include <map>
#include <string>

#include "planner/core/scenario.hpp"

namespace relayfleet::io {

/// Margin around the bounding box of an instance's points that makes the scenario's workspace:
/// this fraction of the box's larger side, at least kPdptMinMargin.
inline constexpr double kPdptMarginFraction = 0.05;
inline constexpr double kPdptMinMargin = 1.0;  // m

struct PdptInstance {
  std::string name;   // the file name without folders ("PDPT-R5-K2-T1-Q100-0.txt")
  Scenario scenario;  // request i = package i (origin p_i, goal d_i), vehicle k = robot k
};

/// Parses PDPT text; `file` names it in errors. The file holds the header "nr nv nt capacity",
/// their four integers, the header "node x y a b load" and one row per node: p0.. and d0.. for
/// the requests, o0.. and e0.. for the vehicles' starts and ends, t0.. for the transfer
/// stations, in any order. Throws InputError{file, line, column, key} for anything else: a
/// missing or repeated node, a wrong number of fields, a non-number, a time window other than
/// "0 999" (none), a pickup load outside 1..capacity, a delivery whose load is not minus its
/// pickup's, a non-zero load at a start, end or station, no transfer station (an empty list
/// would mean handoffs anywhere), a count above relayfleet's limits.
PdptInstance parse_pdpt_instance(const std::string& text, const std::string& file);

/// Reads and parses the PDPT file at `path`.
PdptInstance read_pdpt_instance(const std::string& path);

/// The best published value of one instance.
struct PdptBest {
  double objective = kUnlimited;  // m, the smallest objective of its rows; kUnlimited if none
  bool proven = false;            // some row is OPTIMAL with gap 0
};

/// Parses the results table (tab separated: Instance, Status, Objective, Gap, Time, Model; `#`
/// lines are comments): per instance name, the smallest objective of its rows and whether one
/// row proves it. Throws InputError{file, line, column, key} on a malformed row.
std::map<std::string, PdptBest> parse_pdpt_results(const std::string& text,
                                                   const std::string& file);

/// Reads and parses the results table at `path`.
std::map<std::string, PdptBest> read_pdpt_results(const std::string& path);

}  // namespace relayfleet::io
