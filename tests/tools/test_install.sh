#!/usr/bin/env bash
# An installed copy works on its own: `cmake --install` into a fresh prefix, then, from an
# unrelated working directory and with nothing of the build or source tree on its paths, the
# installed relayfleet runs the bundled default config, a bundled batch study and its report.
# Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
bin=$prefix/bin/relayfleet
share=$prefix/share/relayfleet
for f in report/report.py configs/default.yaml configs/quick.yaml worlds/medium-balanced.yaml cvrplib/bks.csv; do
  [[ -f $share/$f ]] || { echo "not installed: share/relayfleet/$f" >&2; exit 1; }
done
mkdir "$work/cwd"
cd "$work/cwd"
run() { env -i PATH=/usr/bin:/bin HOME="$work" "$bin" "$@"; }
run --version | grep -q '^relayfleet [0-9]'
run run "$share/configs/default.yaml" --no-render -o run-out >run.txt 2>run.err
grep -q 'cvrp-all' run.txt
[[ -f run-out/comparison.csv && -f run-out/vcst-rcp/summary.json ]]
run batch "$share/configs/quick.yaml" -o batch-out --threads 2 >/dev/null 2>&1
run report batch-out -o report-out >/dev/null 2>&1
[[ -s report-out/report.md && -s report-out/report.html && -s report-out/summary.csv ]]
echo "installed copy: run, batch and report work from $prefix"
