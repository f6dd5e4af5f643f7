#!/bin/sh
# Command-line tests of `tiltsim trim` and `tiltsim envelope`, and of a scenario with
# controller.hover = trim. Usage: tests/cli/trim_test.sh path/to/tiltsim (run from the repository
# root, as CTest does). Exits non-zero on the first failure, naming it.
set -u
tiltsim=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_exit CODE NAME -- runs the rest, capturing stdout/stderr in $tmp/out, $tmp/err
expect_exit() {
  want=$1
  name=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  got=$?
  [ "$got" -eq "$want" ] || fail "$name: exit $got, expected $want; stderr: $(cat "$tmp/err")"
}

# vec FILE KEY: the numbers of the first line "KEY: [a, b, ...]" (KEY with its indentation), one a line
vec() {
  sed -n 's/^'"$2"': \[\([^]]*\)\].*/\1/p' "$1" | head -n 1 | tr ',' '\n' | tr -d ' '
}

near() {  # near VALUE EXPECTED TOLERANCE NAME
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }' \
    || fail "$4: '$1' is not within $3 of $2"
}

contains() {  # contains FILE TEXT NAME
  grep -qF -- "$2" "$1" || fail "$3: '$2' not in $(basename "$1"): $(head -c 600 "$1")"
}

# --- trim: pinned YAML keys -------------------------------------------------------------------
expect_exit 0 "trim pitch 18" "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 18
for key in "rotor_speeds: [" "tilt_deg: [" "residual_force: [" "residual_torque: [" \
           "theorem:" "  difference:" "feasible: true" "unique: true"; do
  contains "$tmp/out" "$key" "trim pitch 18 yaml"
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
expect_exit 0 "trim json" "$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 12 --format json
[ "$(head -c 1 "$tmp/out")" = "{" ] && [ "$(tail -n 1 "$tmp/out")" = "}" ] || fail "trim json: not an object"
for key in '"feasible": true' '"theorem": null' '"rotor_speeds": [' '"tilt_deg": [' \
           '"residual_force": [' '"residual_torque": [' '"relative_residual": '; do
  contains "$tmp/out" "$key" "trim json"
done

expect_exit 0 "trim text" "$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 0 --format text
contains "$tmp/out" "rotor_speeds" "trim text"

# Km = 0: the theorems exactly, and the split is said to be free.
sed 's/^torque_coefficient:.*/torque_coefficient: 0.0/' configs/vehicle.yaml >"$tmp/km0.yaml"
expect_exit 0 "trim km0" "$tiltsim" trim "$tmp/km0.yaml" --roll-deg 0 --pitch-deg 18
contains "$tmp/out" "unique: false" "trim km0"
contains "$tmp/out" "thrust split between the pairs" "trim km0"
w_theorem=$(awk 'BEGIN { pi = atan2(0, -1); printf "%.17g", sqrt(0.468 * 9.81 / (4 * 2.98e-6 * cos(18 * pi / 180))) }')
for w in $(vec "$tmp/out" rotor_speeds); do near "$w" "$w_theorem" 1e-9 "trim km0: Eq. (14)"; done
near "$(vec "$tmp/out" tilt_deg | sed -n 2p)" 36 1e-9 "trim km0: tilt2 = 2 x pitch"
near "$(vec "$tmp/out" tilt_deg | sed -n 4p)" -36 1e-9 "trim km0: tilt4 = -tilt2"

# --- trim: infeasible attitudes exit 1 with the reason -----------------------------------------
expect_exit 1 "trim pitch 25" "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 25
contains "$tmp/err" "no trim at roll 0 deg, pitch 25 deg: no equilibrium" "trim pitch 25"
contains "$tmp/err" "nearest attitude that can be held is roll 0 deg, pitch 19.47" "trim pitch 25"
contains "$tmp/out" "feasible: false" "trim pitch 25"
contains "$tmp/out" 'failure: "no_equilibrium"' "trim pitch 25"
if grep -q "^rotor_speeds" "$tmp/out"; then fail "trim pitch 25: printed a trim"; fi

sed 's/^torque_coefficient:.*/torque_coefficient: 2.0e-6/' configs/vehicle.yaml >"$tmp/bigkm.yaml"
expect_exit 1 "trim negative w^2" "$tiltsim" trim "$tmp/bigkm.yaml" --roll-deg 0 --pitch-deg 15
contains "$tmp/err" "speed limit: rotor 2 needs w^2 =" "trim negative w^2"

expect_exit 1 "trim km0 tilt 90" "$tiltsim" trim "$tmp/km0.yaml" --roll-deg 0 --pitch-deg 50
contains "$tmp/err" "tilt limit" "trim km0 tilt 90"

# --- trim: bad input exits 2 -------------------------------------------------------------------
expect_exit 2 "trim pitch 95" "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 95
contains "$tmp/err" "--pitch-deg: must lie in (-90, 90) degrees (got 95)" "trim pitch 95"
expect_exit 2 "trim no roll" "$tiltsim" trim configs/vehicle.yaml --pitch-deg 5
expect_exit 2 "trim format" "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 5 --format xml
printf 'mass: -1\n' >"$tmp/bad.yaml"
expect_exit 2 "trim bad vehicle" "$tiltsim" trim "$tmp/bad.yaml" --roll-deg 0 --pitch-deg 5
contains "$tmp/err" "bad.yaml:1:7: vehicle.mass: must be > 0" "trim bad vehicle"
expect_exit 0 "trim help" "$tiltsim" trim --help

# --- envelope ----------------------------------------------------------------------------------
expect_exit 0 "envelope" "$tiltsim" envelope configs/vehicle.yaml --step-deg 10 --max-deg 30 -o "$tmp/env.csv"
[ "$(head -n 1 "$tmp/env.csv")" = "roll_deg,pitch_deg,feasible,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,residual,failure" ] \
  || fail "envelope: header $(head -n 1 "$tmp/env.csv")"
[ "$(wc -l <"$tmp/env.csv")" -eq 50 ] || fail "envelope: $(wc -l <"$tmp/env.csv") lines, expected 1 + 7 x 7"
grep -q '^0,0,1,620.6107621696593,' "$tmp/env.csv" || fail "envelope: level hover row"
grep -q '^0,30,0,nan,.*,1$' "$tmp/env.csv" || fail "envelope: pitch 30 row (no equilibrium)"
contains "$tmp/err" "of 49 attitudes can be held" "envelope summary"
expect_exit 2 "envelope step 0" "$tiltsim" envelope configs/vehicle.yaml --step-deg 0 -o "$tmp/env0.csv"
[ ! -e "$tmp/env0.csv" ] || fail "envelope step 0: wrote an output file"
expect_exit 2 "envelope max 90" "$tiltsim" envelope configs/vehicle.yaml --max-deg 90 -o "$tmp/env0.csv"

# --- scenarios with hover: trim ----------------------------------------------------------------
expect_exit 0 "run paper trim" "$tiltsim" run scenarios/paper_pitch18_trim.yaml -o "$tmp/paper_trim.csv"
expect_exit 0 "validate paper trim" "$tiltsim" validate scenarios/paper_pitch18_trim.yaml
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
expect_exit 2 "run no trim" "$tiltsim" run "$tmp/no_trim.yaml" -o "$tmp/no_trim.csv"
contains "$tmp/err" "no_trim.yaml:10:7: reference.attitude[1]: no trim at roll" "run no trim"
contains "$tmp/err" "no equilibrium" "run no trim"
[ ! -e "$tmp/no_trim.csv" ] || fail "run no trim: wrote an output file"
sed 's/hover: trim/hover: exact/' "$tmp/no_trim.yaml" >"$tmp/bad_mode.yaml"
expect_exit 2 "bad hover mode" "$tiltsim" validate "$tmp/bad_mode.yaml"
contains "$tmp/err" "unknown hover mode 'exact' (expected: theorem, trim)" "bad hover mode"

# --- trim echoes the degrees given, not their round trip through radians (14.999999999999998) ---
expect_exit 0 "trim echo" "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 15 --yaw-deg 15
contains "$tmp/out" "attitude_deg: [0, 15, 15]  # roll, pitch, yaw" "trim echo"
expect_exit 0 "trim echo json" "$tiltsim" trim configs/vehicle.yaml --roll-deg 15 --pitch-deg 0 --format json
contains "$tmp/out" '"attitude_deg": [15, 0, 0],' "trim echo json"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI trim check(s) failed" >&2
  exit 1
fi
echo "all CLI trim checks passed"
