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
source tools/study_steps.sh
tools/machine_stamp.sh out/paper tools/paper.sh "$@"
build/relayfleet batch configs/paper.yaml -o out/paper "$@"
build/relayfleet report out/paper -o out/paper-report
{
  cat docs/results-intro.md
  report_section paper
} > docs/results.md.tmp
publish paper docs/results.md
echo "paper: docs/results.md and docs/figures/paper/ updated"
