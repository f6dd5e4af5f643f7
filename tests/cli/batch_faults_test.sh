#!/usr/bin/env bash
# Reliability of `tiltsim batch` and of the sweep's resume (docs/reliability.md, "Batch and
# sweep"): every line checked before anything runs (exit 2, nothing written), duplicates by
# identity, -h and a BOM in the jobs file, workers that die with the parent (SIGTERM, SIGKILL to
# the parent alone), a killed worker's line named, input_hash in every summary, and a sweep that
# redoes runs that failed outside the simulation and runs whose inputs changed.
#   tests/cli/batch_faults_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
cd "$WORK" || fatal "cd $WORK"
nothing_here() {  # FILES...: WORK holds those and the captured out and err, nothing else
  local f
  for f in *; do
    [[ " $* out err " == *" $f "* ]] || { echo "unexpected: $f"; return 1; }
  done
}

# 1. Lines that were found only when they ran: each located, exit 2, nothing run, no output.
printf '%s -o ok.csv\n%s -o a.csv --set a..b=1\n%s -o b.csv --summary b.txt\n%s -o c.csv --dt -1\n' \
  "$S/hover.yaml" "$S/hover.yaml" "$S/hover.yaml" "$S/hover.yaml" >late.txt
expect_exit "late errors: exit 2" 2 "$T" batch late.txt -j 2
expect_stderr "late errors: --set a..b=1 located" "late.txt:2:1: --set a..b=1: bad key path 'a..b'"
expect_stderr "late errors: --summary extension located" "late.txt:3:1: --summary b.txt: unknown format"
expect_stderr "late errors: --dt located" "late.txt:4:1: --dt -1: sim.dt: must be > 0"
expect_stderr "late errors: nothing run" "tiltsim: batch: late.txt: nothing run (3 problems)"
check "late errors: no file written, the good line's neither" nothing_here late.txt

# 2. -h in a job line: a located message, not CLI11's internal one.
printf '%s -o h.csv -h\n' "$S/hover.yaml" >help.txt
expect_exit "-h in a line: exit 2" 2 "$T" batch help.txt
expect_stderr "-h in a line: located, says why" "help.txt:1:1: -h/--help: a job line holds the arguments of one \`tiltsim run\`"
check_not "-h in a line: not CLI11's internal message" grep -q "caught in your main" "$WORK/err"
check "-h in a line: nothing written" nothing_here late.txt help.txt

# 3. A UTF-8 byte-order mark at the start of the jobs file is skipped (and CRLF line ends).
printf '\xef\xbb\xbf%s -o bom.csv\r\n' "$S/hover.yaml" >bom.txt
expect_exit "BOM: the job runs" 0 "$T" batch bom.txt -q
check "BOM: its CSV is the one tiltsim run writes" bash -c "'$T' run '$S/hover.yaml' -o ref.csv -q && cmp bom.csv ref.csv"
rm -f bom.csv ref.csv

# 4. Duplicate outputs by identity, both lines named; the null device may be shared.
printf '%s -o d.csv\n%s -o ./d.csv\n' "$S/hover.yaml" "$S/roll_hover.yaml" >dup.txt
expect_exit "a.csv and ./a.csv: exit 2" 2 "$T" batch dup.txt
expect_stderr "a.csv and ./a.csv: both lines named" "dup.txt:2:1: --output: ./d.csv is also written by line 1 (--output d.csv)"
printf '%s\n%s --set sim.duration=1\n' "$S/hover.yaml" "$S/hover.yaml" >default.txt
expect_exit "two jobs with the same default output: exit 2" 2 "$T" batch default.txt
expect_stderr "same default output: both lines named" "default.txt:2:1: --output: hover.csv is also written by line 1 (--output hover.csv)"
printf '%s -o s1.csv --summary s2.csv\n%s -o s2.csv\n' "$S/hover.yaml" "$S/roll_hover.yaml" >cross.txt
expect_exit "one job's summary is another's CSV: exit 2" 2 "$T" batch cross.txt
expect_stderr "summary vs CSV: both lines named" "cross.txt:2:1: --output: s2.csv is also written by line 1 (--summary s2.csv)"
echo old >d.csv
ln -s d.csv link.csv
printf '%s -o d.csv\n%s -o link.csv\n' "$S/hover.yaml" "$S/roll_hover.yaml" >link.txt
expect_exit "a symlink and its target: exit 2" 2 "$T" batch link.txt
expect_stderr "symlink: both lines named" "link.txt:2:1: --output: link.csv is also written by line 1"
printf '%s -o %s\n' "$S/hover.yaml" "$WORK/self.txt" >self.txt
expect_exit "-o the jobs file itself: exit 2" 2 "$T" batch self.txt
expect_stderr "-o the jobs file: named" "is also read by the batch (jobs file self.txt)"
check "duplicates: nothing written" nothing_here late.txt help.txt bom.txt dup.txt default.txt cross.txt link.txt link.csv d.csv self.txt
check "duplicates: the existing target untouched" [ "$(cat d.csv)" = old -a -L link.csv ]
mkdir t4 && cp -r "$ROOT/scenarios" "$ROOT/configs" t4/ && cp t4/configs/vehicle.yaml vehicle.before
printf '%s -o d2.csv\nt4/scenarios/hover.yaml -o t4/configs/vehicle.yaml\n' "$S/hover.yaml" >input.txt
expect_exit "-o a job's own vehicle file: exit 2" 2 "$T" batch input.txt
expect_stderr "-o its vehicle file: located and named" "input.txt:2:1: -o t4/configs/vehicle.yaml would overwrite the input file"
check "-o its vehicle file: the vehicle untouched, nothing run" bash -c "cmp -s t4/configs/vehicle.yaml vehicle.before && [ ! -e d2.csv ]"
rm -rf t4 vehicle.before
printf '%s -o /dev/null\n%s -o /dev/null\n' "$S/hover.yaml" "$S/roll_hover.yaml" >null.txt
expect_exit "-o /dev/null twice: allowed, exit 0" 0 "$T" batch null.txt -q
check "/dev/null is still a character device" test -c /dev/null

# 5. --keep-going: the bad line exits 2 without running, the others run.
printf '%s -o k1.csv\n%s -o k2.csv --dt -1\n' "$S/hover.yaml" "$S/hover.yaml" >keep.txt
expect_exit "--keep-going: exit 2" 2 "$T" batch keep.txt --keep-going -q --status keep.status
check "--keep-going: the good line ran" test -s k1.csv
expect_no_file "--keep-going: the bad line wrote nothing" k2.csv
check "--keep-going: status has both" [ "$(sort -n keep.status)" = "1 0 k1.csv"$'\n'"2 2 k2.csv" ]

# 6. input_hash: in every summary format, the same for the same inputs wherever they lie, another
# after an override or an edit of the scenario; --dry-run prints it.
"$T" run "$S/hover.yaml" -o h1.csv --summary h1.csv.summary.csv -q
"$T" run "$S/hover.yaml" -o h2.csv --summary h2.yaml -q
hash1="$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "input_hash") k = i } NR == 2 { print $k }' h1.csv.summary.csv)"
check "input_hash: 16 hex digits in the CSV summary" bash -c "[[ '$hash1' =~ ^[0-9a-f]{16}$ ]]"
expect_in "input_hash: the same in the YAML summary" h2.yaml "input_hash: \"$hash1\""
printf '%s -o p1.csv\n%s -o p2.csv --set gains.kp_x=5\n' "$S/hover.yaml" "$S/hover.yaml" >plan.txt
expect_exit "--dry-run: exit 0" 0 "$T" batch plan.txt --dry-run
check "--dry-run: line 1's hash is the run's" grep -qx "1 $hash1 p1.csv" "$WORK/out"
check "--dry-run: an override changes it" bash -c "grep -q '^2 [0-9a-f]\{16\} p2.csv$' '$WORK/out' && ! grep -q '^2 $hash1 ' '$WORK/out'"
expect_no_file "--dry-run: nothing run" p1.csv
rm -f h1.csv h2.csv h1.csv.summary.csv h2.yaml

# 7. Workers die with the parent: SIGTERM and SIGKILL to the batch parent alone (not its group).
printf '%s -o w%d.csv --set sim.duration=3000 --set output.every=100000\n' \
  "$S/hover.yaml" 1 "$S/hover.yaml" 2 "$S/hover.yaml" 3 >long.txt
live_children() {  # PIDS...: those still running (a zombie waiting for its reaper is dead)
  local p state
  for p in "$@"; do
    state="$(awk '{ print $3 }' "/proc/$p/stat" 2>/dev/null)" || continue
    [[ -n "$state" && "$state" != Z ]] && echo "$p"
  done
}
wait_for() {  # COMMAND...: polls up to 10 s
  local i
  for ((i = 0; i < 200; ++i)); do "$@" && return 0; sleep 0.05; done
  return 1
}
for sig in TERM KILL; do
  rm -f w[123].csv long.status
  "$T" batch long.txt -j 2 -q --status long.status 2>"batch_$sig.err" &
  parent=$!
  echo "$parent" >batch.pid
  children=()
  has_two() { children=($(pgrep -P "$(cat batch.pid)")); [[ ${#children[@]} -eq 2 ]]; }
  wait_for has_two || bad "SIG$sig: the batch has its two workers"
  kill -"$sig" "$parent"
  wait "$parent" 2>/dev/null
  code=$?
  if [[ $sig == TERM ]]; then want=143; else want=137; fi
  check "SIG$sig to the parent: it ends by the signal ($want)" [ "$code" = "$want" ]
  none_left() { [[ -z "$(live_children "${children[@]}")" ]]; }
  check "SIG$sig to the parent: no worker left (${children[*]})" wait_for none_left
  check "SIG$sig: no CSV under a real name" test ! -e w1.csv -a ! -e w2.csv
  check "SIG$sig: no job recorded as finished" test ! -s long.status
  [[ $sig == TERM ]] && expect_in "SIGTERM: the batch says it was stopped" "batch_$sig.err" "long.txt: stopped by SIGTERM"
done
rm -f w[123].csv.tmp* .w[123].csv* 2>/dev/null

# 8. A worker SIGKILLed: its line named, exit 3, the other jobs still run.
printf '%s -o v1.csv --set sim.duration=3000 --set output.every=100000\n%s -o v2.csv\n%s -o v3.csv\n' \
  "$S/hover.yaml" "$S/hover.yaml" "$S/roll_hover.yaml" >victim.txt
"$T" batch victim.txt -j 2 --status victim.status 2>victim.err &
parent=$!
# Lines 2 and 3 take milliseconds; once both are recorded, the one worker left runs line 1.
two_done() { [[ "$(wc -l 2>/dev/null <victim.status)" == 2 && "$(live_children $(pgrep -P "$parent") | wc -l)" == 1 ]]; }
wait_for two_done || bad "lines 2 and 3 finished while line 1 runs"
victims=($(live_children $(pgrep -P "$parent")))
check "one worker left, running line 1" [ "${#victims[@]}" = 1 ]
kill -KILL "${victims[@]}"
wait "$parent"
code=$?
check "killed worker: the batch exits 3" [ "$code" = 3 ]
expect_in "killed worker: its line named with the signal" victim.err "victim.txt:1: killed by SIGKILL"
expect_in "killed worker: counted as not finished" victim.err "1 internal error or not finished (exit 3)"
check "killed worker: the other jobs finished" test -s v2.csv -a -s v3.csv
expect_no_file "killed worker: no CSV of the killed job" v1.csv

# 9. Sweep resume: runs that failed outside the simulation are redone, stale results are found.
mkdir tree && cp -r "$ROOT/scenarios" "$ROOT/configs" tree/ || fatal "copy the scenarios"
SWEEP="$ROOT/scripts/sweep_gains.sh"
G="$WORK/sweep"
grid=(gains.kp_z=4,5,6 sim.duration=0.3)
sweep() { TILTSIM="$T" "$SWEEP" tree/scenarios/hover.yaml -o "$G" -j 2 "${grid[@]}" >sweep.out 2>&1; }
run4="$G/runs/gains.kp_z=4__sim.duration=0.3" run5="$G/runs/gains.kp_z=5__sim.duration=0.3"
run6="$G/runs/gains.kp_z=6__sim.duration=0.3"
check "sweep: the first sweep completes" sweep
expect_in "sweep: every summary holds its input_hash" "$run4.summary.csv" "input_hash"
check "sweep: rerun, nothing to do" sweep
expect_in "sweep: rerun says 0 to do" sweep.out "3 runs (0 to do, 3 complete)"
stamp="$(stat -c %Y.%N "$run6.csv")"
: >"$run4.summary.csv"   # a full disk: the summary empty
printf '3\n' >"$run5.exit" # an internal error
check "sweep: resume after an empty summary and an exit 3" sweep
expect_in "sweep: both redone" sweep.out "3 runs (2 to do, 1 complete)"
expect_in "sweep: counted as failed outside the simulation" sweep.out "0 stale (input_hash differs: the scenario, its vehicle or gains changed since they ran) and 2 failed outside the simulation"
check "sweep: their summaries are whole again" bash -c "[ \"\$(wc -l <'$run4.summary.csv')\" = 2 ] && [ \"\$(cat '$run5.exit')\" = 0 ]"
check "sweep: the complete run untouched" [ "$(stat -c %Y.%N "$run6.csv")" = "$stamp" ]
printf '137\n' >"$run6.exit"  # killed by SIGKILL (as a jobs.txt line records it)
: >"$run4.csv"                # a full disk: the CSV empty
check "sweep: resume after a kill and an empty CSV" sweep
expect_in "sweep: both redone again" sweep.out "3 runs (2 to do, 1 complete)"
check "sweep: every run ok" [ "$(cut -d, -f3 "$G/summary.csv" | tail -n +2 | tr '\n' ' ')" = "0 0 0 " ]
old_hash="$(cat "$run6.summary.csv")"
sed -i 's/^kp_x: 6.0 /kp_x: 5.5 /' tree/configs/gains.yaml
grep -q '^kp_x: 5.5 ' tree/configs/gains.yaml || bad "sweep: the gains edit took"
check "sweep: resume after the gains file changed" sweep
expect_in "sweep: every run is stale and redone" sweep.out "3 runs (3 to do, 0 complete)"
expect_in "sweep: says why" sweep.out "3 stale (input_hash differs"
check "sweep: the new summary has another input_hash" bash -c "[ \"\$(cat '$run6.summary.csv')\" != '$old_hash' ]"
check "sweep: then nothing to do" sweep
expect_in "sweep: 0 to do after the rerun" sweep.out "3 runs (0 to do, 3 complete)"
sed -i 's/dt: 0.001,/dt: 0.002,/' tree/scenarios/hover.yaml
check "sweep: resume after the scenario changed" sweep
expect_in "sweep: the scenario edit makes them stale" sweep.out "3 runs (3 to do, 0 complete)"

# 10. A run that failed in the simulation (exit 1, its summary says diverged) is done; with its log
# or its summary row lost (a full disk), it is redone.
F="$WORK/diverging"
fgrid=(gains.kp_theta=2000,200000 sim.duration=1.3)
fsweep() { TILTSIM="$T" "$SWEEP" "$ROOT/tests/data/paper_pitch18_no_ground.yaml" -o "$F" -j 2 "${fgrid[@]}" >sweep.out 2>&1; }
div="$F/runs/gains.kp_theta=200000__sim.duration=1.3"
fsweep
check "diverging: the sweep records exit 1" [ "$(cat "$div.exit")" = 1 ]
expect_in "diverging: its summary says diverged" "$div.summary.csv" ",true,"
check "diverging: rerun" fsweep
expect_in "diverging: a diverged run counts as done" sweep.out "2 runs (0 to do, 2 complete)"
: >"$div.log"
check "diverging: rerun after its log was emptied" fsweep
expect_in "diverging: the run with the empty log is redone" sweep.out "2 runs (1 to do, 1 complete)"
expect_in "diverging: its log says why again" "$div.log" "run failed at t = "
head -n 1 "$div.summary.csv" >"$F/header" && mv "$F/header" "$div.summary.csv"
check "diverging: rerun after its summary lost its row" fsweep
expect_in "diverging: the run without a summary row is redone" sweep.out "2 runs (1 to do, 1 complete)"
check "diverging: the summary row is back" [ "$(wc -l <"$div.summary.csv")" = 2 ]
check "diverging: summary.csv: exit codes 0 and 1" [ "$(cut -d, -f3 "$F/summary.csv" | tail -n +2 | tr '\n' ' ')" = "0 1 " ]

finish
