#!/usr/bin/env bash
# Command-line tests of `tiltsim trim` and `tiltsim envelope`, and of a scenario with
# controller.hover = trim. Usage: tests/cli/trim_test.sh path/to/tiltsim (run from the repository
# root, as CTest does). Each check prints "ok" or "FAIL"; the last line is "N passed, M failed".
set -uo pipefail
tiltsim=$1
source "$(dirname "$0")/../support/lib.sh"
tmp=$WORK  # expect_exit leaves stdout in $tmp/out, stderr in $tmp/err

# vec FILE KEY: the numbers of the first line "KEY: [a, b, ...]" (KEY with its indentation), one a line
vec() {
  sed -n 's/^'"$2"': \[\([^]]*\)\].*/\1/p' "$1" | head -n 1 | tr ',' '\n' | tr -d ' '
}

within() {  # within VALUE EXPECTED TOLERANCE: VALUE is a number within TOLERANCE of EXPECTED
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'
}
near() {  # near VALUE EXPECTED TOLERANCE NAME
  check "$4: '$1' within $3 of $2" within "$1" "$2" "$3"
}

# --- trim: pinned YAML keys -------------------------------------------------------------------
expect_exit "trim pitch 18" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 18
for key in "rotor_speeds: [" "tilt_deg: [" "residual_force: [" "residual_torque: [" \
           "theorem:" "  difference:" "feasible: true" "unique: true"; do
  expect_in "trim pitch 18 yaml" "$tmp/out" "$key"
done

# The printed trim is exact to rounding and differs from the theorem (Km > 0). Numbers are
# shortest round-trip, so awk (double precision) reads back the exact doubles.
out=$tmp/out
for x in $(vec "$out" residual_force); do near "$x" 0 4.6e-12 "residual_force (1e-12 m g)"; done
for x in $(vec "$out" residual_torque); do near "$x" 0 1.1e-12 "residual_torque (1e-12 m g l)"; done
near "$(vec "$out" tilt_deg | sed -n 2p)" 42.98984316568646 1e-9 "trim tilt2 (docs/trim.md Eq. (T5))"
near "$(vec "$out" "  tilt_deg" | sed -n 2p)" 36 1e-12 "theorem tilt2 = 2 x 18 deg"
near "$(vec "$out" "    tilt_deg" | sed -n 2p)" 6.98984316568646 1e-9 "difference tilt2"
near "$(vec "$out" "    rotor_speeds" | sed -n 2p)" -94.3733 1e-3 "difference w2"

# JSON: the same keys; combined attitudes have no theorem.
expect_exit "trim json" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 12 --format json
check "trim json: an object" [ "$(head -c 1 "$tmp/out")" = "{" -a "$(tail -n 1 "$tmp/out")" = "}" ]
for key in '"feasible": true' '"theorem": null' '"rotor_speeds": [' '"tilt_deg": [' \
           '"residual_force": [' '"residual_torque": [' '"relative_residual": '; do
  expect_in "trim json" "$tmp/out" "$key"
done

expect_exit "trim text" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 0 --format text
expect_in "trim text" "$tmp/out" "rotor_speeds"

# Km = 0: the theorems exactly, and the split is said to be free.
sed 's/^torque_coefficient:.*/torque_coefficient: 0.0/' configs/vehicle.yaml >"$tmp/km0.yaml"
expect_exit "trim km0" 0 "$tiltsim" trim "$tmp/km0.yaml" --roll-deg 0 --pitch-deg 18
expect_in "trim km0" "$tmp/out" "unique: false"
expect_in "trim km0" "$tmp/out" "thrust split between the pairs"
w_theorem=$(awk 'BEGIN { pi = atan2(0, -1); printf "%.17g", sqrt(0.468 * 9.81 / (4 * 2.98e-6 * cos(18 * pi / 180))) }')
for w in $(vec "$tmp/out" rotor_speeds); do near "$w" "$w_theorem" 1e-9 "trim km0: Eq. (14)"; done
near "$(vec "$tmp/out" tilt_deg | sed -n 2p)" 36 1e-9 "trim km0: tilt2 = 2 x pitch"
near "$(vec "$tmp/out" tilt_deg | sed -n 4p)" -36 1e-9 "trim km0: tilt4 = -tilt2"

# --- trim: infeasible attitudes exit 1 with the reason -----------------------------------------
expect_exit "trim pitch 25" 1 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 25
expect_in "trim pitch 25" "$tmp/err" "no trim at roll 0 deg, pitch 25 deg: no equilibrium"
expect_in "trim pitch 25" "$tmp/err" "nearest attitude that can be held is roll 0 deg, pitch 19.47"
expect_in "trim pitch 25" "$tmp/out" "feasible: false"
expect_in "trim pitch 25" "$tmp/out" 'failure: "no_equilibrium"'
check_not "trim pitch 25: no trim printed" grep -q "^rotor_speeds" "$tmp/out"

sed 's/^torque_coefficient:.*/torque_coefficient: 2.0e-6/' configs/vehicle.yaml >"$tmp/bigkm.yaml"
expect_exit "trim negative w^2" 1 "$tiltsim" trim "$tmp/bigkm.yaml" --roll-deg 0 --pitch-deg 15
expect_in "trim negative w^2" "$tmp/err" "speed limit: rotor 2 needs w^2 ="

expect_exit "trim km0 tilt 90" 1 "$tiltsim" trim "$tmp/km0.yaml" --roll-deg 0 --pitch-deg 50
expect_in "trim km0 tilt 90" "$tmp/err" "tilt limit"

# --- trim: bad input exits 2 -------------------------------------------------------------------
expect_exit "trim pitch 95" 2 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 95
expect_in "trim pitch 95" "$tmp/err" "--pitch-deg: must lie in (-90, 90) degrees (got 95)"
expect_exit "trim no roll" 2 "$tiltsim" trim configs/vehicle.yaml --pitch-deg 5
expect_exit "trim format" 2 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 5 --format xml
printf 'mass: -1\n' >"$tmp/bad.yaml"
expect_exit "trim bad vehicle" 2 "$tiltsim" trim "$tmp/bad.yaml" --roll-deg 0 --pitch-deg 5
expect_in "trim bad vehicle" "$tmp/err" "bad.yaml:1:7: vehicle.mass: must be > 0"
expect_exit "trim help" 0 "$tiltsim" trim --help

# --- envelope ----------------------------------------------------------------------------------
expect_exit "envelope" 0 "$tiltsim" envelope configs/vehicle.yaml --step-deg 10 --max-deg 30 -o "$tmp/env.csv"
check "envelope: header" \
  [ "$(head -n 1 "$tmp/env.csv")" = "roll_deg,pitch_deg,feasible,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,residual,failure" ]
check "envelope: 1 + 7 x 7 lines" [ "$(wc -l <"$tmp/env.csv")" -eq 50 ]
check "envelope: level hover row" grep -q '^0,0,1,620.6107621696593,' "$tmp/env.csv"
check "envelope: pitch 30 row (no equilibrium)" grep -q '^0,30,0,nan,.*,1$' "$tmp/env.csv"
expect_in "envelope summary" "$tmp/err" "of 49 attitudes can be held"
expect_exit "envelope step 0" 2 "$tiltsim" envelope configs/vehicle.yaml --step-deg 0 -o "$tmp/env0.csv"
expect_no_file "envelope step 0: no output file" "$tmp/env0.csv"
expect_exit "envelope max 90" 2 "$tiltsim" envelope configs/vehicle.yaml --max-deg 90 -o "$tmp/env0.csv"

# --- scenarios with hover: trim ----------------------------------------------------------------
expect_exit "run paper trim" 0 "$tiltsim" run scenarios/paper_pitch18_trim.yaml -o "$tmp/paper_trim.csv"
expect_exit "validate paper trim" 0 "$tiltsim" validate scenarios/paper_pitch18_trim.yaml
cat >"$tmp/no_trim.yaml" <<EOF
vehicle: $(pwd)/configs/vehicle.yaml
gains: $(pwd)/configs/gains.yaml
controller: {hover: trim}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
  attitude:
    - {t: 0.0, roll_deg: 0.0}
    - {t: 1.0, roll_deg: 24.0}
EOF
expect_exit "run no trim" 2 "$tiltsim" run "$tmp/no_trim.yaml" -o "$tmp/no_trim.csv"
expect_in "run no trim" "$tmp/err" "no_trim.yaml:10:7: reference.attitude[1]: no trim at roll"
expect_in "run no trim" "$tmp/err" "no equilibrium"
expect_no_file "run no trim: no output file" "$tmp/no_trim.csv"
sed 's/hover: trim/hover: exact/' "$tmp/no_trim.yaml" >"$tmp/bad_mode.yaml"
expect_exit "bad hover mode" 2 "$tiltsim" validate "$tmp/bad_mode.yaml"
expect_in "bad hover mode" "$tmp/err" "unknown hover mode 'exact' (expected: theorem, trim)"

# --- trim echoes the degrees given, not their round trip through radians (14.999999999999998) ---
expect_exit "trim echo" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 15 --yaw-deg 15
expect_in "trim echo" "$tmp/out" "attitude_deg: [0, 15, 15]  # roll, pitch, yaw"
expect_exit "trim echo json" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 15 --pitch-deg 0 --format json
expect_in "trim echo json" "$tmp/out" '"attitude_deg": [15, 0, 0],'

finish
