#!/usr/bin/env bash
# `tiltsim run --summary FILE`: the three formats, fixed fields, null where a figure does not
# apply, written for a failed run too, and the figures cross-checked against the full-rate CSV
# (tests/support/summary_check.py).
#   tests/cli/summary_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
PY=/usr/bin/python3

expect_exit "summary as JSON" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/p.csv" --summary "$WORK/p.json"
check "JSON parses" $PY -c "import json,sys; json.load(open(sys.argv[1]))" "$WORK/p.json"
expect_exit "summary as YAML" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/p2.csv" --summary "$WORK/p.yaml"
expect_exit "summary as CSV" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/p3.csv" --summary "$WORK/p.csv.summary.csv"
check "CSV summary is a header and one row" [ "$(wc -l <"$WORK/p.csv.summary.csv")" = 2 ]
check "YAML and JSON hold the same fields and values (wall time aside)" $PY -c "
import json, sys
j = json.load(open(sys.argv[1]))
y = {}
for line in open(sys.argv[2]):
    k, v = line.rstrip('\n').split(': ', 1)
    y[k] = json.loads(v)
c = dict(zip(*[l.rstrip('\n').split(',') for l in open(sys.argv[3])]))
assert list(j) == list(y) == list(c), 'field order'
for k in j:
    if k == 'wall_time_s': continue
    assert j[k] == y[k], k
    assert (c[k] == '' if j[k] is None else c[k] == (str(j[k]).lower() if isinstance(j[k], bool) else c[k])), k
    if isinstance(j[k], float): assert float(c[k]) == j[k], k
" "$WORK/p.json" "$WORK/p.yaml" "$WORK/p.csv.summary.csv"

for sc in paper_pitch18 roll_hover hover; do
  "$T" run "$S/$sc.yaml" -q -o "$WORK/$sc.csv" --set output.every=1 --summary "$WORK/$sc.json"
  check "$sc: summary figures agree with the CSV" $PY "$ROOT/tests/support/summary_check.py" "$WORK/$sc.csv" "$WORK/$sc.json" >"$WORK/check.txt"
  grep FAIL "$WORK/check.txt" || true
done
# A run that starts yawed 30 deg off: the first correction drives two rotors to the clamp at 0.
"$T" run "$S/hover.yaml" -q -o "$WORK/yawed.csv" --set 'initial.attitude_deg=[0,0,30]' --set output.every=1 --summary "$WORK/yawed.json"
check "yawed start: time at the rotor-speed clamp is reported" $PY -c "import json,sys; assert json.load(open(sys.argv[1]))['time_at_rotor_limit_s'] > 0" "$WORK/yawed.json"
check "yawed start: figures agree with the CSV" $PY "$ROOT/tests/support/summary_check.py" "$WORK/yawed.csv" "$WORK/yawed.json" >"$WORK/check.txt"

expect_exit "open loop summary" 0 "$T" run "$S/open_loop_climb.yaml" -q -o "$WORK/o.csv" --summary "$WORK/o.json"
check "open loop: tracking figures are null, rotor figures present" $PY -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['control'] == 'open_loop'
for k in ('final_position_error_m', 'rms_position_error_m', 'max_roll_error_deg', 'settling_time_s'): assert s[k] is None, k
assert s['max_rotor_speed_rad_s'] == 650 and s['rotor_speed_max_rad_s'] is None and s['diverged'] is False
" "$WORK/o.json"

expect_exit "diverging run: exit 1" 1 "$T" run "$ROOT/tests/data/paper_pitch18_no_ground.yaml" -q -o "$WORK/d.csv" --set gains.kp_theta=200000 --summary "$WORK/d.json"
check "diverging run: summary written, diverged with t and variable, no settling time" $PY -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['diverged'] is True and 0 < s['diverged_t_s'] < 12 and s['diverged_variable'] and s['settling_time_s'] is None
assert s['t_end_s'] < s['diverged_t_s']
" "$WORK/d.json"

finish
