#pragma once
// The bad input catalog (docs/formats.md, "Bad input catalog"): one case per row of the table,
// each a set of generated files, a command line and what its error message must say.

#include <string>
#include <utility>
#include <vector>

namespace relayfleet::testing {

struct BadInputCase {
  std::string id;    // the first column of the docs table
  std::string kind;  // the file kind, as the table names it
  // Files written into the case's folder before the run: name -> content. A content of the form
  // "@sparse:<bytes>" makes a sparse file of that size (a huge file costs no disk).
  std::vector<std::pair<std::string, std::string>> files;
  // The command line after `relayfleet`; "{in}" is the case folder, "{out}" a fresh, empty folder
  // that must still be empty afterwards.
  std::string args;
  std::string file;       // what stderr must name first ("{in}/s.json", or a flag)
  int line = 0;           // 0: no line in the message
  int column = 0;         // 0: no column
  std::string key;        // the key path stderr names in quotes, "" for none
  std::string message;    // a part of the message ("{in}" as in `args`)
  bool resource = false;  // a resource limit: its refusal time is printed
};

/// Every case of the catalog, in the docs table's order.
std::vector<BadInputCase> bad_input_cases();

}  // namespace relayfleet::testing
