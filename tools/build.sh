#!/usr/bin/env bash
# Configure and build relayfleet into build/ (Release unless BUILD_TYPE says otherwise).
# tools/build.sh --sanitize builds instead into build-sanitize/ with clang: AddressSanitizer +
# UndefinedBehaviorSanitizer at -O1 -g, and the libFuzzer targets (docs/reliability.md).
# WERROR=1 turns every compiler warning into an error (CI builds both compilers that way).
set -euo pipefail
cd "$(dirname "$0")/.."
options=()
if command -v ccache >/dev/null; then
  # Paths below the source root are hashed relative to it, so two checkouts share the cache.
  export CCACHE_BASEDIR=$PWD
  options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
options+=(-DRELAYFLEET_WERROR="$([[ ${WERROR:-0} == 1 ]] && echo ON || echo OFF)")
if [[ ${1:-} == --sanitize ]]; then
  cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DRELAYFLEET_FUZZ=ON "${options[@]}" >/dev/null
  cmake --build build-sanitize -j "$(nproc)"
  exit
fi
build_type=${BUILD_TYPE:-Release}
# The Python module is built for Debian's interpreter, which has python3-numpy (tools/setup.sh),
# whatever python3 comes first on PATH; PYTHON=... names another.
options+=(-DPython3_EXECUTABLE="${PYTHON:-/usr/bin/python3}")
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" "${options[@]}" >/dev/null
cmake --build build -j "$(nproc)"
