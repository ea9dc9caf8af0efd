#pragma once
// Files the executable ships with (the report script, the bundled worlds and configs, the
// CVRPLIB and PDPT benchmark instances), found beside the executable: `<bin>/../share/relayfleet` once
// installed, `<build>/share/relayfleet` in a build tree (CMake copies them there on every build).

#include <string>

namespace relayfleet::cli {

/// The folder holding report/, worlds/, configs/, cvrplib/ and pdpt/: $RELAYFLEET_SHARE_DIR when set,
/// else the first of the places above that exists. Throws std::runtime_error when none does.
std::string share_dir();

/// share_dir() + "/" + relative.
std::string share_path(const std::string& relative);

}  // namespace relayfleet::cli
