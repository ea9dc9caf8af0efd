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
source tools/study_steps.sh
checked_study obstacles tools/obstacles.sh "$@"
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
  record_block "$record" '^Shortest paths:'
  echo
  report_section obstacles
} > docs/obstacles.md.tmp
publish obstacles docs/obstacles.md
echo "obstacles: every run passed its check; docs/obstacles.md and docs/figures/obstacles/ updated"
