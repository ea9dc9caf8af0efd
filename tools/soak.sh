#!/usr/bin/env bash
# Crash and fault soak of `relayfleet batch` (docs/batch.md, "The soak"). Runs one small batch
#   (a) uninterrupted, as the reference;
#   (b) killed with SIGKILL at N seeded random moments spread over its run time, plus twice as
#       soon as its journal is complete (the final writes), resuming each time;
#   (c) stopped with SIGTERM, with SIGINT, and with SIGTERM twice;
#   (d) on a full disk: a small tmpfs (root, when mount works) and `ulimit -f`;
#   (e) in a folder that is read-only: a read-only bind mount (root) and a folder without write
#       permission (run as nobody through setpriv when root);
#   (f) twice on one folder: the second must refuse;
# and checks that every interrupted batch resumes to the reference table (every column but
# planner_seconds, the only wall-clock column of results.csv) with each run journalled once.
# Not part of the test suite (each behaviour has a ctest test of its own); a few minutes.
#
#   tools/soak.sh [--kills N] [--seed S] [--config BATCH.yaml] [--threads T] [--keep]
#
# Exits 1 when any part fails. Leaves its folders in /tmp when a part fails or with --keep.
set -uo pipefail
set -m  # background batches in their own process group, so SIGINT reaches them
cd "$(dirname "$0")/.."

kills=20
seed=1
config=configs/quick.yaml
threads=2
keep=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --kills) kills=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    *) echo "usage: tools/soak.sh [--kills N] [--seed S] [--config BATCH.yaml] [--threads T] [--keep]" >&2
       exit 2 ;;
  esac
done

bin=build/relayfleet
limit=300  # s: no single batch of the soak may take longer (it would be hung)
t_start=$EPOCHREALTIME
work=$(mktemp -d /tmp/relayfleet-soak.XXXXXX)
chmod 755 "$work"  # nobody must reach its folders in (e)
mounts=()
failures=0
summary=()

cleanup() {
  local m
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done
  jobs -p | xargs -r kill -9 2>/dev/null
}
trap cleanup EXIT

say() { echo "soak: $*"; }
elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }'; }
# record PART STATUS TEXT: one line of the final summary.
record() {
  summary+=("$(printf '  %-4s %-4s %s' "$1" "$2" "$3")")
  [[ $2 == FAIL ]] && failures=$((failures + 1))
  return 0
}
rows() { if [[ -f $1/results.jsonl ]]; then wc -l <"$1/results.jsonl"; else echo 0; fi; }
# wait_rows DIR N: until the journal has N rows (or 60 s).
wait_rows() {
  local i
  for ((i = 0; i < 12000; i++)); do
    [[ $(rows "$1") -ge $2 ]] && return 0
    sleep 0.005
  done
  return 1
}
# start_batch OUT [extra args]: the soak's batch into OUT in the background; $! is its pid.
start_batch() {
  local out=$1
  shift
  ( exec "$bin" batch "$config" -o "$out" --threads "$threads" "$@" 2>"$out.err" ) &
}
# batch OUT [extra args]: the soak's batch into OUT, stderr into OUT.err.
batch() {
  local out=$1
  shift
  timeout -s KILL $limit "$bin" batch "$config" -o "$out" --threads "$threads" "$@" 2>"$out.err"
}

# compare OUT: OUT's table against the reference's and its journal's rows; prints "exact" or
# the differences, returns non-zero on any.
compare() {
  /usr/bin/python3 - "$work/reference" "$1" <<'PY'
import csv, json, sys
ref, out = sys.argv[1], sys.argv[2]
wall = {"planner_seconds"}  # results.csv's wall-clock columns: excluded from the comparison
problems = []
def table(folder):
    with open(folder + "/results.csv", newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if name not in wall]
    return [[row[i] for i in keep] for row in rows], [rows[0][i] for i in keep]
try:
    want, names = table(ref)
    got, _ = table(out)
    if len(got) != len(want):
        problems.append(f"{len(got) - 1} rows, reference {len(want) - 1}")
    for r, (a, b) in enumerate(zip(want, got)):
        for name, x, y in zip(names, a, b):
            if x != y:
                problems.append(f"row {r} {name}: {y!r}, reference {x!r}")
except OSError as e:
    problems.append(str(e))
try:
    text = open(out + "/results.jsonl").read()
    if text and not text.endswith("\n"):
        problems.append("journal ends in a partial row")
    keys = [tuple(json.loads(l)[k] for k in ("world", "trial", "method")) for l in text.splitlines()]
    if len(set(keys)) != len(keys):
        problems.append(f"journal: {len(keys) - len(set(keys))} runs twice")
    if len(keys) != len(want) - 1:
        problems.append(f"journal: {len(keys)} rows, reference {len(want) - 1}")
except (OSError, ValueError, KeyError) as e:
    problems.append(f"journal: {e}")
if problems:
    print("; ".join(problems[:8]) + (f" (and {len(problems) - 8} more)" if len(problems) > 8 else ""))
    sys.exit(1)
print("exact")
PY
}

# resume_check OUT: resumes OUT with the same command and compares; prints the outcome.
resume_check() {
  local rc
  batch "$1"
  rc=$?
  if [[ $rc -ne 0 ]]; then
    echo "resume exited $rc: $(tail -n 2 "$1.err" | tr '\n' ' ')"
    return 1
  fi
  compare "$1"
}

# Build if needed.
if [[ ! -x $bin ]] || [[ -n $(find planner sim render tools CMakeLists.txt \( -name '*.cpp' -o \
      -name '*.hpp' -o -name CMakeLists.txt \) -newer "$bin" -print -quit) ]]; then
  say "building (tools/build.sh)"
  tools/build.sh || { say "build failed"; exit 1; }
fi

# (a) The reference.
say "(a) reference: $config, $threads threads, in $work"
t0=$EPOCHREALTIME
if ! batch "$work/reference"; then
  say "the reference batch failed:"; tail -n 5 "$work/reference.err"; exit 1
fi
t_ref=$(elapsed "$t0")
runs=$(($(wc -l <"$work/reference/results.csv") - 1))
say "(a) $runs runs in $t_ref s"
record "(a)" ok "reference: $runs runs in $t_ref s"

# (b) SIGKILL at seeded moments: moment i is drawn uniformly in the i-th of N equal slices of
# the reference's wall time (start to exit), so the kills cover the whole batch.
say "(b) $kills kills with SIGKILL (seed $seed), then 2 as soon as the journal is complete"
mapfile -t moments < <(awk -v n="$kills" -v t="$t_ref" -v s="$seed" \
  'BEGIN { srand(s); for (i = 0; i < n; i++) printf "%.3f\n", (i + rand()) * t / n }')
exact=0
for ((i = 0; i < kills; i++)); do
  out=$work/kill-$i
  start_batch "$out"
  pid=$!
  sleep "${moments[$i]}"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  rc=$?
  state="$(rows "$out")/$runs rows$([[ -f $out/results.csv ]] && echo ", results.csv written")"
  [[ $rc -eq 137 ]] || state+=" (the batch had ended, exit $rc)"
  if verdict=$(resume_check "$out"); then exact=$((exact + 1)); fi
  say "(b) kill $((i + 1))/$kills at ${moments[$i]} s: $state; resume: $verdict"
done
record "(b)" "$([[ $exact -eq $kills ]] && echo ok || echo FAIL)" "$exact of $kills resumes exact"
final_exact=0
for i in 1 2; do
  out=$work/kill-final-$i
  start_batch "$out"
  pid=$!
  wait_rows "$out" "$runs"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  rc=$?
  [[ $rc -eq 137 ]] || say "(b) the batch had ended before the kill (exit $rc)"
  state="$(rows "$out")/$runs rows$([[ -f $out/results.csv ]] && echo ", results.csv written" || echo ", results.csv not yet written")"
  if verdict=$(resume_check "$out"); then final_exact=$((final_exact + 1)); fi
  say "(b) kill on the final writes $i/2: $state; resume: $verdict"
done
record "(b)" "$([[ $final_exact -eq 2 ]] && echo ok || echo FAIL)" \
  "$final_exact of 2 kills during the final writes resume exact"

# (c) SIGTERM, SIGINT, SIGTERM twice: a clean stop, a message with the resume command that
# resumes exactly, exit 128 + the signal's number.
for how in TERM INT TERM-TERM; do
  out=$work/signal-$how
  sig=${how%%-*}
  want=$([[ $sig == TERM ]] && echo 143 || echo 130)
  start_batch "$out"
  pid=$!
  wait_rows "$out" $((runs / 4))
  kill -s "$sig" "$pid"
  if [[ $how == TERM-TERM ]]; then
    for ((k = 0; k < 2000; k++)); do grep -q "SIGTERM received" "$out.err" && break; sleep 0.005; done
    kill -s TERM "$pid"
  fi
  wait "$pid"
  rc=$?
  problems=""
  [[ $rc -eq $want ]] || problems+="exit $rc, expected $want; "
  expect=$([[ $how == TERM-TERM ]] && echo "stopped at once" || echo "stopped by SIG$sig")
  grep -q "$expect" "$out.err" || problems+="no \"$expect\" message; "
  resume=$(sed -n 's/^batch: resume with: //p' "$out.err")
  [[ -n $resume ]] || problems+="no resume command; "
  state="$(rows "$out")/$runs rows"
  if [[ -z $problems ]]; then
    eval "timeout -s KILL $limit $resume" 2>>"$out.err" || problems+="the printed resume command failed; "
    verdict=$(compare "$out") || problems+="$verdict"
  fi
  say "(c) SIG${how//-/ then SIG}: exit $rc, $state; ${problems:-resume exact}"
  record "(c)" "$([[ -z $problems ]] && echo ok || echo FAIL)" \
    "SIG${how//-/ then SIG}: exit $rc, stopped at $state, ${problems:-message and printed resume command, resume exact}"
done

# fault_check PART NAME OUT RC WANT_TEXT: the batch in OUT stopped with exit 1 and an error
# naming a file of OUT and WANT_TEXT, its journal holding whole rows only.
fault_check() {
  local problems="" err
  err=$(grep '^error: ' "$3.err" | head -n 1)
  [[ $4 -eq 1 ]] || problems+="exit $4, expected 1; "
  [[ $err == *"$3"* && $err == *"$5"* ]] || problems+="error \"$err\" does not name a file of the folder and \"$5\"; "
  if [[ -s $3/results.jsonl && $(tail -c 1 "$3/results.jsonl" | od -An -c | tr -d ' ') != '\n' ]]; then
    problems+="journal ends in a partial row; "
  fi
  say "($1) $2: exit $4, $(rows "$3")/$runs rows, ${err:-no error line}" >&2
  echo "$problems"
}

# (d) Full disk. A 32 kB tmpfs holds the small files and about half the journal.
if [[ $(id -u) -eq 0 ]] && mkdir -p "$work/tmpfs" && mount -t tmpfs -o size=32k tmpfs "$work/tmpfs" 2>/dev/null; then
  mounts+=("$work/tmpfs")
  out=$work/tmpfs/out
  batch "$out"
  problems=$(fault_check d "tmpfs of 32 kB" "$out" $? "No space left on device")
  mount -o remount,size=4m "$work/tmpfs"
  verdict=$(resume_check "$out") || problems+="$verdict"
  say "(d) space back: ${verdict}"
  record "(d)" "$([[ -z $problems ]] && echo ok || echo FAIL)" "tmpfs full: ${problems:-exit 1, file and reason named, resume exact}"
else
  say "(d) tmpfs: skipped (needs root and mount -t tmpfs)"
  record "(d)" skip "tmpfs full: skipped (needs root and mount -t tmpfs)"
fi
out=$work/ulimit
(ulimit -f 12 && batch "$out")  # 12 kB per file: a journal of about half the runs
problems=$(fault_check d "ulimit -f 12" "$out" $? "File too large")
verdict=$(resume_check "$out") || problems+="$verdict"
say "(d) without the limit: $verdict"
record "(d)" "$([[ -z $problems ]] && echo ok || echo FAIL)" "ulimit -f: ${problems:-exit 1, file and reason named, resume exact}"

# (e) Read-only output folder, after a batch stopped half-way (SIGTERM).
half_run() {
  start_batch "$1"
  local pid=$!
  wait_rows "$1" $((runs / 2))
  kill -s TERM "$pid"
  wait "$pid"
}
if [[ $(id -u) -eq 0 ]] && mkdir -p "$work/ro/out" && mount --bind "$work/ro/out" "$work/ro/out" 2>/dev/null; then
  mounts+=("$work/ro/out")
  out=$work/ro/out
  half_run "$out"
  if mount -o remount,bind,ro "$out"; then
    batch "$out"
    problems=$(fault_check e "read-only mount" "$out" $? "Read-only file system")
    mount -o remount,bind,rw "$out"
    verdict=$(resume_check "$out") || problems+="$verdict"
    say "(e) writable again: $verdict"
    record "(e)" "$([[ -z $problems ]] && echo ok || echo FAIL)" "read-only mount: ${problems:-exit 1, file and reason named, resume exact}"
  else
    record "(e)" skip "read-only mount: skipped (remount read-only failed)"
  fi
else
  say "(e) read-only mount: skipped (needs root and mount --bind)"
  record "(e)" skip "read-only mount: skipped (needs root and mount --bind)"
fi
# Without write permission: root ignores permissions, so as root the batch runs as nobody.
as_user=()
if [[ $(id -u) -eq 0 ]]; then as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups); fi
if "${as_user[@]}" "$bin" --version >/dev/null 2>&1; then
  out=$work/noperm
  mkdir -p "$out"
  [[ $(id -u) -eq 0 ]] && chown 65534:65534 "$out"
  user_batch() { timeout -s KILL $limit "${as_user[@]}" "$bin" batch "$config" -o "$out" --threads "$threads" 2>"$out.err"; }
  ( exec "${as_user[@]}" "$bin" batch "$config" -o "$out" --threads "$threads" 2>"$out.err" ) &
  pid=$!
  wait_rows "$out" $((runs / 2))
  chmod 555 "$out"  # the journal is open and keeps its rows; results.csv cannot be created
  wait "$pid"
  problems=$(fault_check e "folder made read-only (chmod 555) while running" "$out" $? "Permission denied")
  chmod 755 "$out"
  user_batch
  rc=$?
  if [[ $rc -eq 0 ]]; then verdict=$(compare "$out") || problems+="$verdict"; else problems+="resume exited $rc; "; fi
  say "(e) writable again: ${verdict:-}"
  record "(e)" "$([[ -z $problems ]] && echo ok || echo FAIL)" "no write permission: ${problems:-exit 1, file and reason named, resume exact}"
else
  say "(e) no write permission: skipped (root, and setpriv cannot run the batch as nobody)"
  record "(e)" skip "no write permission: skipped (root, and setpriv cannot run the batch as nobody)"
fi

# (f) Two batches on one folder: the second refuses, naming the folder and the holder's pid; a
# holder killed with SIGKILL leaves no stale lock.
out=$work/twice
( exec "$bin" batch "$config" -o "$out" --threads 1 2>"$out.first.err" ) &
pid=$!
for ((k = 0; k < 12000; k++)); do grep -q "^pid $pid " "$out/batch.lock" 2>/dev/null && break; sleep 0.005; done
t0=$EPOCHREALTIME
batch "$out"
rc=$?
t_refuse=$(elapsed "$t0")
problems=""
[[ $rc -eq 1 ]] || problems+="second batch exited $rc, expected 1; "
grep -q "error: $out is in use by another batch (pid $pid " "$out.err" || problems+="no message naming the folder and pid $pid; "
say "(f) second batch: exit $rc after $t_refuse s: $(grep '^error' "$out.err")"
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
verdict=$(resume_check "$out") || problems+="$verdict"
say "(f) after SIGKILL of the first: $verdict"
record "(f)" "$([[ -z $problems ]] && echo ok || echo FAIL)" \
  "second batch on one folder: ${problems:-refused (exit 1, folder and pid named) in $t_refuse s; after SIGKILL of the holder the resume is exact}"

echo
echo "soak summary: $config, $runs runs, $threads threads, seed $seed, $(elapsed "$t_start") s"
printf '%s\n' "${summary[@]}"
if [[ $failures -gt 0 ]]; then
  echo "soak: $failures part(s) failed; folders kept in $work"
  exit 1
fi
cleanup
trap - EXIT
if [[ $keep -eq 1 ]]; then echo "soak: folders kept in $work"; else rm -rf "$work"; fi
echo "soak: all parts passed"
