#!/usr/bin/env bash
# Feedback and faults through the binary (docs/faults.md): the same seed gives the same bytes, a
# different seed different bytes; a fault leaves the rows before its time byte for byte as
# without it; output.measured adds the _meas columns after the pinned ones; the summary has
# rms_attitude_error_deg and fault_times_s.
#   tests/cli/feedback_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
noise=(--set 'feedback={rate_hz: 200, delay_s: 0.005, noise: {position_m: 0.001, attitude_deg: 0.1, rate_rad_s: 0.01, gyro_bias_rate_rad_s_sqrt_s: 0.001}}'
       --set sim.duration=2)

expect_exit "noisy run, seed 1" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/s1.csv" "${noise[@]}" --seed 1
expect_exit "noisy run, seed 1 again" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/s1b.csv" "${noise[@]}" --set seed=1
expect_exit "noisy run, seed 2" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/s2.csv" "${noise[@]}" --seed 2
check "same seed, same bytes" cmp -s "$WORK/s1.csv" "$WORK/s1b.csv"
check_not "different seed, different bytes" cmp -s "$WORK/s1.csv" "$WORK/s2.csv"

expect_exit "plain run" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/plain.csv"
for fault in '{t: 6, rotor: 1, effectiveness: 0.7}' '{t: 6, servo: 2, stuck: true}'; do
  expect_exit "fault $fault" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/fault.csv" \
    --set "faults=[$fault]" --summary "$WORK/fault.json"
  # Rows 2..6000 are t = 0 .. 5.999 (row 1 the header).
  check "fault $fault: the rows before t = 6 are byte-identical" \
    cmp -s <(head -n 6001 "$WORK/plain.csv") <(head -n 6001 "$WORK/fault.csv")
  check_not "fault $fault: the run after it differs" cmp -s "$WORK/plain.csv" "$WORK/fault.csv"
  check "fault $fault: fault_times_s is 6" grep -q '"fault_times_s": "6"' "$WORK/fault.json"
done

expect_exit "measured columns" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/m.csv" "${noise[@]}" \
  --seed 1 --set output.measured=true --summary "$WORK/m.json"
check "measured: the header ends with the 12 _meas columns after the reference" \
  grep -q '^t,x,y,z,.*,yaw_ref_deg,x_meas,y_meas,z_meas,vx_meas,vy_meas,vz_meas,roll_meas_deg,pitch_meas_deg,yaw_meas_deg,p_meas,q_meas,r_meas$' "$WORK/m.csv"
check "measured: the true-state columns are those of the run without them" \
  cmp -s <(cut -d, -f1-27 "$WORK/m.csv") "$WORK/s1.csv"
check "summary: rms_attitude_error_deg is a number" /usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['rms_attitude_error_deg'] > 0 and s['fault_times_s'] is None, s" "$WORK/m.json"
expect_exit "output.measured with open loop is bad input" 2 "$T" run "$S/open_loop_climb.yaml" -q \
  -o "$WORK/ol.csv" --set output.measured=true
expect_no_file "... and writes nothing" "$WORK/ol.csv"
finish
