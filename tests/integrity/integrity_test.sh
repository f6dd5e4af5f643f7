#!/usr/bin/env bash
# Output-integrity and divergence cases of the real binary, one per CTest test:
#   integrity_test.sh TILTSIM SOURCE_DIR CASE [sanitized]
# Each case runs in a fresh scratch directory ($WORK/case); each assertion prints "ok" or "FAIL" and
# the last line is "N passed, M failed" (tests/support/lib.sh).
set -uo pipefail
set -m  # job control: background runs get their own process group and default SIGINT handling
source "$(dirname "$0")/../support/lib.sh"

tiltsim=$(realpath "$1") source_dir=$(realpath "$2") case_name=$3 sanitized=${4:-}
mkdir "$WORK/case" && cd "$WORK/case" || fatal "no scratch directory"

# The run's stderr (err in the scratch directory), shown after a failed check.
show_err() { [[ -f err ]] && sed 's/^/  stderr: /' err | head -c 3000; return 0; }
exits() { [[ $rc -eq $1 ]]; }  # exits CODE: the last run's status ($rc) is CODE
# No temporary beside FILE: neither ".tiltsim-*" (output_file.hpp) nor the older "FILE.tmp.*".
no_temporaries() { ! compgen -G "$(dirname "$1")/.tiltsim-*" >/dev/null && ! compgen -G "$1.tmp.*" >/dev/null; }

# A scenario flying the paper's mission for DURATION seconds, writing every EVERY-th step.
long_scenario() {  # NAME DURATION EVERY
  sed -e "s|\.\./configs/|$source_dir/configs/|" \
      -e "s|duration: 12.0|duration: $2|" -e "s|every: 1}|every: $3}|" \
      "$source_dir/scenarios/paper_pitch18.yaml" >"$1"
}

# Starts a long run into out.csv, waits until its temporary (.tiltsim-PID-RANDOM) holds rows, sends
# SIGNAL; sets rc (the exit status), pid and temp. The run would take a while; it is stopped within a second of writing.
# Called in the main shell (not in $(...)), where job control leaves SIGINT at its default.
interrupt_run() {  # SIGNAL
  long_scenario long.yaml 600.0 1
  "$tiltsim" run long.yaml -o out.csv 2>err &
  pid=$!
  temp=""
  for ((i = 0; i < 600; ++i)); do
    temp=$(compgen -G ".tiltsim-$pid-*" | head -1)
    [[ -n $temp && -s $temp ]] && break
    sleep 0.05
  done
  [[ -n $temp && -s $temp ]] || { kill -KILL "$pid"; fatal "the run never wrote .tiltsim-$pid-*"; }
  ok "the run wrote its temporary $temp"
  kill -"$1" "$pid"
  wait "$pid"
  rc=$?
}

case $case_name in
  dev_full)  # a full disk: reported with the path and reason, exit 1, the device left a device
    "$tiltsim" run "$source_dir/scenarios/hover.yaml" -o /dev/full 2>err
    rc=$?
    check "exit 1 (got $rc)" exits 1
    expect_in "write error reported" err "tiltsim: error: /dev/full: write failed: No space left on device"
    check "/dev/full is still a character device" test -c /dev/full
    check "no temporary beside /dev/full" no_temporaries /dev/full ;;

  dev_null)  # a device target is written directly and succeeds
    "$tiltsim" run "$source_dir/scenarios/hover.yaml" -o /dev/null 2>err
    rc=$?
    check "exit 0 (got $rc)" exits 0
    check "/dev/null is still a character device" test -c /dev/null
    check "no temporary beside /dev/null" no_temporaries /dev/null ;;

  sigkill)  # SIGKILL cannot be caught: no file under the real name, only the pid's temporary
    interrupt_run KILL
    check "exit 137, SIGKILL (got $rc)" exits 137
    expect_no_file "no out.csv after SIGKILL" out.csv
    check "the temporary $temp remains" test -s "$temp"
    check "the temporary is the CSV" grep -q '^t,x,y,z,' "$temp" ;;

  sigterm | sigint | sighup)  # caught: the temporary is removed, the signal's status kept
    signal=${case_name#sig}; signal=${signal^^}
    { echo "previous contents"; } >out.csv
    interrupt_run "$signal"
    expected=$((128 + $(kill -l "$signal")))
    check "exit $expected, SIG$signal (got $rc)" exits "$expected"
    check "out.csv unchanged" test "$(cat out.csv)" == "previous contents"
    check "no temporary left" no_temporaries out.csv ;;

  diverged_tilt)  # sim.abort stops the run: exit 1, time/variable/value named, rows kept
    cat >tumble.yaml <<YAML
vehicle: $source_dir/configs/vehicle.yaml
sim: {dt: 0.001, duration: 5.0, abort: {max_tilt_deg: 60}}
initial: {position: [0, 0, 10]}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 700, 620, 540], tilt_deg: [0, 0, 0, 0]}
YAML
    "$tiltsim" run tumble.yaml -o out.csv 2>err
    rc=$?
    check "exit 1 (got $rc)" exits 1
    line=$(grep -a "run failed at t = " err)
    check "a failure message" test -n "$line"
    t_fail="" t_last=""
    if [[ $line =~ run\ failed\ at\ t\ =\ ([0-9.]+)\ s:\ body_tilt_deg\ =\ (6[0-9.]+)\ exceeds\ sim\.abort\.max_tilt_deg\ =\ 60\;\ the\ rows\ up\ to\ t\ =\ ([0-9.]+)\ s\ are\ in\ out\.csv ]]; then
      ok "the message names t, the variable, its value and the limit"
      t_fail=${BASH_REMATCH[1]} t_last=${BASH_REMATCH[3]}
    else
      bad "the message names t, the variable, its value and the limit" "unexpected message: $line"
    fi
    expect_in "DIVERGED in the summary line" err "DIVERGED"
    check "out.csv kept (the rows so far)" test -f out.csv
    check "no temporary left" no_temporaries out.csv
    check "out.csv has the header" grep -q '^t,x,y,z,' <(head -1 out.csv)
    last_t=$(tail -1 out.csv | cut -d, -f1)
    check "last row at the t the message says ($last_t, $t_last)" test -n "$t_last" -a "$last_t" == "$t_last"
    rows=$(($(wc -l <out.csv) - 1))
    # every = 1: one row per step from t = 0 to t_last, i.e. t_last / dt + 1 rows.
    expected_rows=$(awk -v t="$t_last" 'BEGIN { printf "%d", t / 0.001 + 1.5 }')
    check "one row per step up to t_last ($rows, expected $expected_rows)" test "$rows" -eq "$expected_rows"
    check "the failure at t = $t_fail is the step after the last row ($t_last)" \
      awk -v a="$t_fail" -v b="$t_last" 'BEGIN { exit !(a != "" && a > b && a - b < 0.0015) }' ;;

  diverged_nonfinite)  # an infinite thrust: the first non-finite variable is named
    cat >inf.yaml <<YAML
vehicle: $source_dir/configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
initial: {position: [0, 0, 1]}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
  - {t: 0.5, rotor_speeds: [1e200, 1e200, 1e200, 1e200], tilt_deg: [0, 0, 0, 0]}
YAML
    "$tiltsim" run inf.yaml -o out.csv 2>err
    rc=$?
    check "exit 1 (got $rc)" exits 1
    # 0 * inf in R_WB f_B makes vx NaN first (vz is +inf); the first in CSV order is named.
    expect_in "the first non-finite variable named" err "run failed at t = 0.501 s: vx became non-finite (nan); the rows up to t = 0.5 s are in out.csv"
    check "last row at t = 0.5" test "$(tail -1 out.csv | cut -d, -f1)" == 0.5 ;;

  huge_run_warning)  # > 1 GB estimated: warned before the first row, with the estimate
    # 30 million steps cannot finish within the 2 s allowed; /dev/null spares the disk.
    long_scenario huge.yaml 30000.0 1
    timeout -s TERM 2 "$tiltsim" run huge.yaml -o /dev/null 2>err
    rc=$?
    check "still running after 2 s (exit 124, got $rc)" exits 124
    expect_in "warned with the estimate" err "tiltsim: warning: /dev/null will be about 13 GB (30000001 rows of 30000000 steps); raise output.every to write fewer rows"
    long_scenario small.yaml 3000.0 10  # 300001 rows: about 130 MB
    timeout -s TERM 2 "$tiltsim" run small.yaml -o /dev/null 2>err
    check_not "no warning for a run of 130 MB" grep -aq warning err
    check "no other files ($(ls | tr '\n' ' '))" test "$(ls | tr '\n' ' ')" == "err huge.yaml small.yaml " ;;

  many_waypoints)  # 50000 waypoints (2.4 MB): loads and runs in bounded time and memory
    {
      printf 'vehicle: %s/configs/vehicle.yaml\ngains: %s/configs/gains.yaml\n' "$source_dir" "$source_dir"
      printf 'sim: {dt: 0.001, duration: 1.0}\noutput: {every: 100}\nreference:\n  waypoints:\n'
      awk 'BEGIN { for (i = 0; i < 50000; ++i) printf "    - {t: %.5f, position: [0.0, 0.0, %.3f]}\n", i * 1e-4, (i % 7) * 1e-3 }'
    } >many.yaml
    (
      [[ -n $sanitized ]] || ulimit -v 1048576  # 1 GiB; ASan needs terabytes of address space
      export ASAN_OPTIONS="hard_rss_limit_mb=1024:${ASAN_OPTIONS:-}"
      exec timeout 60 "$tiltsim" run many.yaml -o out.csv
    ) 2>err
    rc=$?
    check "exit 0 (got $rc)" exits 0
    check "11 rows and a header" test "$(wc -l <out.csv)" -eq 12 ;;

  repeatable)  # the same run twice gives the same bytes; -o - gives them too
    check "first run exits 0" "$tiltsim" run "$source_dir/scenarios/paper_pitch18.yaml" -o a.csv 2>err
    check "second run exits 0" "$tiltsim" run "$source_dir/scenarios/paper_pitch18.yaml" -o b.csv 2>err
    check "run to stdout exits 0" bash -c "'$tiltsim' run '$source_dir/scenarios/paper_pitch18.yaml' -o - >c.csv 2>err"
    check "two runs give the same bytes" cmp a.csv b.csv
    check "stdout gives the file's bytes" cmp a.csv c.csv ;;

  *) fatal "unknown case $case_name" ;;
esac
[[ $fail -eq 0 ]] || show_err
finish
