#!/usr/bin/env bash
# The progress line: shown on a terminal for runs longer than about a second, never when stderr is
# not a terminal; -q silences the summary line (and the progress line).
#   tests/cli/progress_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
P="$ROOT/scenarios/paper_pitch18.yaml"
# The long run must take well over the 1 s delay and the short run well under it, on any build
# (a sanitizer build steps about 50 times slower than Release). So the test first times a
# 100000-step run of this binary and sizes the long run to about 3 s of wall time (at least
# 200000 steps); the short run is 0.05 s of flight (50 steps, process start and load dominate).
# Writing every 10000th row keeps the files small.
now() { date +%s.%N; }
t0=$(now)
"$T" run "$P" --set sim.duration=100 --set output.every=10000 -o "$WORK/calibrate.csv" -q
t1=$(now)
long_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { w = b - a; if (w < 0.001) w = 0.001;
  d = int(100 * 3.0 / w / 100 + 1) * 100; if (d < 200) d = 200; print d }')
long_steps=$((long_s * 1000))
echo "calibration: 100000 steps in $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }') s; long run: $long_steps steps"
long=(--set sim.duration=$long_s --set output.every=10000)
short=(--set sim.duration=0.05)

expect_exit "long run, stderr not a terminal" 0 "$T" run "$P" "${long[@]}" -o "$WORK/long.csv"
check "no progress line (no carriage return)" bash -c "! grep -q $'\r' '$WORK/err'"
check "exactly the summary line on stderr" [ "$(wc -l <"$WORK/err")" = 1 ]
check "summary line present" grep -q "^tiltsim: paper_pitch18 -> .*long.csv: $long_steps steps to t = $long_s s" "$WORK/err"
expect_exit "-q: long run" 0 "$T" run "$P" "${long[@]}" -o "$WORK/long.csv" -q
check "-q: stderr empty" [ ! -s "$WORK/err" ]
expect_exit "-q: a failing run still reports its error" 1 "$T" run "$ROOT/tests/data/paper_pitch18_no_ground.yaml" --set gains.kp_theta=200000 -o "$WORK/fail.csv" -q
check "-q: error line kept, summary line gone" bash -c "[ \"\$(wc -l <'$WORK/err')\" = 1 ] && grep -q 'run failed at t = ' '$WORK/err'"

# A terminal: script(1) runs the command on a pseudo-terminal and records what it printed.
if command -v script >/dev/null 2>&1; then
  script -qec "'$T' run '$P' ${long[*]} -o '$WORK/tty.csv'" /dev/null >"$WORK/tty.txt" 2>&1
  check "terminal: progress line shown" grep -qE $'\r'"tiltsim: paper_pitch18: t = [0-9.]+ of $long_s s \\([0-9]+ %\\), [0-9.]+ s elapsed" "$WORK/tty.txt"
  check "terminal: line erased before the summary line" grep -qF $'\r\e[Ktiltsim: paper_pitch18 -> ' "$WORK/tty.txt"
  script -qec "'$T' run '$P' ${short[*]} -o '$WORK/short.csv'" /dev/null >"$WORK/short.txt" 2>&1
  # The terminal turns each "\n" into "\r\n": any other "\r" would be a progress line.
  check "terminal, short run: no progress line" [ "$(tr -cd '\r' <"$WORK/short.txt" | wc -c)" = "$(wc -l <"$WORK/short.txt")" ]
  check "terminal, short run: summary line" grep -q 'tiltsim: paper_pitch18 -> ' "$WORK/short.txt"
  script -qec "'$T' run '$P' ${long[*]} -o '$WORK/tty.csv' -q" /dev/null >"$WORK/quiet.txt" 2>&1
  check "terminal, -q: nothing at all" [ ! -s "$WORK/quiet.txt" ]
  check "the CSV is the same with and without a terminal" cmp -s "$WORK/long.csv" "$WORK/tty.csv"
else
  bad "terminal case" "script(1) (util-linux) not installed"
fi

finish
