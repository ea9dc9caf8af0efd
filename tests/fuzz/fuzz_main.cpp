// libFuzzer entry point of one target; RELAYFLEET_FUZZ_TARGET names it (tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const relayfleet::fuzz::FuzzTarget* target = [] {
    const auto* t = relayfleet::fuzz::find_fuzz_target(RELAYFLEET_FUZZ_TARGET);
    if (t == nullptr) {
      std::fprintf(stderr, "no fuzz target named %s\n", RELAYFLEET_FUZZ_TARGET);
      std::abort();
    }
    return t;
  }();
  target->run(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
