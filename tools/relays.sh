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
source tools/study_steps.sh
checked_study relays tools/relays.sh "$@"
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
  record_block "$pdpt_record" '^method  *requests  *instances'
  echo
  report_section relays
} > docs/relays.md.tmp
publish relays docs/relays.md
echo "relays: every run passed its check; docs/relays.md and docs/figures/relays/ updated"
