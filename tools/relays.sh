#!/usr/bin/env bash
# Run the relay study (configs/relays.yaml), build its report, run the PDPT benchmark (its record
# in docs/figures/bench/pdpt-relay.md), and write docs/relays.md (the introduction
# docs/relays-intro.md, the PDPT summary, then the report) with its figures in
# docs/figures/relays/. The batch is resumable: rerun after an interruption.
# --keep-pdpt (first argument): keep the PDPT record that is there instead of running the
# benchmark again (about 30 minutes on 2 cores). Other arguments go to `relayfleet batch` (for
# example --threads 8). The batch folder's
# machine.md (tools/machine_stamp.sh) says who ran it, when and where; the report ends with it.
# The study is accepted only when every run was simulated and passed its check: otherwise the
# report is still written to out/relays-report, docs/ is left as it was, and the script exits 3.
set -euo pipefail
cd "$(dirname "$0")/.."
keep_pdpt=0
if [[ "${1:-}" == "--keep-pdpt" ]]; then
  keep_pdpt=1
  shift
fi
pdpt_record=docs/figures/bench/pdpt-relay.md
if ((keep_pdpt)) && [[ ! -f "$pdpt_record" ]]; then
  echo "relays: --keep-pdpt, but there is no $pdpt_record to keep" >&2
  exit 2
fi
tools/setup.sh
tools/build.sh
# The batch exits 3 when its table is complete but some run failed its check; the report below
# counts those runs, so carry on to it.
batch=0
tools/machine_stamp.sh out/relays tools/relays.sh "$@"
build/relayfleet batch configs/relays.yaml -o out/relays "$@" || batch=$?
if ((batch != 0 && batch != 3)); then
  echo "relays: the batch failed (exit $batch); rerun to resume" >&2
  exit "$batch"
fi
report=0
build/relayfleet report out/relays -o out/relays-report --require-checks || report=$?
if ((report == 3)); then
  echo "relays: FAILED: not every run passed its check (counts above and in the section Checks" \
       "of out/relays-report/report.md); docs/relays.md not updated" >&2
  exit 3
elif ((report != 0)); then
  echo "relays: the report failed (exit $report)" >&2
  exit "$report"
fi
if ((!keep_pdpt)); then
  # Written atomically by the bench: an interrupted run leaves the old record.
  build/relayfleet bench pdpt --time-limit 10 --threads "$(nproc)" --markdown "$pdpt_record"
fi
{
  cat docs/relays-intro.md
  echo
  echo "## The PDPT benchmark"
  echo
  echo "The summary of [figures/bench/pdpt-relay.md](figures/bench/pdpt-relay.md) (its head names"
  echo "the command, the date, the commit and the machine; per instance figures are there):"
  echo
  echo '```text'
  sed -n '/^method  *requests  *instances/,/^```/p' "$pdpt_record" | sed '$d'
  echo '```'
  echo
  sed 's|](figures/|](figures/relays/|; s|^# Report: relays|## The report|' out/relays-report/report.md
} > docs/relays.md.tmp
mv docs/relays.md.tmp docs/relays.md
rm -rf docs/figures/relays
mkdir -p docs/figures/relays
cp out/relays-report/figures/*.png out/relays-report/figures/*.svg docs/figures/relays/
echo "relays: every run passed its check; docs/relays.md and docs/figures/relays/ updated"
