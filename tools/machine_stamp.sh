#!/usr/bin/env bash
# tools/machine_stamp.sh OUT COMMAND...: appends to OUT/machine.md which command started (or
# resumed) the batch in OUT, when (UTC), and on which machine (`relayfleet bench machine`, the one
# description every record of figures carries). `relayfleet report` puts the file in the report's
# section "Record", so a study's planner times name the machine they were taken on.
# Called by tools/paper.sh and tools/relays.sh just before their batch; run from the repository
# root after tools/build.sh ($RELAYFLEET names another relayfleet executable).
set -euo pipefail
out=$1
shift
mkdir -p "$out"
machine=$("${RELAYFLEET:-build/relayfleet}" bench machine)
{
  printf 'The batch was run (or resumed) by `%s` from %s:\n\n' "$*" "$(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  printf '%s\n\n' "$machine"
} >>"$out/machine.md"
