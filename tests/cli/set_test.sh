#!/usr/bin/env bash
# `tiltsim run --set` (applied and rejected), --dt/--integrator as sugar, and --dump-config replay.
#   tests/cli/set_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
row() { sed -n "$2p" "$1"; }                   # row N of a CSV (header is row 1)
col() { awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next } { print $k }' "$1"; }

# --- applied -----------------------------------------------------------------------------------
"$T" run "$S/hover.yaml" -q -o "$WORK/base.csv"
expect_exit "initial.position as a flow sequence" 0 "$T" run "$S/hover.yaml" -q -o "$WORK/pos.csv" --set 'initial.position=[0.5,-0.25,2]'
check "first row starts at the overridden position" [ "$(row "$WORK/pos.csv" 2 | cut -d, -f1-4)" = "0,0.5,-0.25,2" ]

expect_exit "gains.kp_z applied" 0 "$T" run "$S/hover.yaml" -q -o "$WORK/kp.csv" --set 'initial.position=[0,0,0.5]' --set gains.kp_z=4
"$T" run "$S/hover.yaml" -q -o "$WORK/kp8.csv" --set 'initial.position=[0,0,0.5]'
check_not "a different gain changes the trajectory" cmp -s "$WORK/kp.csv" "$WORK/kp8.csv"

expect_exit "vehicle.mass (a key of the vehicle file) applied" 0 "$T" run "$S/hover.yaml" -q -o "$WORK/m.csv" --set vehicle.mass=0.6
# Level hover speed of Eq. (7), w = sqrt(m g / (4 Kf)), is the controller's feedforward at t = 0.
w1="$(row "$WORK/m.csv" 2 | cut -d, -f14)"
check "rotor speed at t = 0 is Eq. (7) for the new mass" \
  awk -v w="$w1" 'BEGIN { e = sqrt(0.6 * 9.81 / (4 * 2.98e-6)); exit !(w - e < 1e-9 * e && e - w < 1e-9 * e) }'

expect_exit "indexed path into a sequence" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/wp.csv" --set 'reference.waypoints[3].position=[6.5,0.3,2]' --set output.every=1000
check "last waypoint moved: z_ref ends at 2" [ "$(col "$WORK/wp.csv" z_ref | tail -n 1)" = "2" ]

expect_exit "append to a sequence at index = length" 0 "$T" run "$S/hover.yaml" -q -o "$WORK/app.csv" --set 'reference.waypoints[1]={t: 2, position: [0, 0, 3]}'
check "appended waypoint reached: z_ref ends at 3" [ "$(col "$WORK/app.csv" z_ref | tail -n 1)" = "3" ]

expect_exit "--dt is sugar for --set sim.dt" 0 "$T" run "$S/hover.yaml" -q -o "$WORK/dt1.csv" --dt 0.002
"$T" run "$S/hover.yaml" -q -o "$WORK/dt2.csv" --set sim.dt=0.002
check "--dt 0.002 and --set sim.dt=0.002 give the same bytes" cmp -s "$WORK/dt1.csv" "$WORK/dt2.csv"
check_not "and differ from dt = 0.001" cmp -s "$WORK/dt1.csv" "$WORK/base.csv"
"$T" run "$S/hover.yaml" -q -o "$WORK/i1.csv" --integrator rk4
"$T" run "$S/hover.yaml" -q -o "$WORK/i2.csv" --set sim.integrator=rk4
check "--integrator rk4 and --set sim.integrator=rk4 give the same bytes" cmp -s "$WORK/i1.csv" "$WORK/i2.csv"
check "a later --set wins" bash -c "'$T' run '$S/hover.yaml' -q -o '$WORK/l.csv' --set sim.dt=0.005 --set sim.dt=0.002 && cmp -s '$WORK/l.csv' '$WORK/dt2.csv'"

# --- rejected: exit 2, a message naming the argument, no output file ------------------------------
reject() {  # NAME EXPECTED_MESSAGE ARGS...
  local name="$1" message="$2"; shift 2
  rm -f "$WORK/rejected.csv" "$WORK/rejected.yaml" "$WORK/rejected.json"
  expect_exit "$name: exit 2" 2 "$T" run "$S/paper_pitch18.yaml" -o "$WORK/rejected.csv" \
    --summary "$WORK/rejected.json" --dump-config "$WORK/rejected.yaml" "$@"
  expect_stderr "$name: message" "$message"
  if [[ -e "$WORK/rejected.csv" || -e "$WORK/rejected.yaml" || -e "$WORK/rejected.json" ]]; then
    bad "$name: nothing written" "an output file exists"
  else
    ok "$name: nothing written"
  fi
}
reject "unknown gain" "--set gains.kp_phii=3: gains.kp_phii: unknown key (did you mean 'kp_phi'? expected one of: kp_x" --set gains.kp_phii=3
reject "negative gain" "--set gains.kp_phi=-3: gains.kp_phi: must be >= 0 (got -3)" --set gains.kp_phi=-3
reject "not a number" "--set sim.dt=fast: sim.dt: expected a number, got 'fast'" --set sim.dt=fast
reject "wrong length" "--set initial.position=[0,0]: initial.position: expected 3 numbers, got 2" --set 'initial.position=[0,0]'
reject "unknown section" "--set foo.bar=1: foo: unknown key" --set foo.bar=1
reject "unknown vehicle key" "--set vehicle.masss=1: vehicle.masss: unknown key" --set vehicle.masss=1
reject "non-physical vehicle value" "--set vehicle.mass=0: vehicle.mass: must be > 0 (got 0)" --set vehicle.mass=0
reject "index out of range" "--set reference.waypoints[9].t=1: reference.waypoints: has 4 entries" --set 'reference.waypoints[9].t=1'
reject "path through a scalar" "--set sim.dt.x=1: sim.dt: is the value '0.001', not a map" --set sim.dt.x=1
reject "malformed value" "--set initial.position=[0,0: malformed value" --set 'initial.position=[0,0'
reject "no '='" "--set sim.dt: expected KEY=VALUE" --set sim.dt
reject "bad key path" "--set a..b=1: bad key path 'a..b'" --set a..b=1
reject "--integrator named" "--integrator rk5: sim.integrator: unknown integrator 'rk5'" --integrator rk5
reject "--dt named in a cross-check" "sim.duration: must be a whole number of steps of sim.dt" --dt 0.0007
expect_stderr "--dt named in a cross-check: names the argument" "(with --dt 0.0007)"
reject "cross-check between overridden values" "reference.waypoints[2].t: times must be strictly increasing (got 4 after 20) (with --set reference.waypoints[1].t=20)" --set 'reference.waypoints[1].t=20'
reject "unknown summary format" "--summary" --summary "$WORK/rejected.txt"

# --- --dump-config replays the run byte for byte -------------------------------------------------
overrides=(--set gains.kp_x=5 --set 'initial.position=[0.2,0,0]' --set vehicle.torque_coefficient=1.2e-7 --dt 0.002 --integrator rk4 --set output.every=7)
expect_exit "run with overrides and --dump-config" 0 "$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/a.csv" --dump-config "$WORK/effective.yaml" "${overrides[@]}"
check "effective config inlines the vehicle" grep -q '^  torque_coefficient: 1.2e-7' "$WORK/effective.yaml"
check "effective config inlines the gains" grep -q '^  kp_x: 5' "$WORK/effective.yaml"
check "effective config validates" "$T" validate "$WORK/effective.yaml" 2>/dev/null
cp "$WORK/effective.yaml" "$WORK/elsewhere.yaml"  # no file references left: runs from any directory
expect_exit "replay the effective config" 0 "$T" run "$WORK/elsewhere.yaml" -q -o "$WORK/b.csv"
check "replay gives the same CSV bytes" cmp "$WORK/a.csv" "$WORK/b.csv"
"$T" run "$S/paper_pitch18.yaml" -q -o "$WORK/plain.csv" --set output.every=7
check_not "and the overrides mattered" cmp -s "$WORK/a.csv" "$WORK/plain.csv"
"$T" run "$S/open_loop_climb.yaml" -q -o "$WORK/ol1.csv" --dump-config "$WORK/ol.yaml" --set 'open_loop[1].rotor_speeds=[630,630,630,630]'
"$T" run "$WORK/ol.yaml" -q -o "$WORK/ol2.csv"
check "open-loop replay gives the same CSV bytes" cmp "$WORK/ol1.csv" "$WORK/ol2.csv"

finish
