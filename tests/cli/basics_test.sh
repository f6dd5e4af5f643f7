#!/usr/bin/env bash
# Command-line tests of the real tiltsim binary, run by CTest as
#   tests/cli/basics_test.sh <path-to-tiltsim>
# from the repository root. Each check prints "ok" or "FAIL"; the last line is "N passed, M failed"
# and the exit status is nonzero when anything failed. All outputs go to a scratch directory.
set -u

if [ $# -ne 1 ]; then
  echo "usage: $0 <path-to-tiltsim>" >&2
  exit 2
fi
TILTSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/tiltsim_cli.XXXXXX")
trap 'rm -rf "$T"' EXIT

HEADER='t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,x_ref,y_ref,z_ref,roll_ref_deg,pitch_ref_deg,yaw_ref_deg'
OPEN_LOOP_HEADER='t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg'

passed=0
failed=0

pass() {
  passed=$((passed + 1))
  echo "ok   - $1"
}

fail() {
  failed=$((failed + 1))
  echo "FAIL - $1"
  if [ $# -gt 1 ]; then printf '       %s\n' "$2"; fi
}

# Runs tiltsim in the current directory: stdout to $T/out, stderr to $T/err, status in RC.
run_cli() {
  "$TILTSIM" "$@" >"$T/out" 2>"$T/err"
  RC=$?
}

expect_rc() {  # expect_rc WANT DESCRIPTION
  if [ "$RC" -eq "$1" ]; then
    pass "$2"
  else
    fail "$2" "exit $RC, expected $1; stderr: $(head -c 400 "$T/err")"
  fi
}

expect_true() {  # expect_true DESCRIPTION COMMAND...
  local desc=$1
  shift
  if "$@" 2>/dev/null; then pass "$desc"; else fail "$desc" "check failed: $*"; fi
}

stderr_has() { grep -q -F -- "$1" "$T/err"; }
stderr_matches() { grep -q -E -- "$1" "$T/err"; }
first_line_is() { [ "$(head -n 1 "$2")" = "$1" ]; }
line_count_is() { [ "$(wc -l <"$2")" -eq "$1" ]; }
absent() { [ ! -e "$1" ]; }
no_temporaries_in() { [ -z "$(find "$1" -maxdepth 1 -name '*.tmp.*' -print -quit)" ]; }

cd "$ROOT" || exit 2

# ---- help and version ----------------------------------------------------------------------
run_cli --help
expect_rc 0 "tiltsim --help exits 0"
expect_true "tiltsim --help lists the subcommands" grep -q "validate" "$T/out"

run_cli --version
expect_rc 0 "tiltsim --version exits 0"
expect_true "tiltsim --version prints 'tiltsim 0.1.0'" [ "$(cat "$T/out")" = "tiltsim 0.1.0" ]

run_cli run --help
expect_rc 0 "tiltsim run --help exits 0"
expect_true "tiltsim run --help documents -o and --dt" grep -q -e "--dt" "$T/out"

run_cli validate --help
expect_rc 0 "tiltsim validate --help exits 0"

# ---- usage errors --------------------------------------------------------------------------
run_cli
expect_rc 2 "no subcommand exits 2"
run_cli fly scenarios/hover.yaml
expect_rc 2 "an unknown subcommand exits 2"
run_cli run
expect_rc 2 "run without a scenario exits 2"
run_cli validate
expect_rc 2 "validate without files exits 2"
run_cli run scenarios/hover.yaml -o "$T/x.csv" --integrator
expect_rc 2 "--integrator without a value exits 2"
run_cli run scenarios/hover.yaml -o "$T/x.csv" --frobnicate
expect_rc 2 "an unknown option exits 2"
expect_true "no output after a usage error" absent "$T/x.csv"

# ---- a normal run --------------------------------------------------------------------------
run_cli run scenarios/hover.yaml -o "$T/hover.csv"
expect_rc 0 "run scenarios/hover.yaml -o FILE exits 0"
expect_true "the CSV's first line is the pinned header" first_line_is "$HEADER" "$T/hover.csv"
# 5 s in steps of 1 ms, every 10th: t = 0, 0.01, ..., 5 -> 501 rows plus the header.
expect_true "the CSV has 501 rows" line_count_is 502 "$T/hover.csv"
expect_true "the second row is at t = 0" [ "$(sed -n 2p "$T/hover.csv" | cut -d, -f1)" = "0" ]
expect_true "the last row is at t = 5" [ "$(tail -n 1 "$T/hover.csv" | cut -d, -f1)" = "5" ]
expect_true "every row has 27 fields" \
  [ "$(awk -F, 'NF != 27' "$T/hover.csv" | wc -l)" -eq 0 ]
expect_true "the summary on stderr gives the final position error" stderr_has "final position error"
expect_true "no temporary file is left beside the output" no_temporaries_in "$T"

run_cli run scenarios/hover.yaml -o -
expect_rc 0 "run -o - exits 0"
expect_true "-o - writes the CSV to stdout, byte for byte as to a file" cmp -s "$T/out" "$T/hover.csv"
expect_true "-o - keeps the summary on stderr" stderr_has "final position error"

mkdir "$T/cwd"
(cd "$T/cwd" && "$TILTSIM" run "$ROOT/scenarios/hover.yaml" >/dev/null 2>&1)
RC=$?
expect_rc 0 "run without -o exits 0"
expect_true "without -o the CSV is <scenario name>.csv in the current directory" \
  cmp -s "$T/cwd/hover.csv" "$T/hover.csv"

run_cli run scenarios/open_loop_climb.yaml -o "$T/climb.csv"
expect_rc 0 "an open-loop run exits 0"
expect_true "an open-loop CSV has only the pinned columns" first_line_is "$OPEN_LOOP_HEADER" "$T/climb.csv"

# ---- determinism ---------------------------------------------------------------------------
run_cli run scenarios/paper_pitch18.yaml -o "$T/paper_a.csv"
expect_rc 0 "the paper scenario runs"
run_cli run scenarios/paper_pitch18.yaml -o "$T/paper_b.csv"
expect_true "the same inputs give byte-identical CSV twice" cmp -s "$T/paper_a.csv" "$T/paper_b.csv"
expect_true "the paper run has 12001 rows" line_count_is 12002 "$T/paper_a.csv"

# ---- overrides -----------------------------------------------------------------------------
run_cli run scenarios/hover.yaml -o "$T/rk4.csv" --integrator rk4
expect_rc 0 "--integrator rk4 exits 0"
expect_true "--integrator rk4 writes the same grid" line_count_is 502 "$T/rk4.csv"
run_cli run scenarios/paper_pitch18.yaml -o "$T/paper_rk4.csv" --integrator rk4
expect_true "--integrator rk4 changes the result" eval '! cmp -s "$T/paper_rk4.csv" "$T/paper_a.csv"'

run_cli run scenarios/hover.yaml -o "$T/dt.csv" --dt 0.002
expect_rc 0 "--dt 0.002 exits 0"
# 2500 steps, every 10th: 251 rows; the step shows in the time column.
expect_true "--dt 0.002 gives 251 rows" line_count_is 252 "$T/dt.csv"
expect_true "--dt 0.002: the second row is at t = 0.02" [ "$(sed -n 3p "$T/dt.csv" | cut -d, -f1)" = "0.02" ]

run_cli run scenarios/hover.yaml -o "$T/dt_bad.csv" --dt 0.0007
expect_rc 2 "--dt 0.0007 (duration not a whole number of steps) exits 2"
expect_true "--dt 0.0007 names the option" stderr_has "--dt"
expect_true "--dt 0.0007 writes no output" absent "$T/dt_bad.csv"

run_cli run scenarios/hover.yaml -o "$T/dt_neg.csv" --dt -1
expect_rc 2 "--dt -1 exits 2"

run_cli run scenarios/hover.yaml -o "$T/int_bad.csv" --integrator rk45
expect_rc 2 "--integrator rk45 exits 2"
expect_true "--integrator rk45 writes no output" absent "$T/int_bad.csv"

# ---- bad input -----------------------------------------------------------------------------
cat >"$T/bad.yaml" <<EOF
vehicle: $ROOT/configs/vehicle.yaml
gains: $ROOT/configs/gains.yaml
sim: {dt: 0.001, duration: 1.0, integratr: rk4}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
EOF
run_cli run "$T/bad.yaml" -o "$T/bad_out.csv"
expect_rc 2 "a bad scenario exits 2"
expect_true "the message has the form file:line:col: key.path:" \
  stderr_matches '^tiltsim: error: [^:]+:[0-9]+:[0-9]+: [A-Za-z_][A-Za-z0-9_.]*(\[[0-9]+\])*[A-Za-z0-9_.]*: '
expect_true "the message locates the unknown key exactly" \
  stderr_has "$T/bad.yaml:3:33: sim.integratr: unknown key"
expect_true "a bad scenario writes no output file" absent "$T/bad_out.csv"
expect_true "a bad scenario leaves no temporary file" no_temporaries_in "$T"

mkdir "$T/cwd_bad"
(cd "$T/cwd_bad" && "$TILTSIM" run "$T/bad.yaml" >/dev/null 2>&1)
RC=$?
expect_rc 2 "a bad scenario without -o exits 2"
expect_true "a bad scenario without -o writes no <name>.csv" absent "$T/cwd_bad/bad.csv"

run_cli run "$T/does_not_exist.yaml" -o "$T/none.csv"
expect_rc 2 "a missing scenario file exits 2"
expect_true "a missing scenario file is named" stderr_has "$T/does_not_exist.yaml: cannot read"

# ---- validate ------------------------------------------------------------------------------
run_cli validate configs/vehicle.yaml configs/gains.yaml scenarios/paper_pitch18.yaml \
  scenarios/hover.yaml scenarios/roll_hover.yaml scenarios/open_loop_climb.yaml
expect_rc 0 "validate on every shipped file exits 0"
expect_true "validate reports each file's kind" stderr_has "configs/gains.yaml: ok (gains)"

run_cli validate scenarios/hover.yaml "$T/bad.yaml"
expect_rc 2 "validate with one bad file exits 2"
expect_true "validate still reports the good file" stderr_has "scenarios/hover.yaml: ok (scenario)"
expect_true "validate locates the bad file's error" stderr_has "$T/bad.yaml:3:33: sim.integratr: unknown key"

printf 'mass: -0.5\ngravity: 9.81\n' >"$T/bad_vehicle.yaml"
run_cli validate "$T/bad_vehicle.yaml"
expect_rc 2 "validate on a bad vehicle file exits 2"
expect_true "the bad vehicle value is named with its value" \
  stderr_has "$T/bad_vehicle.yaml:1:7: vehicle.mass: must be > 0 (got -0.5)"

# ---- a failing run -------------------------------------------------------------------------
# Rotor speeds of 1e200 rad/s from t = 0.5 s: the thrust overflows and the state turns
# non-finite in the first step after t = 0.5 s.
cat >"$T/blowup.yaml" <<EOF
vehicle: $ROOT/configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
initial: {position: [0, 0, 1]}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
  - {t: 0.5, rotor_speeds: [1e200, 1e200, 1e200, 1e200], tilt_deg: [0, 0, 0, 0]}
EOF
run_cli run "$T/blowup.yaml" -o "$T/blowup.csv"
expect_rc 1 "a run that turns non-finite exits 1"
expect_true "the failure names t and the variable" stderr_has "run failed at t = 0.501 s: vx became non-finite"
expect_true "the rows before the failure are kept" line_count_is 502 "$T/blowup.csv"
expect_true "the last kept row is at t = 0.5" [ "$(tail -n 1 "$T/blowup.csv" | cut -d, -f1)" = "0.5" ]
expect_true "the kept rows are finite" [ "$(grep -c -i -E 'nan|inf' "$T/blowup.csv")" -eq 0 ]

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
