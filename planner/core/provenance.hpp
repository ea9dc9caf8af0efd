#pragma once
// Inputs that belong together (docs/formats.md, "Provenance"): a plan records the hash of the
// scenario it was made for, a log and a summary the hashes of their plan and scenario. The hashes
// are of the files' JSON and so are computed in the I/O layer (planner/io/hashes.hpp); here are
// the comparison and the message every command gives when two inputs do not belong together.

#include <cstdint>
#include <string>

namespace relayfleet {

/// One recorded tie: `file` records under `key` the hash `recorded` of the input it was made
/// from; `input` is that input as given on the command line, with hash `actual`. The message
/// reads "<file> <recorded_as> <recorded> but <input> <actual_as> <actual>".
struct InputTie {
  std::string file;            // the file that records the hash, e.g. "other-plan.json"
  std::string key;             // the key it is recorded under, e.g. "scenario_hash"
  std::string recorded_as;     // e.g. "was planned for scenario"
  std::uint64_t recorded = 0;  // 0 = not recorded (a file older than the key): not compared
  std::string input;           // the input given with it, e.g. "h1.json"
  std::uint64_t actual = 0;    // 0 = unknown: not compared
  std::string actual_as = "is";
  std::string hint{};  // appended after "; " when not empty
};

/// Throws InputError at tie.file and tie.key when both hashes are known and differ, e.g.
/// "other-plan.json was planned for scenario 3f2a... but h1.json is 9c41...; ...".
void require_tie(const InputTie& tie);

/// A hash as the messages write it: 16 hexadecimal digits.
std::string hash_text(std::uint64_t hash);

}  // namespace relayfleet
