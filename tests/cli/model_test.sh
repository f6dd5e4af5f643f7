#!/usr/bin/env bash
# Command-line checks of the model-fidelity features: commanded CSV columns with an actuator
# model, time at limits in the summary, the coarse-step warning, sim.model errors.
# Usage: tests/cli/model_test.sh path/to/tiltsim   (run from the source tree)
set -uo pipefail
tiltsim=$1
source "$(dirname "$0")/../support/lib.sh"
tmp=$WORK/model
mkdir "$tmp"

# Ideal actuators: the pinned columns only.
check "paper model run exits 0" bash -c "'$tiltsim' run scenarios/paper_pitch18_papermodel.yaml -o '$tmp/paper.csv' 2>'$tmp/paper.err'"
check_not "no commanded columns without an actuator model" bash -c "head -1 '$tmp/paper.csv' | grep -q '_cmd'"
check_not "no saturation summary without an actuator model" grep -q 'time at limits' "$tmp/paper.err"

# Actuator model: commanded columns after the reference columns, saturation in the summary.
check "actuated run exits 0" bash -c "'$tiltsim' run scenarios/paper_pitch18_actuators.yaml -o '$tmp/act.csv' 2>'$tmp/act.err'"
expected='t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,x_ref,y_ref,z_ref,roll_ref_deg,pitch_ref_deg,yaw_ref_deg,w1_cmd,w2_cmd,w3_cmd,w4_cmd,tilt1_cmd_deg,tilt2_cmd_deg,tilt3_cmd_deg,tilt4_cmd_deg'
check "actuated header" [ "$(head -1 "$tmp/act.csv")" = "$expected" ]
check "saturation summary" grep -q 'time at limits: rotor speed [0-9.e+-]* s, tilt [0-9.e+-]* s, tilt rate [0-9.e+-]* s' "$tmp/act.err"
check_not "no warning at dt = 0.001" grep -q 'warning' "$tmp/act.err"
# The rotors start at rest: w1 = 0 while w1_cmd is the hover speed.
check "first actuated row: w1 = 0, w1_cmd the hover speed" \
  bash -c "sed -n 2p '$tmp/act.csv' | awk -F, '\$14 != 0 || \$28 < 600 { exit 1 }'"

# A step too coarse for motor_time_constant = 0.02 s under Euler warns once, with the numbers.
"$tiltsim" run scenarios/paper_pitch18_actuators.yaml --dt 0.005 -o "$tmp/coarse.csv" 2>"$tmp/coarse.err"
check "coarse-step warning, once" \
  [ "$(grep -c 'tiltsim: warning: motor_time_constant = 0.02 s with dt = 0.005 s: forward Euler is inaccurate' "$tmp/coarse.err")" = 1 ]

# Unknown sim.model: exit 2, located, no output file.
cat >"$tmp/bad.yaml" <<YAML
vehicle: $(pwd)/configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, model: euler_angles}
open_loop:
  - {t: 0.0, rotor_speeds: [600, 600, 600, 600], tilt_deg: [0, 0, 0, 0]}
YAML
expect_exit "bad sim.model exits 2" 2 "$tiltsim" run "$tmp/bad.yaml" -o "$tmp/bad.csv"
check "bad sim.model message" grep -q 'bad\.yaml:2:40: sim.model: unknown model .euler_angles. (expected: rigid_body, paper)' "$WORK/err"
expect_no_file "no output written for bad input" "$tmp/bad.csv"

# The new files validate.
expect_exit "the model files validate" 0 "$tiltsim" validate configs/vehicle_actuated.yaml \
  scenarios/paper_pitch18_papermodel.yaml scenarios/paper_pitch18_actuators.yaml

finish
