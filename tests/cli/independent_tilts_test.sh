#!/usr/bin/env bash
# Command-line tests of `tiltsim trim --tilts independent` and `tiltsim envelope --tilts
# independent` (four independent tilts, docs/trim.md "Independent tilts"). Usage:
# tests/cli/independent_tilts_test.sh path/to/tiltsim (run from the repository root, as CTest does).
set -uo pipefail
tiltsim=$1
source "$(dirname "$0")/../support/lib.sh"
tmp=$WORK

vec() {  # vec FILE KEY: the numbers of the first line "KEY: [a, b, ...]", one a line
  sed -n 's/^'"$2"': \[\([^]]*\)\].*/\1/p' "$1" | head -n 1 | tr ',' '\n' | tr -d ' '
}
within() {  # within VALUE EXPECTED TOLERANCE
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'
}
near() { check "$4: '$1' within $3 of $2" within "$1" "$2" "$3"; }

# --- trim: the same keys as paired, four independent tilts ---------------------------------------
expect_exit "independent pitch 25" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 25 \
  --tilts independent
for key in "feasible: true" "unique: false" "rotor_speeds: [" "tilt_deg: [" "residual_force: [" \
           "residual_torque: [" "relative_residual: " "theorem:" "note: \"independent tilts"; do
  expect_in "independent pitch 25 yaml" "$tmp/out" "$key"
done
# The minimum-norm equilibrium (docs/trim.md): rotors 1 and 3 untilted, 2 and 4 unequal.
near "$(vec "$tmp/out" tilt_deg | sed -n 2p)" 47.942240 1e-5 "tilt2"
near "$(vec "$tmp/out" tilt_deg | sed -n 4p)" -38.833168 1e-5 "tilt4"
near "$(vec "$tmp/out" rotor_speeds | sed -n 1p)" 590.82268 1e-4 "w1"
for x in $(vec "$tmp/out" residual_force); do near "$x" 0 4.6e-12 "residual_force (1e-12 m g)"; done
for x in $(vec "$tmp/out" residual_torque); do near "$x" 0 1.1e-12 "residual_torque (1e-12 m g l)"; done

# Outside the paired envelope (pitch 30 has no paired equilibrium), held with independent tilts.
expect_exit "paired pitch 30: none" 1 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 30
expect_exit "independent 30/30" 0 "$tiltsim" trim configs/vehicle.yaml --roll-deg 30 --pitch-deg 30 \
  --tilts independent --format json
expect_in "independent json" "$tmp/out" '"feasible": true'

# --tilts paired is today's behaviour, byte for byte.
"$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 12 >"$tmp/default.yaml" 2>&1
"$tiltsim" trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 12 --tilts paired >"$tmp/paired.yaml" 2>&1
check "--tilts paired = default" cmp -s "$tmp/default.yaml" "$tmp/paired.yaml"

# --- infeasible: exit 1, the reason and the nearest attitude --------------------------------------
expect_exit "actuated pitch 40" 1 "$tiltsim" trim configs/vehicle_actuated.yaml --roll-deg 0 \
  --pitch-deg 40 --tilts independent
expect_in "actuated pitch 40" "$tmp/out" 'failure: "tilt_limit"'
expect_in "actuated pitch 40" "$tmp/out" "nearest:"
expect_stderr "actuated pitch 40: nearest on stderr" "the nearest attitude that can be held is roll 0 deg, pitch 37.7"
near "$(vec "$tmp/out" "  attitude_deg" | sed -n 2p)" 37.769 1e-3 "nearest pitch (+-45 deg tilts)"
expect_exit "actuated 30/30" 1 "$tiltsim" trim configs/vehicle_actuated.yaml --roll-deg 30 \
  --pitch-deg 30 --tilts independent
near "$(vec "$tmp/out" "  attitude_deg" | sed -n 1p)" 25.102 1e-3 "nearest roll = pitch (+-45 deg tilts)"

# --- bad --tilts: exit 2 -------------------------------------------------------------------------
expect_exit "bad --tilts" 2 "$tiltsim" trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 5 --tilts pairs
expect_stderr "bad --tilts names the choices" "paired"
expect_exit "envelope bad --tilts" 2 "$tiltsim" envelope configs/vehicle.yaml --tilts x -o "$tmp/bad.csv"
expect_no_file "envelope bad --tilts: no output file" "$tmp/bad.csv"

# --- envelope: the same columns, more attitudes held -------------------------------------------------
expect_exit "envelope independent" 0 "$tiltsim" envelope configs/vehicle_actuated.yaml --step-deg 10 \
  --max-deg 40 --tilts independent -o "$tmp/ind.csv"
expect_exit "envelope paired" 0 "$tiltsim" envelope configs/vehicle_actuated.yaml --step-deg 10 \
  --max-deg 40 -o "$tmp/pair.csv"
check "envelope: same header" [ "$(head -n 1 "$tmp/ind.csv")" = "$(head -n 1 "$tmp/pair.csv")" ]
check "envelope: 1 + 9 x 9 lines" [ "$(wc -l <"$tmp/ind.csv")" -eq 82 ]
held_ind=$(awk -F, 'NR > 1 && $3 == 1' "$tmp/ind.csv" | wc -l)
held_pair=$(awk -F, 'NR > 1 && $3 == 1' "$tmp/pair.csv" | wc -l)
check "envelope: independent holds more ($held_ind > $held_pair)" [ "$held_ind" -gt "$held_pair" ]
check "envelope: pitch 30 held independently" grep -q '^0,30,1,' "$tmp/ind.csv"
check "envelope: pitch 40 refused at the tilt limit" grep -q '^0,40,0,nan,.*,2$' "$tmp/ind.csv"
"$tiltsim" envelope configs/vehicle.yaml --step-deg 10 --max-deg 30 -o "$tmp/d.csv" 2>/dev/null
"$tiltsim" envelope configs/vehicle.yaml --step-deg 10 --max-deg 30 --tilts paired -o "$tmp/p.csv" 2>/dev/null
check "envelope --tilts paired = default" cmp -s "$tmp/d.csv" "$tmp/p.csv"

finish
