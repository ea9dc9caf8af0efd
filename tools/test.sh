#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite. Extra arguments go to ctest:
# tools/test.sh -LE slow runs the fast suite (a few minutes), -L slow only the tests labelled
# slow, -R validator the tests whose names match.
# tools/test.sh --sanitize builds build-sanitize/ (AddressSanitizer + UndefinedBehaviorSanitizer,
# docs/reliability.md) and runs the fast suite there (ctest -LE slow, plus any extra arguments).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
if [[ ${1:-} == --sanitize ]]; then
  shift
  tools/build.sh --sanitize
  source tools/sanitize_env.sh
  cd build-sanitize
  ctest --output-on-failure -j "$(nproc)" -LE slow "$@"
  exit
fi
tools/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" "$@"
