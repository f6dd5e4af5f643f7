#!/usr/bin/env bash
# `tiltsim batch JOBS`: each job writes exactly what `tiltsim run` with its arguments writes, on one
# worker or several; a failing job neither stops the others nor hides its exit code; a malformed
# jobs file is reported at its line, exit 2, and runs nothing.
#   tests/cli/batch_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
NG="$ROOT/tests/data/paper_pitch18_no_ground.yaml"

# Six jobs: a gain sweep, RK4, a trim-feedforward run, a path with a space (quoted), a summary.
mkdir -p "$WORK/out dir"
cat >"$WORK/jobs.txt" <<JOBS
# a comment, then a blank line

$S/paper_pitch18.yaml -o $WORK/a.csv --set gains.kp_x=4.5
$S/paper_pitch18.yaml -o $WORK/b.csv --set gains.kp_x=6 --integrator rk4
  $S/roll_hover.yaml -o $WORK/c.csv --summary $WORK/c.json
$S/paper_pitch18_trim.yaml -o $WORK/d.csv --set sim.duration=3
$S/hover.yaml -o "$WORK/out dir/e.csv" --dt 0.002
$S/open_loop_climb.yaml -o $WORK/f.csv
JOBS
names=(a b c d e f)
runs=(
  "$S/paper_pitch18.yaml --set gains.kp_x=4.5"
  "$S/paper_pitch18.yaml --set gains.kp_x=6 --integrator rk4"
  "$S/roll_hover.yaml"
  "$S/paper_pitch18_trim.yaml --set sim.duration=3"
  "$S/hover.yaml --dt 0.002"
  "$S/open_loop_climb.yaml"
)
for i in "${!names[@]}"; do
  # shellcheck disable=SC2086
  "$T" run ${runs[$i]} -o "$WORK/ref_${names[$i]}.csv" -q || bad "reference run ${names[$i]}"
done
out_of() { [[ $1 == e ]] && echo "$WORK/out dir/e.csv" || echo "$WORK/$1.csv"; }
same_as_run() {  # every job's CSV equals its reference run's, byte for byte
  local n
  for n in "${names[@]}"; do cmp -s "$(out_of "$n")" "$WORK/ref_$n.csv" || return 1; done
}

for j in 1 2 3; do
  rm -f "$WORK"/[a-f].csv "$WORK/out dir/e.csv" "$WORK/c.json"
  expect_exit "-j $j: all jobs ok" 0 "$T" batch "$WORK/jobs.txt" -j "$j"
  check "-j $j: every CSV is the one tiltsim run writes" same_as_run
  check "-j $j: the summary file of job c" test -s "$WORK/c.json"
  check "-j $j: one summary line per job, and the batch line" \
    [ "$(grep -c '^tiltsim: .* -> ' "$WORK/err")" = 6 ]
  expect_stderr "-j $j: batch line" "tiltsim: batch: 6 runs from $WORK/jobs.txt on $j worker"
done
rm -f "$WORK"/[a-f].csv
expect_exit "-q: all ok" 0 "$T" batch "$WORK/jobs.txt" -q
check "-q: stderr empty" [ ! -s "$WORK/err" ]
check "-q: the CSVs are still written" same_as_run

# With --keep-going, a failing job (exit 1) and a job with a bad override value (exit 2): the
# other jobs complete, each failure is reported with its line, and the batch exits with the larger.
cat >"$WORK/mixed.txt" <<JOBS
$S/roll_hover.yaml -o $WORK/m1.csv
$NG -o $WORK/m2.csv --set gains.kp_theta=200000
$S/roll_hover.yaml -o $WORK/m3.csv --set gains.kp_phi=-1
$S/hover.yaml -o $WORK/m4.csv
JOBS
expect_exit "mixed: exit 2 (the largest)" 2 "$T" batch "$WORK/mixed.txt" -j 2 --keep-going
check "mixed: the good jobs' CSVs" test -s "$WORK/m1.csv" -a -s "$WORK/m4.csv"
check "mixed: the failed run keeps its rows" test -s "$WORK/m2.csv"
check "mixed: no CSV for the bad-input job" test ! -e "$WORK/m3.csv"
expect_stderr "mixed: the failed job's line" "tiltsim: batch: $WORK/mixed.txt:2: exit 1"
expect_stderr "mixed: the bad job's line" "tiltsim: batch: $WORK/mixed.txt:3: exit 2"
expect_stderr "mixed: the run's own error" "run failed at t = "
expect_stderr "mixed: counts" "2 ok, 1 failed (exit 1), 1 bad input (exit 2)"
printf '%s\n' "$S/roll_hover.yaml -o $WORK/n1.csv" "$NG -o $WORK/n2.csv --set gains.kp_theta=200000" >"$WORK/fail.txt"
expect_exit "a failed run only: exit 1" 1 "$T" batch "$WORK/fail.txt"

# --status FILE: a line "LINE EXIT OUTPUT" per finished job (ok, diverged, bad input); --logs: each
# job's stderr beside its CSV (.csv -> .log), the failures still named on the batch's stderr.
rm -f "$WORK"/m[1-4].csv
expect_exit "--status --logs: mixed, exit 2" 2 "$T" batch "$WORK/mixed.txt" -j 2 --keep-going --status "$WORK/mixed.status" --logs
check "--status: one line per job: line, exit code, output" \
  [ "$(sort -n "$WORK/mixed.status")" = "1 0 $WORK/m1.csv"$'\n'"2 1 $WORK/m2.csv"$'\n'"3 2 $WORK/m3.csv"$'\n'"4 0 $WORK/m4.csv" ]
check "--status: the CSVs are written as without it" test -s "$WORK/m1.csv" -a -s "$WORK/m2.csv" -a -s "$WORK/m4.csv"
expect_in "--logs: the ok job's summary line in its log" "$WORK/m1.log" "tiltsim: roll_hover -> $WORK/m1.csv"
expect_in "--logs: the diverged job's error in its log" "$WORK/m2.log" "run failed at t = "
expect_in "--logs: the bad job's error in its log" "$WORK/m3.log" "--set gains.kp_phi=-1: gains.kp_phi: must be >= 0"
expect_stderr "--logs: the failed job named with its log" "tiltsim: batch: $WORK/mixed.txt:2: exit 1 (stderr in $WORK/m2.log)"
check_not "--logs: the jobs' messages are not on the batch's stderr" grep -q "run failed at t = " "$WORK/err"
expect_stderr "--logs: the batch line still on stderr" "2 ok, 1 failed (exit 1), 1 bad input (exit 2)"
expect_exit "--status on a second batch: exit 1" 1 "$T" batch "$WORK/fail.txt" --status "$WORK/mixed.status"
check "--status: the file is emptied first" \
  [ "$(sort -n "$WORK/mixed.status")" = "1 0 $WORK/n1.csv"$'\n'"2 1 $WORK/n2.csv" ]
rm -f "$WORK"/n[12].csv
expect_exit "--status in a missing directory: exit 2" 2 "$T" batch "$WORK/fail.txt" --status "$WORK/nodir/s.txt"
expect_stderr "--status in a missing directory: message" "--status: $WORK/nodir/s.txt: No such file or directory"
expect_no_file "--status in a missing directory: nothing run" "$WORK/n1.csv"

# Malformed jobs files: located, exit 2, nothing run.
bad_file() {  # NAME LINE-TEXT EXPECTED-MESSAGE
  printf '%s\n' "$S/hover.yaml -o $WORK/x1.csv" "$2" >"$WORK/bad.txt"
  rm -f "$WORK/x1.csv"
  expect_exit "$1: exit 2" 2 "$T" batch "$WORK/bad.txt"
  expect_stderr "$1: located at line 2" "$WORK/bad.txt:2:1: $3"
  check "$1: nothing run" test ! -e "$WORK/x1.csv"
}
bad_file "unknown option" "$S/hover.yaml --frobnicate" "The following argument was not expected: --frobnicate"
bad_file "no scenario" "-o $WORK/x2.csv" "scenario is required"
bad_file "malformed --set" "$S/hover.yaml -o $WORK/x2.csv --set gains.kp_phi" "--set"
bad_file "stdout" "$S/hover.yaml -o -" "--output: a batch job cannot write its CSV to stdout"
bad_file "same output twice" "$S/roll_hover.yaml -o $WORK/x1.csv" "--output: $WORK/x1.csv is also written by line 1"
expect_exit "missing jobs file: exit 2" 2 "$T" batch "$WORK/nope.txt"
expect_stderr "missing jobs file: message" "$WORK/nope.txt: cannot read the jobs file"
expect_exit "-j 0: usage error" 2 "$T" batch "$WORK/jobs.txt" -j 0
printf '# nothing\n\n' >"$WORK/empty.txt"
expect_exit "no jobs: exit 0" 0 "$T" batch "$WORK/empty.txt"
expect_stderr "no jobs: says so" "tiltsim: batch: 0 runs from"

finish
