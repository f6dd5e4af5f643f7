#!/usr/bin/env bash
# scripts/sweep_gains.sh on a small grid: row count, columns, values, failing runs recorded with
# their exit code, resume (a rerun runs nothing; a removed run is redone; an interrupted sweep
# keeps what finished), jobs.txt replayable, on one `tiltsim batch` worker and on two; --chunks
# (batch jobs files run elsewhere, collected, resumed).
#   tests/cli/sweep_test.sh TILTSIM
set -uo pipefail
export TILTSIM="$1"
source "$(dirname "$0")/../support/lib.sh"
SWEEP="$ROOT/scripts/sweep_gains.sh"
# Without ground contact, so that kp_theta = 200000 ends in a non-finite state (exit 1).
SCENARIO="$ROOT/tests/data/paper_pitch18_no_ground.yaml"
# 3 x 2 x 1 = 6 runs, 1.5 s of flight each. kp_theta = -1 is rejected by the loader (exit 2);
# kp_theta = 200000 diverges (vx becomes NaN at t = 1.221 s, exit 1); 2000 is the shipped value.
grid=(gains.kp_theta=-1,2000,200000 gains.kd_theta=100:120:20 sim.duration=1.5)
col() { awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next } { print $k }' "$1"; }

run_sweep() {  # DIR WORKERS
  "$SWEEP" "$SCENARIO" -o "$1" -j "$2" "${grid[@]}" >"$WORK/sweep.out" 2>&1
}

for workers in 1 2; do
  runner="-j $workers"
  D="$WORK/sweep-j$workers"
  check "$runner: sweep completes despite failing runs" run_sweep "$D" "$workers"
  S="$D/summary.csv"
  check "$runner: summary.csv has a header and 6 rows" [ "$(wc -l <"$S")" = 7 ]
  check "$runner: header starts with the swept keys (full names), then exit_code" \
    [ "$(head -n 1 "$S" | cut -d, -f1-4)" = "gains.kp_theta,gains.kd_theta,sim.duration,exit_code" ]
  check "$runner: header continues with the run summary fields" \
    grep -q '^gains.kp_theta,gains.kd_theta,sim.duration,exit_code,scenario,control,integrator,.*,rms_position_error_m,.*,settling_time_s,.*,time_at_rotor_limit_s,diverged_limit,impact_speed_m_s,wall_time_s$' "$S"
  check "$runner: every row has as many fields as the header" \
    awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$S"
  check "$runner: rows in grid order (first key slowest)" \
    [ "$(cut -d, -f1-2 "$S" | tail -n +2 | tr '\n' ' ')" = "-1,100 -1,120 2000,100 2000,120 200000,100 200000,120 " ]
  check "$runner: exit codes recorded (2 rejected, 0 ok, 1 diverged)" \
    [ "$(col "$S" exit_code | tr '\n' ' ')" = "2 2 0 0 1 1 " ]
  check "$runner: diverged runs say so, with a time inside the run" \
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "diverged") d = i; if ($i == "diverged_t_s") t = i }; next }
             NR <= 5 { if ($d == "true" || $t != "") bad = 1; next }
             { if ($d != "true" || !($t > 0 && $t < 1.5)) bad = 1 } END { exit bad }' "$S"
  check "$runner: ok runs ran the swept duration" [ "$(col "$S" t_end_s | sed -n 3p)" = 1.5 ]
  check "$runner: rejected runs have no metrics" [ -z "$(col "$S" rms_position_error_m | sed -n 1p)" ]
  check "$runner: one CSV and one summary per run that started" \
    [ "$(ls "$D"/runs/ | grep -c '[0-9]\.csv$')" = 4 -a "$(ls "$D"/runs/ | grep -c 'summary\.csv$')" = 4 ]
  check "$runner: one exit file per run" [ "$(ls "$D"/runs/*.exit | wc -l)" = 6 ]
  check "$runner: the rejected run's log names the argument" \
    grep -q -- '--set gains.kp_theta=-1: gains.kp_theta: must be >= 0' "$D/runs/gains.kp_theta=-1__gains.kd_theta=100__sim.duration=1.5.log"
  check "$runner: jobs.txt has one tiltsim run line per run" \
    [ "$(grep -c "^'$TILTSIM' run '$SCENARIO' --set " "$D/jobs.txt")" = 6 ]
  check "$runner: pending.txt is empty after the sweep" [ ! -s "$D/pending.txt" ]
  check "$runner: the runs went through tiltsim batch" grep -q "running 6 with tiltsim batch on $workers workers" "$WORK/sweep.out"
  check "$runner: batch.txt holds the 6 runs" [ "$(grep -c "^'$SCENARIO' --set 'gains.kp_theta=" "$D/batch.txt")" = 6 ]
  check "$runner: the batch status was collected into the exit files" [ ! -e "$D/batch.status" ]
done

D="$WORK/sweep-j2"
S="$D/summary.csv"
S_DIR="$D"
cp "$S" "$WORK/summary.first"
ok_csv="$D/runs/gains.kp_theta=2000__gains.kd_theta=100__sim.duration=1.5.csv"
stamp="$(stat -c %Y.%N "$ok_csv")"
check "resume: rerun succeeds" run_sweep "$D" 2
check "resume: nothing left to do" grep -q '6 runs (0 to do, 6 complete)' "$WORK/sweep.out"
check "resume: complete runs untouched" [ "$(stat -c %Y.%N "$ok_csv")" = "$stamp" ]
check "resume: the summary's metrics are unchanged" \
  cmp <(cut -d, -f1-29 "$WORK/summary.first") <(cut -d, -f1-29 "$S")
rm "$D/runs/gains.kp_theta=2000__gains.kd_theta=120__sim.duration=1.5.exit"
check "resume: a run without its exit file is redone" run_sweep "$D" 2
check "resume: exactly that one" grep -q '6 runs (1 to do, 5 complete)' "$WORK/sweep.out"
check "resume: summary again complete" [ "$(col "$S" exit_code | tr '\n' ' ')" = "2 2 0 0 1 1 " ]

# An interrupted sweep: one worker, stopped (the sweep and its batch) as soon as the first run is
# recorded, while the second (3000 s of flight, a second or more of work) still runs. The next start takes the finished run
# from batch.status and redoes only the others.
I="$WORK/interrupted"
igrid=(gains.kp_z=4,5 sim.duration=0.5,3000 output.every=10000)
setsid "$SWEEP" "$ROOT/scenarios/hover.yaml" -o "$I" -j 1 "${igrid[@]}" >"$WORK/interrupted.out" 2>&1 &
sweep_pid=$!
for ((i = 0; i < 3000; ++i)); do
  [[ -s "$I/batch.status" ]] && break
  sleep 0.02
done
kill -TERM -- -"$sweep_pid" 2>/dev/null
wait "$sweep_pid"
first="$I/runs/gains.kp_z=4__sim.duration=0.5__output.every=10000"
check "interrupted: batch.status records the first run, and only it" \
  [ "$(cat "$I/batch.status" 2>/dev/null)" = "1 0 $first.csv" ]
check "interrupted: the first run's CSV is there" test -s "$first.csv"
expect_no_file "interrupted: its exit file is not yet written" "$first.exit"
stamp="$(stat -c %Y.%N "$first.csv")"
check "interrupted: the rerun completes" \
  bash -c "'$SWEEP' '$ROOT/scenarios/hover.yaml' -o '$I' -j 2 ${igrid[*]} >'$WORK/resumed.out' 2>&1"
check "interrupted: the finished run is not redone" grep -q '4 runs (3 to do, 1 complete)' "$WORK/resumed.out"
check "interrupted: its CSV untouched" [ "$(stat -c %Y.%N "$first.csv")" = "$stamp" ]
check "interrupted: every run complete" [ "$(col "$I/summary.csv" exit_code | tr '\n' ' ')" = "0 0 0 0 " ]

# jobs.txt runs on its own (as on another machine or in a Slurm array task), then --no-run collects.
E="$WORK/external"
check "--no-run writes the job list only" bash -c "'$SWEEP' '$SCENARIO' -o '$E' --no-run ${grid[*]} >/dev/null"
check "--no-run ran nothing" [ -z "$(ls "$E/runs")" ]
check "--no-run: all 6 pending" [ "$(wc -l <"$E/pending.txt")" = 6 ]
for n in 1 2 3 4 5 6; do sed -n "${n}p" "$E/jobs.txt" | bash; done   # as a Slurm array would
check "--no-run collects the runs done elsewhere" bash -c "'$SWEEP' '$SCENARIO' -o '$E' --no-run ${grid[*]} >/dev/null"
check "the collected summary matches the local sweep's" cmp <(cut -d, -f1-29 "$E/summary.csv") <(cut -d, -f1-29 "$S")

# --chunks: the runs as `tiltsim batch` jobs files, run one by one from another directory (as
# Slurm array tasks or ssh hosts would), then collected by --no-run.
C="$WORK/chunked"
chunk_sweep() {  # DIR CHUNKS [OPTIONS...]
  local dir="$1" n="$2"; shift 2
  "$SWEEP" "$SCENARIO" -o "$dir" --chunks "$n" "$@" "${grid[@]}" >"$WORK/chunks.out" 2>&1
}
check "--chunks 4 writes the chunks" chunk_sweep "$C" 4
check "--chunks ran nothing" [ -z "$(ls "$C/runs")" ]
check "--chunks says how many" grep -q "4 chunks of the 6 to do: $C/chunks.txt" "$WORK/chunks.out"
check "--chunks: four batch jobs files" [ "$(ls "$C/chunks")" = "$(printf '1.txt\n2.txt\n3.txt\n4.txt')" ]
check "--chunks: sizes 2 2 1 1 (differ by at most one)" \
  [ "$(for k in 1 2 3 4; do wc -l <"$C/chunks/$k.txt"; done | tr '\n' ' ')" = "2 2 1 1 " ]
check "--chunks: together, the batch list in grid order" cmp <(cat "$C"/chunks/{1,2,3,4}.txt) "$C/batch.txt"
check "--chunks: chunks.txt has one tiltsim batch line per chunk, one worker each" \
  [ "$(grep -c "^'$TILTSIM' batch '$C/chunks/[1-4].txt' -j 1 -q --status '$C/chunks/[1-4].status' --logs --keep-going$" "$C/chunks.txt")" = 4 ]
run_chunk() { (cd "$WORK" && sed -n "${1}p" "$C/chunks.txt" | bash) 2>>"$WORK/chunks.err"; }
codes=""
for k in 1 2; do run_chunk "$k"; codes+="$? "; done
check "chunks 1 and 2 exit 2 (two rejected runs) and 0" [ "$codes" = "2 0 " ]
check "a chunk records its runs in its status file" [ "$(wc -l <"$C/chunks/1.status")" = 2 ]
check "--chunks again collects the finished chunks and chunks what is left" chunk_sweep "$C" 4
check "--chunks resumed: 2 to do" grep -q "6 runs (2 to do, 4 complete)" "$WORK/chunks.out"
check "--chunks resumed: in 2 chunks" [ "$(wc -l <"$C/chunks.txt")" = 2 ]
check "--chunks resumed: the collected status files are gone" [ -z "$(ls "$C"/chunks/*.status 2>/dev/null)" ]
codes=""
for k in 1 2; do run_chunk "$k"; codes+="$? "; done
check "the two chunks left exit 1 (a diverged run each)" [ "$codes" = "1 1 " ]
check "--no-run collects the chunks" bash -c "'$SWEEP' '$SCENARIO' -o '$C' --no-run ${grid[*]} >'$WORK/chunks.out'"
check "--no-run after the chunks: all complete" grep -q ' 0 not complete' "$WORK/chunks.out"
check "the chunked summary matches the local sweep's" cmp <(cut -d, -f1-29 "$C/summary.csv") <(cut -d, -f1-29 "$S")
same_csvs=0
for f in "$S_DIR"/runs/*[0-9].csv; do cmp "$f" "$C/runs/${f##*/}" && same_csvs=$((same_csvs + 1)); done
check "every chunked CSV (4) is byte-identical to the local sweep's" [ "$same_csvs" = 4 ]
check "--chunks with nothing to do writes no chunk" chunk_sweep "$C" 4
check "... and an empty chunks.txt" [ ! -s "$C/chunks.txt" -a -z "$(ls "$C/chunks")" ]
check "--chunks 10 of 6 runs: 6 chunks of one run" chunk_sweep "$WORK/chunk10" 10
check "... six files of one line" [ "$(cat "$WORK"/chunk10/chunks/*.txt | wc -l)" = 6 -a "$(ls "$WORK/chunk10/chunks" | wc -l)" = 6 ]
check "--chunks -j 2: two workers per chunk" chunk_sweep "$WORK/chunkj2" 2 -j 2
check "... in chunks.txt" [ "$(grep -c -- ' -j 2 -q --status ' "$WORK/chunkj2/chunks.txt")" = 2 ]
expect_exit "--chunks 0: usage error" 2 "$SWEEP" "$SCENARIO" -o "$WORK/x" --chunks 0 gains.kp_x=3
expect_exit "--chunks without a number: usage error" 2 "$SWEEP" "$SCENARIO" -o "$WORK/x" --chunks

# Arguments
expect_exit "no KEY=VALUES: usage error" 2 "$SWEEP" "$SCENARIO" -o "$WORK/x"
expect_exit "bad range: usage error" 2 "$SWEEP" "$SCENARIO" -o "$WORK/x" gains.kp_x=3:1:1
expect_exit "bad -j: usage error" 2 "$SWEEP" "$SCENARIO" -o "$WORK/x" -j 0 gains.kp_x=3
expect_exit "missing scenario: usage error" 2 "$SWEEP" "$WORK/nosuch.yaml" -o "$WORK/x" gains.kp_x=3
check "a range expands inclusively without float noise" bash -c \
  "'$SWEEP' '$SCENARIO' -o '$WORK/r' --no-run gains.kp_x=0.1:0.3:0.1 'initial.position=[0,0,0],[0.1,0.05,0]' >/dev/null && \
   [ \"\$(cut -d, -f1 '$WORK/r/summary.csv' | tail -n +2 | tr '\n' ' ')\" = '0.1 0.1 0.2 0.2 0.3 0.3 ' ] && \
   grep -q '^0.1,\"\[0,0,0\]\",' '$WORK/r/summary.csv'"

finish
