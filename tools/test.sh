#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite. Extra arguments go to ctest:
# tools/test.sh -LE slow runs the fast suite (a few minutes), -L slow only the tests labelled
# slow, -R validator the tests whose names match.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" "$@"
