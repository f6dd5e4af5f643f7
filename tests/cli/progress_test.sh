#!/usr/bin/env bash
# The progress line: shown on a terminal for runs longer than the 1 s delay, never when stderr is
# not a terminal; -q silences the summary line (and the progress line); the line is erased before
# the summary line.
#   tests/cli/progress_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
P="$ROOT/scenarios/paper_pitch18.yaml"
# The line's clock is the stepped test clock (src/cli/progress.hpp): each progress update (one per
# 1000 steps, from t = 0) advances it by 0.25 s, whatever the machine's speed. The paper mission
# (12 s, 12000 steps) gets 13 updates: the clock passes the 1 s delay at the 4th, at t = 3 s, and
# every later update redraws the line (0.25 s > the 0.2 s refresh): 10 lines, t = 3 .. 12 s. A
# 2.5 s run gets 3 updates (0.75 s): no line.
export TILTSIM_PROGRESS_CLOCK_STEP_S=0.25
long=(--set output.every=1000)
long_steps=12000 long_s=12
short=(--set sim.duration=2.5)

expect_exit "long run, stderr not a terminal" 0 "$T" run "$P" "${long[@]}" -o "$WORK/long.csv"
check "no progress line (no carriage return)" bash -c "! grep -q $'\r' '$WORK/err'"
check "exactly the summary line on stderr" [ "$(wc -l <"$WORK/err")" = 1 ]
check "summary line present" grep -q "^tiltsim: paper_pitch18 -> .*long.csv: $long_steps steps to t = $long_s s" "$WORK/err"
expect_exit "-q: long run" 0 "$T" run "$P" "${long[@]}" -o "$WORK/long.csv" -q
check "-q: stderr empty" [ ! -s "$WORK/err" ]
expect_exit "-q: a failing run still reports its error" 1 "$T" run "$ROOT/tests/data/paper_pitch18_no_ground.yaml" --set gains.kp_theta=200000 -o "$WORK/fail.csv" -q
check "-q: error line kept, summary line gone" bash -c "[ \"\$(wc -l <'$WORK/err')\" = 1 ] && grep -q 'run failed at t = ' '$WORK/err'"

# progress_lines FILE: each progress line the terminal received, one a line, without its \r and \e[K.
progress_lines() { tr '\r' '\n' <"$1" | grep -a '^tiltsim: paper_pitch18: t = ' | sed $'s/\e\\[K$//'; }

# A terminal: script(1) runs the command on a pseudo-terminal and records what it printed.
if command -v script >/dev/null 2>&1; then
  script -qec "'$T' run '$P' ${long[*]} -o '$WORK/tty.csv'" /dev/null >"$WORK/tty.txt" 2>&1
  check "terminal: progress line shown" grep -qE $'\r'"tiltsim: paper_pitch18: t = [0-9.]+ of $long_s s \\([0-9]+ %\\), [0-9.]+ s elapsed" "$WORK/tty.txt"
  check "terminal: the line first appears once the clock reaches 1 s, at t = 3 s" \
    [ "$(progress_lines "$WORK/tty.txt" | head -n 1)" = "tiltsim: paper_pitch18: t = 3.0 of 12 s (25 %), 1.0 s elapsed, about 3 s left" ]
  check "terminal: then redrawn at each update, up to t = 12 s (10 lines)" \
    [ "$(progress_lines "$WORK/tty.txt" | cut -d' ' -f5 | tr '\n' ' ')" = "3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 " ]
  check "terminal: line erased before the summary line" grep -qF $'\r\e[Ktiltsim: paper_pitch18 -> ' "$WORK/tty.txt"
  check "terminal: nothing after the summary line but the terminal's newline" \
    bash -c "tail -c +\$(grep -abo 'tiltsim: paper_pitch18 -> ' '$WORK/tty.txt' | cut -d: -f1 | head -n 1) '$WORK/tty.txt' | tail -c 2 | cmp -s - <(printf '\r\n')"
  script -qec "'$T' run '$P' ${short[*]} -o '$WORK/short.csv'" /dev/null >"$WORK/short.txt" 2>&1
  # The terminal turns each "\n" into "\r\n": any other "\r" would be a progress line.
  check "terminal, short run: no progress line" [ "$(tr -cd '\r' <"$WORK/short.txt" | wc -c)" = "$(wc -l <"$WORK/short.txt")" ]
  check "terminal, short run: summary line" grep -q 'tiltsim: paper_pitch18 -> ' "$WORK/short.txt"
  # The real clock: a 50-step run ends within microseconds of its first update, far below 1 s.
  env -u TILTSIM_PROGRESS_CLOCK_STEP_S script -qec "'$T' run '$P' --set sim.duration=0.05 -o '$WORK/short.csv'" /dev/null >"$WORK/short.txt" 2>&1
  check "terminal, steady clock, 50-step run: no progress line" [ "$(tr -cd '\r' <"$WORK/short.txt" | wc -c)" = "$(wc -l <"$WORK/short.txt")" ]
  script -qec "'$T' run '$P' ${long[*]} -o '$WORK/tty.csv' -q" /dev/null >"$WORK/quiet.txt" 2>&1
  check "terminal, -q: nothing at all" [ ! -s "$WORK/quiet.txt" ]
  check "the CSV is the same with and without a terminal" cmp -s "$WORK/long.csv" "$WORK/tty.csv"
else
  bad "terminal case" "script(1) (util-linux) not installed"
fi

finish
