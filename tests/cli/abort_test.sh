#!/usr/bin/env bash
# Runs that must not succeed by mistake (docs/reliability.md, "Runs that never succeed by
# mistake") and the time grid's last row ("The time grid"), through the real binary:
#   abort_test.sh TILTSIM
# Each case asserts the exit code, the message, the CSV kept (its rows up to the failure, no row
# holding a value the run refuses), the summary's fields, and that no temporary is left.
set -uo pipefail
source "$(dirname "$0")/../support/lib.sh"
tiltsim=$(realpath "$1")
cd "$WORK" || fatal "no scratch directory"

# The value of summary field NAME in the JSON summary FILE (the text after "NAME": ).
field() { sed -n "s/^  \"$2\": \(.*\)$/\1/p" "$1" | sed 's/,$//'; }
# Column NAME of the CSV FILE, one value per line.
column() { awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == c) k = i; next } { print $k }' "$1"; }
last_t() { tail -1 "$1" | cut -d, -f1; }
no_temporaries() { ! compgen -G "$WORK/*.tmp.*" >/dev/null; }
# A scenario from a shipped one, its configuration paths made absolute.
shipped() { sed "s|\.\./configs/|$ROOT/configs/|" "$ROOT/scenarios/$1.yaml" >"$2"; }

# 1. A free fall from 20 m into the ground: 19.8 m/s at contact, far beyond the 3 m/s default.
cat >fall.yaml <<YAML
vehicle: $ROOT/configs/vehicle.yaml
sim: {dt: 0.001, duration: 3.0}
output: {every: 100}
initial: {position: [0.0, 0.0, 20.0]}
open_loop:
  - {t: 0.0, rotor_speeds: [0, 0, 0, 0], tilt_deg: [0, 0, 0, 0]}
YAML
expect_exit "fall: exit 1" 1 "$tiltsim" run fall.yaml -o fall.csv --summary fall.json
expect_stderr "fall: the impact named, with the last row written" \
  "run failed at t = 2.02 s: impact_speed = 19.816200000000475 exceeds sim.abort.max_impact_speed = 3; the rows up to t = 2 s are in fall.csv"
check "fall: the CSV kept, rows every 0.1 s up to t = 2" [ "$(last_t fall.csv)" = 2 -a "$(wc -l <fall.csv)" = 22 ]
check "fall: summary diverged at the impact" \
  [ "$(field fall.json diverged)" = true -a "$(field fall.json diverged_variable)" = '"impact_speed"' \
    -a "$(field fall.json diverged_limit)" = '"sim.abort.max_impact_speed"' -a "$(field fall.json impact_speed_m_s)" = 19.816200000000475 ]
check "fall: no temporary left" no_temporaries

# 2. The same fall with the limit raised: exit 0, the impact speed still reported.
expect_exit "fall, max_impact_speed 50: exit 0" 0 "$tiltsim" run fall.yaml -o fall50.csv --summary fall50.json \
  --set sim.abort.max_impact_speed=50 -q
check "fall, max_impact_speed 50: the whole run, impact speed in the summary" \
  [ "$(last_t fall50.csv)" = 3 -a "$(field fall50.json diverged)" = false -a "$(field fall50.json impact_speed_m_s)" = 19.816200000000475 ]

# 3. A hover that never touches the ground: impact speed null.
shipped hover hover.yaml
expect_exit "hover: exit 0" 0 "$tiltsim" run hover.yaml -o hover.csv --summary hover.json -q
check "hover: impact_speed_m_s null, diverged_limit null" \
  [ "$(field hover.json impact_speed_m_s)" = null -a "$(field hover.json diverged_limit)" = null ]

# 4. A huge tilt gain with real actuators: the commanded tilts overflow to +-inf in degrees while the
#    servos hold the applied ones at their limits (before: exit 0 with 7256 rows of inf).
shipped paper_pitch18_actuators act.yaml
expect_exit "huge tilt gain: exit 1" 1 "$tiltsim" run act.yaml -o act.csv --summary act.json --set gains.kp_theta_h=1e308 -q
expect_stderr "huge tilt gain: the command named" \
  "run failed at t = 1.128 s: tilt2_cmd_deg became non-finite (-inf); the rows up to t = 1.127 s are in act.csv"
check "huge tilt gain: no inf or nan in the CSV, rows up to t = 1.127" \
  [ "$(grep -c -e inf -e nan act.csv)" = 0 -a "$(last_t act.csv)" = 1.127 -a "$(wc -l <act.csv)" = 1129 ]
check "huge tilt gain: summary says non_finite" \
  [ "$(field act.json diverged_variable)" = '"tilt2_cmd_deg"' -a "$(field act.json diverged_limit)" = '"non_finite"' ]

# 5. A tilt damping gain of 100 turns the ideal tilts past 90 deg (before: exit 0 with 63,946 deg).
shipped roll_hover roll.yaml
expect_exit "tilt past 90 deg: exit 1" 1 "$tiltsim" run roll.yaml -o roll.csv --summary roll.csv.json --set gains.kd_phi_h=100 -q
expect_stderr "tilt past 90 deg: the tilt domain named" \
  "run failed at t = 1.013 s: tilt1_deg = 90.75051825571265 is outside the model's tilt domain (-90, 90) deg"
expect_stderr "tilt past 90 deg: the last row written (every 10) named" "the rows up to t = 1.01 s are in roll.csv"
check "tilt past 90 deg: every written tilt inside (-90, 90) deg, last row t = 1.01" \
  [ "$(awk -F, 'NR > 1 { for (i = 18; i <= 21; ++i) if ($i >= 90 || $i <= -90) n++ } END { print n + 0 }' roll.csv)" = 0 \
    -a "$(last_t roll.csv)" = 1.01 ]
check "tilt past 90 deg: summary says tilt_domain" [ "$(field roll.csv.json diverged_limit)" = '"tilt_domain"' ]

# 6. A runaway climb with the ground off: stopped at the default 100 m/s (before: z = 5e294 m, exit 0).
cat >climb.yaml <<YAML
vehicle: $ROOT/configs/vehicle.yaml
sim: {dt: 0.01, duration: 1000.0, ground: false}
output: {every: 100}
initial: {position: [0.0, 0.0, 1.0]}
open_loop:
  - {t: 0.0, rotor_speeds: [650, 650, 650, 650], tilt_deg: [0, 0, 0, 0]}
YAML
expect_exit "runaway climb: exit 1" 1 "$tiltsim" run climb.yaml -o climb.csv --summary climb.json -q
expect_stderr "runaway climb: the speed named" \
  "run failed at t = 105.15 s: speed = 100.00933333331905 exceeds sim.abort.max_speed = 100; the rows up to t = 105 s are in climb.csv"
check "runaway climb: rows up to t = 105, every vz below 100" \
  [ "$(last_t climb.csv)" = 105 -a "$(column climb.csv vz | awk '$1 >= 100' | wc -l)" = 0 ]
check "runaway climb: summary" [ "$(field climb.json diverged_limit)" = '"sim.abort.max_speed"' -a "$(field climb.json t_end_s)" = 105.14 ]

# 7. A finite but absurd state with the speed limit raised: the distance limit stops it.
expect_exit "runaway distance: exit 1" 1 "$tiltsim" run climb.yaml -o far.csv --summary far.json -q \
  --set 'initial.velocity=[0, 0, 1e290]' --set sim.abort.max_speed=1e300
expect_stderr "runaway distance: the distance named, after one step" \
  "run failed at t = 0.01 s: distance = 1.0000000000000001e+288 exceeds sim.abort.max_distance = 10000; the rows up to t = 0 s are in far.csv"
check "runaway distance: only the initial row" [ "$(wc -l <far.csv)" = 2 -a "$(last_t far.csv)" = 0 ]
check "runaway distance: summary" [ "$(field far.json diverged_variable)" = '"distance"' -a "$(field far.json steps)" = 0 ]

# 8. A failure before the first row: the CSV holds its header only, and the message says so.
expect_exit "failure at t = 0: exit 1" 1 "$tiltsim" run hover.yaml -o zero.csv -q \
  --set 'initial.position=[0, 0, 0.5]' --set gains.kp_z=1e308
expect_stderr "failure at t = 0: the command named, the file said to hold its header only" \
  "run failed at t = 0 s: w1_cmd became non-finite (inf); zero.csv holds the header only"
check "failure at t = 0: the CSV is its header" [ "$(wc -l <zero.csv)" = 1 -a "$(head -c 5 zero.csv)" = "t,x,y" ]

# 9. The last row at the duration: dt = 0.0003, 12 s (40000 steps; 40000 * 0.0003 = 11.999999999999998).
shipped hover grid.yaml
expect_exit "dt 0.0003: exit 0" 0 "$tiltsim" run grid.yaml -o grid.csv --summary grid.json -q \
  --set sim.dt=0.0003 --set sim.duration=12 --set output.every=1000
check "dt 0.0003: the last row at t = 12" [ "$(last_t grid.csv)" = 12 -a "$(field grid.json t_end_s)" = 12 ]
# k dt for k = 0, 1000, ..., 39000 (as the base build wrote them), then 12 instead of 11.999999999999998.
expected_t="0 0.3 0.6 0.8999999999999999 1.2 1.4999999999999998 1.7999999999999998 2.0999999999999996 2.4 \
2.6999999999999997 2.9999999999999996 3.3 3.5999999999999996 3.8999999999999995 4.199999999999999 4.5 4.8 5.1 \
5.3999999999999995 5.699999999999999 5.999999999999999 6.3 6.6 6.8999999999999995 7.199999999999999 \
7.499999999999999 7.799999999999999 8.1 8.399999999999999 8.7 9 9.299999999999999 9.6 9.899999999999999 10.2 \
10.499999999999998 10.799999999999999 11.1 11.399999999999999 11.7 12 "
check "dt 0.0003: every other row at k dt" [ "$(column grid.csv t | tr '\n' ' ')" = "$expected_t" ]

# 10. With every 100, a failure names the last row written, not the last state (t = 1.207 s).
shipped roll_hover every.yaml
expect_exit "every 100: exit 1" 1 "$tiltsim" run every.yaml -o every.csv -q --set output.every=100 --set gains.kd_phi_h=100
expect_stderr "every 100: the failure at 1.013 s names the last row, t = 1" \
  "run failed at t = 1.013 s: tilt1_deg = 90.75051825571265 is outside the model's tilt domain (-90, 90) deg (at 90 deg the thrust is horizontal); the rows up to t = 1 s are in every.csv"
check "every 100: the file's last row is at t = 1" [ "$(last_t every.csv)" = 1 -a "$(wc -l <every.csv)" = 12 ]

# 11. The CSV summary carries diverged_limit and impact_speed_m_s too.
expect_exit "csv summary: exit 1" 1 "$tiltsim" run fall.yaml -o fall2.csv --summary fall.summary.csv -q
check "csv summary: the two fields" \
  [ "$(column fall.summary.csv diverged_limit)" = sim.abort.max_impact_speed -a "$(column fall.summary.csv impact_speed_m_s)" = 19.816200000000475 ]
check "no temporary left by any run" no_temporaries

finish
