#include "tools/relayfleet/resources.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace relayfleet::cli {

std::string share_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("RELAYFLEET_SHARE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot locate the relayfleet executable: " + ec.message());
  const fs::path bin = exe.parent_path();
  for (const fs::path& candidate : {bin / ".." / "share" / "relayfleet", bin / "share" / "relayfleet"}) {
    if (fs::is_directory(candidate / "report", ec)) return candidate.lexically_normal().string();
  }
  throw std::runtime_error("cannot find relayfleet's shared files beside " + exe.string() +
                           " (expected ../share/relayfleet or share/relayfleet; set "
                           "RELAYFLEET_SHARE_DIR to their folder)");
}

std::string share_path(const std::string& relative) {
  return (std::filesystem::path(share_dir()) / relative).string();
}

}  // namespace relayfleet::cli
