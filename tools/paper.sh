#!/usr/bin/env bash
# Reproduce docs/results.md: run the paper's study (configs/paper.yaml), build its report, and
# copy the report and its figures into docs/. Resumable: rerun after an interruption. The batch
# folder's machine.md (tools/machine_stamp.sh) says who ran it, when and where; the report ends
# with it.
# Extra arguments go to `relayfleet batch` (for example --threads 8).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
tools/machine_stamp.sh out/paper tools/paper.sh "$@"
build/relayfleet batch configs/paper.yaml -o out/paper "$@"
build/relayfleet report out/paper -o out/paper-report
{
  cat docs/results-intro.md
  sed 's|](figures/|](figures/paper/|; s|^# Report: paper|## The report|' out/paper-report/report.md
} > docs/results.md.tmp
mv docs/results.md.tmp docs/results.md
rm -rf docs/figures/paper
mkdir -p docs/figures/paper
cp out/paper-report/figures/*.png out/paper-report/figures/*.svg docs/figures/paper/
echo "paper: docs/results.md and docs/figures/paper/ updated"
