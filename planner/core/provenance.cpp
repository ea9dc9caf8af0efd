#include "planner/core/provenance.hpp"

#include <cstdio>

#include "planner/core/error.hpp"

namespace relayfleet {

std::string hash_text(std::uint64_t hash) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

void require_tie(const InputTie& tie) {
  if (tie.recorded == 0 || tie.actual == 0 || tie.recorded == tie.actual) return;
  std::string text = tie.file + " " + tie.recorded_as + " " + hash_text(tie.recorded) + " but " +
                     tie.input + " " + tie.actual_as + " " + hash_text(tie.actual) +
                     ": they do not belong together";
  if (!tie.hint.empty()) text += "; " + tie.hint;
  throw InputError({tie.file, 0, 0, tie.key}, text);
}

}  // namespace relayfleet
