# shellcheck shell=bash
# What the cluster tests share (sourced by tests/cluster/slurm_test.sh and ssh_test.sh, after
# tests/support/lib.sh). It gives:
#   parse_args "$@"          TILTSIM [--require] [--measure]: sets TILTSIM (absolute), REQUIRE, MEASURE
#   must NAME COMMAND...     check, and stop the test (fatal) when it failed
#   skip WHY                 prints "skipped: WHY" and exits 0; with --require, a failure (exit 1)
#   need_root_and_packages WHAT PACKAGE...   skip unless root and the Debian packages are (or can
#                            be) installed (scripts/install_deps.sh --cluster)
#   free_port                a free TCP port on 127.0.0.1 above 20000, on stdout
#   make_sweep DIR [--chunks N]   the test sweep (40 runs) written under DIR, nothing run
#   local_reference DIR REF  the same runs as one local `tiltsim batch` under REF (its chunks
#                            concatenated, DIR replaced by REF)
#   check_same_outputs DIR REF    every CSV of DIR byte-identical to REF's, the effective
#                            configurations too (but for the path they name), and summary.csv:
#                            40 rows, all exit code 0
#   on_exit COMMAND          run COMMAND (a function name) on exit, before WORK is removed
#   alive PID                the process runs (not ended, not a zombie)
#   stop_pid NAME PID        SIGTERM, up to 15 s for it to end, then SIGKILL; reaped
#   run_waited COMMAND...    COMMAND, stopped at once when the test gets a signal
#   now                      seconds since the epoch with nanoseconds (for timings)
SWEEP="$ROOT/scripts/sweep_gains.sh"
# 40 runs of the paper mission (12 s of flight, 5 ms of computation each), decimated output.
SWEEP_SCENARIO="$ROOT/scenarios/paper_pitch18.yaml"
SWEEP_GRID=(gains.kp_theta=1000:2800:200 gains.kd_theta=60,120,180,240 output.every=10)
SWEEP_RUNS=40

parse_args() {
  [[ $# -ge 1 && -x "$1" ]] || { echo "usage: $0 TILTSIM [--require] [--measure]" >&2; exit 2; }
  TILTSIM="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
  export TILTSIM
  shift
  REQUIRE=0 MEASURE=0
  local a
  for a in "$@"; do
    case "$a" in
      --require) REQUIRE=1 ;;
      --measure) MEASURE=1 ;;
      *) echo "$0: unknown option $a" >&2; exit 2 ;;
    esac
  done
}

must() {
  local before=$fail
  check "$@"
  [[ $fail -eq $before ]] || fatal "$1 failed"
}

skip() {
  if [[ $REQUIRE -eq 1 ]]; then
    echo "FAIL: skipped: $1 (and --require was given)"
    exit 1
  fi
  echo "skipped: $1"
  exit 0
}

need_root_and_packages() {  # WHAT PACKAGE...
  local what="$1" p missing=()
  shift
  [[ $(id -u) -eq 0 ]] || skip "needs root ($what)"
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  "$ROOT/scripts/install_deps.sh" --cluster >"$WORK/install.log" 2>&1 ||
    skip "needs root (${missing[*]} could not be installed: $(tail -n 1 "$WORK/install.log"))"
}

free_port() {
  local p i
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + RANDOM % 20000))
    [[ -z "$(ss -Htln "sport = :$p" 2>/dev/null)" ]] && { echo "$p"; return 0; }
  done
  return 1
}

make_sweep() {  # DIR [OPTIONS...]
  local dir="$1"
  shift
  "$SWEEP" "$SWEEP_SCENARIO" -o "$dir" "$@" "${SWEEP_GRID[@]}" >"$WORK/sweep.out" 2>&1 ||
    { cat "$WORK/sweep.out"; return 1; }
}

local_reference() {  # DIR REF
  mkdir -p "$2/runs"
  cat "$1"/chunks/*.txt | sed "s|'$1/|'$2/|g" >"$2/local.txt"
  "$TILTSIM" batch "$2/local.txt" -j "$(nproc)" -q
}

check_same_outputs() {  # DIR REF
  local f n=0 same=0 n_yaml=0 same_yaml=0
  for f in "$2"/runs/*.csv; do
    [[ "$f" == *.summary.csv ]] && continue
    n=$((n + 1))
    cmp -s "$f" "$1/runs/${f##*/}" && same=$((same + 1))
  done
  # A configuration names its own path (its "# Replay:" line): REF's with REF replaced by DIR.
  for f in "$2"/runs/*.yaml; do
    n_yaml=$((n_yaml + 1))
    cmp -s <(sed "s|$2/|$1/|g" "$f") "$1/runs/${f##*/}" && same_yaml=$((same_yaml + 1))
  done
  check "the local batch wrote $SWEEP_RUNS CSVs and configurations" [ "$n $n_yaml" = "$SWEEP_RUNS $SWEEP_RUNS" ]
  check "every CSV is byte-identical to the local batch's ($same of $n)" [ "$same" = "$n" ]
  check "every effective configuration is the local batch's ($same_yaml of $n_yaml)" [ "$same_yaml" = "$n_yaml" ]
  check "summary.csv has all $SWEEP_RUNS runs" [ "$(tail -n +2 "$1/summary.csv" | wc -l)" = $SWEEP_RUNS ]
  check "every run exited 0" \
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "exit_code") c = i; next } $c != "0" { bad = 1 } END { exit bad || !c }' "$1/summary.csv"
}

exit_hooks=()
on_exit() { exit_hooks+=("$1"); }
run_exit_hooks() {
  local h
  for h in "${exit_hooks[@]}"; do "$h"; done
  chmod -R u+rwX "$WORK" 2>/dev/null
  rm -rf "$WORK"
}
trap run_exit_hooks EXIT
# Stopped by a signal (a CI timeout, ^C): stop the command run_waited waits for, and exit, so that
# the EXIT trap stops the daemons.
waited_pid=""
on_signal() {
  [[ -n "$waited_pid" ]] && kill -TERM "$waited_pid" 2>/dev/null
  exit "$1"
}
trap 'on_signal 129' HUP
trap 'on_signal 130' INT
trap 'on_signal 143' TERM
# run_waited COMMAND...: COMMAND in the background, waited for (a signal interrupts the wait at
# once, where a foreground command would delay it until the command ended).
run_waited() {
  local status
  "$@" <&0 &  # (<&0: keep stdin, which & alone would make /dev/null)
  waited_pid=$!
  wait "$waited_pid"
  status=$?
  waited_pid=""
  return $status
}

alive() {  # PID: the process exists and has not ended (a zombie has)
  local state
  state="$(ps -o stat= -p "$1" 2>/dev/null)" && [[ "$state" != Z* ]]
}

stop_pid() {  # NAME PID
  local name="$1" pid="$2" i
  [[ -n "$pid" ]] || return 0
  if alive "$pid"; then
    kill -TERM "$pid" 2>/dev/null
    for ((i = 0; i < 150; i++)); do
      alive "$pid" || break
      sleep 0.1
    done
  fi
  if alive "$pid"; then
    echo "note: $name ($pid) did not stop on SIGTERM; SIGKILL" >&2
    kill -KILL "$pid" 2>/dev/null
  fi
  wait "$pid" 2>/dev/null
  return 0
}

now() { date +%s.%N; }
rate() { awk -v n="$1" -v t="$2" 'BEGIN { printf "%.1f", n / t }'; }  # N SECONDS: runs/s

# DIR: after the chunks of the sweep in DIR ran elsewhere: each chunk's status, the collection
# (--no-run), and every output byte-identical to one local `tiltsim batch` of the same runs (its
# wall time in t_local [s]).
collect_and_compare() {
  local D=$1 t0
  check "each chunk recorded its 10 runs" [ "$(cat "$D"/chunks/*.status | wc -l)" = $SWEEP_RUNS ]
  check "--no-run collects the sweep" make_sweep "$D" --no-run
  check "... all complete" grep -q "$SWEEP_RUNS ok, 0 failed .* 0 not complete" "$WORK/sweep.out"
  t0=$(now)
  check "the same runs as one local tiltsim batch" local_reference "$D" "$WORK/local"
  t_local=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
  check_same_outputs "$D" "$WORK/local"
}
