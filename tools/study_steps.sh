# Steps the study scripts share (tools/paper.sh, tools/relays.sh, tools/obstacles.sh), sourced
# from the repository root after tools/build.sh. The study NAME runs configs/NAME.yaml into
# out/NAME and reports into out/NAME-report; its page in docs/ takes the report as its last
# section, with the report's figures in docs/figures/NAME/.

# checked_study NAME SCRIPT [BATCH ARGS...]: records in out/NAME/machine.md that SCRIPT ran (or
# resumed) the batch and where (tools/machine_stamp.sh), runs the batch (resumable) and writes
# the report with --require-checks. When some run failed its check the report is still written,
# docs/ is left as it was and the script exits 3; a batch or report that fails otherwise ends
# the script with its status.
checked_study() {
  local name=$1 script=$2
  shift 2
  # The batch exits 3 when its table is complete but some run failed its check; the report
  # counts those runs, so carry on to it.
  local batch=0 report=0
  tools/machine_stamp.sh "out/$name" "$script" "$@"
  build/relayfleet batch "configs/$name.yaml" -o "out/$name" "$@" || batch=$?
  if ((batch != 0 && batch != 3)); then
    echo "$name: the batch failed (exit $batch); rerun to resume" >&2
    exit "$batch"
  fi
  build/relayfleet report "out/$name" -o "out/$name-report" --require-checks || report=$?
  if ((report == 3)); then
    echo "$name: FAILED: not every run passed its check (see the section Checks of" \
         "out/$name-report/report.md); docs/ not updated" >&2
    exit 3
  elif ((report != 0)); then
    echo "$name: the report failed (exit $report)" >&2
    exit "$report"
  fi
}

# record_block RECORD PATTERN: the table of a benchmark's record (docs/figures/bench/*.md) that
# starts at the line matching PATTERN, to the end of its fenced block, as a fenced text block.
record_block() {
  echo '```text'
  sed -n "/$2/,/^\`\`\`/p" "$1" | sed '$d'
  echo '```'
}

# report_section NAME: out/NAME-report/report.md as the section "The report" of a page in docs/,
# its figure links pointing into figures/NAME/.
report_section() {
  sed "s|](figures/|](figures/$1/|; s|^# Report: $1|## The report|" "out/$1-report/report.md"
}

# publish NAME PAGE: puts PAGE.tmp (the page written whole) in place of PAGE and replaces
# docs/figures/NAME/ with the report's figures.
publish() {
  local name=$1 page=$2
  mv "$page.tmp" "$page"
  rm -rf "docs/figures/$name"
  mkdir -p "docs/figures/$name"
  cp "out/$name-report/figures/"*.png "out/$name-report/figures/"*.svg "docs/figures/$name/"
}
