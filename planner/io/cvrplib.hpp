#pragma once
// CVRPLIB files (docs/design.md §4, CVRP baseline benchmarks): instances (.vrp, TYPE CVRP with
// EDGE_WEIGHT_TYPE EUC_2D) and solutions (.sol). Node 1 of a .vrp file must be the depot; it
// becomes node 0 of the CvrpProblem, and .vrp node k becomes customer k - 1, which is also the
// customer numbering of .sol files.

#include <string>
#include <vector>

#include "planner/cvrp/problem.hpp"

namespace relayfleet::io {

struct CvrplibInstance {
  std::string name;           // NAME, or empty
  cvrp::CvrpProblem problem;  // coordinates set; distance_fn gives CVRPLIB's rounded distances
};

struct CvrplibSolution {
  std::vector<std::vector<int>> routes;  // customer ids as in the file (the problem's ids)
  double cost = 0.0;                     // the file's "Cost" line
};

/// CVRPLIB's EUC_2D edge length: the Euclidean distance rounded to the nearest integer.
double cvrplib_euc_2d(Vec2 a, Vec2 b);

/// Parses .vrp text; `file` names it in errors. Throws InputError{file, line, column, key}
/// for anything malformed or unsupported: an unknown or unsupported key (any EDGE_WEIGHT_TYPE
/// but EUC_2D, any TYPE but CVRP, DISTANCE, SERVICE_TIME, VEHICLES), a missing key or section,
/// a wrong number of entries, a non-number, a repeated or out-of-range node id, a depot other
/// than node 1, a negative demand or one above the capacity.
CvrplibInstance parse_cvrplib_instance(const std::string& text, const std::string& file);

/// Reads and parses the .vrp file at `path`.
CvrplibInstance read_cvrplib_instance(const std::string& path);

/// Parses .sol text ("Route #k: c1 c2 ..." lines, then "Cost N"). Throws InputError on any
/// other line, a non-number, a customer id < 1, an empty route, or a missing Cost line.
CvrplibSolution parse_cvrplib_solution(const std::string& text, const std::string& file);

/// Reads and parses the .sol file at `path`.
CvrplibSolution read_cvrplib_solution(const std::string& path);

}  // namespace relayfleet::io
