#!/usr/bin/env bash
# Run the obstacle study (configs/obstacles.yaml) and its report, the shortest-path benchmark
# (its record in docs/figures/bench/paths.md), and write docs/obstacles.md (the introduction
# docs/obstacles-intro.md, the benchmark's tables, then the report) with its figures in
# docs/figures/obstacles/. The batch is resumable: rerun after an interruption. Arguments go to
# `relayfleet batch` (for example --threads 8). The study is accepted only when every run was
# simulated and passed its check: otherwise docs/ is left as it was and the script exits 3.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
batch=0
tools/machine_stamp.sh out/obstacles tools/obstacles.sh "$@"
build/relayfleet batch configs/obstacles.yaml -o out/obstacles "$@" || batch=$?
if ((batch != 0 && batch != 3)); then
  echo "obstacles: the batch failed (exit $batch); rerun to resume" >&2
  exit "$batch"
fi
report=0
build/relayfleet report out/obstacles -o out/obstacles-report --require-checks || report=$?
if ((report == 3)); then
  echo "obstacles: FAILED: not every run passed its check (see the section Checks of" \
       "out/obstacles-report/report.md); docs/obstacles.md not updated" >&2
  exit 3
elif ((report != 0)); then
  echo "obstacles: the report failed (exit $report)" >&2
  exit "$report"
fi
record=docs/figures/bench/paths.md
build/relayfleet bench paths --markdown "$record"
{
  cat docs/obstacles-intro.md
  echo
  echo "## Shortest paths and planning times on the MovingAI warehouse"
  echo
  echo "From [figures/bench/paths.md](figures/bench/paths.md) (its head names the command, the"
  echo "date, the commit and the machine):"
  echo
  echo '```text'
  sed -n '/^Shortest paths:/,/^```/p' "$record" | sed '$d'
  echo '```'
  echo
  sed 's|](figures/|](figures/obstacles/|; s|^# Report: obstacles|## The report|' \
    out/obstacles-report/report.md
} > docs/obstacles.md.tmp
mv docs/obstacles.md.tmp docs/obstacles.md
rm -rf docs/figures/obstacles
mkdir -p docs/figures/obstacles
cp out/obstacles-report/figures/*.png out/obstacles-report/figures/*.svg docs/figures/obstacles/
echo "obstacles: every run passed its check; docs/obstacles.md and docs/figures/obstacles/ updated"
