#!/usr/bin/env bash
# Command-line tests of the real tiltsim binary, run by CTest as
#   tests/cli/basics_test.sh <path-to-tiltsim>
# from the repository root. Each check prints "ok" or "FAIL"; the last line is "N passed, M failed"
# and the exit status is nonzero when anything failed (tests/support/lib.sh). All outputs go to its
# temporary directory $WORK.
set -u

if [ $# -ne 1 ]; then
  echo "usage: $0 <path-to-tiltsim>" >&2
  exit 2
fi
TILTSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source "$(dirname "$0")/../support/lib.sh"

HEADER='t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,x_ref,y_ref,z_ref,roll_ref_deg,pitch_ref_deg,yaw_ref_deg'
OPEN_LOOP_HEADER='t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg'

first_line_is() { [ "$(head -n 1 "$2")" = "$1" ]; }
line_count_is() { [ "$(wc -l <"$2")" -eq "$1" ]; }
no_temporaries_in() { [ -z "$(find "$1" -maxdepth 1 -name '*.tmp.*' -print -quit)" ]; }
in_dir() { (cd "$1" && shift && "$@"); }  # in_dir DIR COMMAND...: runs COMMAND in DIR

cd "$ROOT" || exit 2

# ---- help and version ----------------------------------------------------------------------
expect_exit "tiltsim --help exits 0" 0 "$TILTSIM" --help
check "tiltsim --help lists the subcommands" grep -q "validate" "$WORK/out"

expect_exit "tiltsim --version exits 0" 0 "$TILTSIM" --version
# The version's one source: project(tiltsim VERSION ...) in CMakeLists.txt.
VERSION=$(sed -n 's/^project(tiltsim VERSION \([0-9.]*\).*/\1/p' "$ROOT/CMakeLists.txt")
check "tiltsim --version prints 'tiltsim $VERSION' (CMakeLists.txt's project version)" \
  [ -n "$VERSION" ] && [ "$(cat "$WORK/out")" = "tiltsim $VERSION" ]

expect_exit "tiltsim run --help exits 0" 0 "$TILTSIM" run --help
check "tiltsim run --help documents -o and --dt" grep -q -e "--dt" "$WORK/out"

expect_exit "tiltsim validate --help exits 0" 0 "$TILTSIM" validate --help

# ---- examples in the help ------------------------------------------------------------------
# Every help ends with an "Examples:" (or "Example:") section of "  $ COMMAND LINE" lines. Each
# line is run by bash in a fresh directory holding copies of scenarios/ and configs/, with the
# tiltsim under test first on PATH, so that they run as written and write nothing into the tree.
mkdir "$WORK/bin" && ln -s "$TILTSIM" "$WORK/bin/tiltsim" || fatal "cannot link $WORK/bin/tiltsim"
help_examples() { sed -n '/^Examples\{0,1\}:$/,/^$/s/^  \$ //p' "$1"; }
run_example() { (cd "$1" && PATH="$WORK/bin:$PATH" bash -c "$2" </dev/null); }

check_examples() {  # check_examples [COMMAND]: the examples of `tiltsim [COMMAND] --help`
  local name="tiltsim${1:+ $1} --help" dir line
  expect_exit "$name exits 0" 0 "$TILTSIM" "$@" --help
  check "$name has an Examples section" grep -qE '^Examples?:$' "$WORK/out"
  dir=$(mktemp -d "$WORK/examples.XXXXXX") || fatal "mktemp -d"
  cp -R "$ROOT/scenarios" "$ROOT/configs" "$dir/" || fatal "cannot copy scenarios/ and configs/"
  help_examples "$WORK/out" >"$dir.lines"
  check "$name gives a tiltsim example" grep -q '^tiltsim ' "$dir.lines"
  while IFS= read -r line; do
    expect_exit "example of $name runs: $line" 0 run_example "$dir" "$line"
  done <"$dir.lines"
}

"$TILTSIM" --help >"$WORK/help.txt"
check "tiltsim --help gives two examples" [ "$(help_examples "$WORK/help.txt" | wc -l)" -eq 2 ]
# The top-level help lists each subcommand on one line and fits a 100-column terminal.
for cmd in run batch validate diff trim envelope schema; do
  check "tiltsim --help lists $cmd on one line" grep -qE "^  $cmd +[A-Z]" "$WORK/help.txt"
done
check "tiltsim --help fits in 100 columns" [ "$(awk 'length > 100' "$WORK/help.txt" | wc -l)" -eq 0 ]
check "the usage names the program tiltsim, not its path" \
  grep -q '^Usage: tiltsim \[OPTIONS\] SUBCOMMAND$' "$WORK/help.txt"
for cmd in "" run batch validate diff trim envelope schema; do
  check_examples $cmd
done
check "a run example's CSV landed in its own directory" \
  [ -n "$(find "$WORK" -path "$WORK/examples.*/run.csv" -print -quit)" ]

# ---- usage errors --------------------------------------------------------------------------
expect_exit "no subcommand exits 2" 2 "$TILTSIM"
expect_stderr "no subcommand: says a command is missing" "tiltsim: missing a command"
for cmd in run batch validate diff trim envelope schema; do
  expect_in "no subcommand: lists $cmd" "$WORK/err" "  $cmd  "
done
expect_stderr "no subcommand: gives the examples" "$ tiltsim run scenarios/paper_pitch18.yaml"
expect_stderr "no subcommand: points to a command's --help" "tiltsim COMMAND --help"
check "no subcommand: nothing on stdout" [ ! -s "$WORK/out" ]
for cmd in run batch validate diff trim envelope schema; do
  expect_exit "tiltsim $cmd without arguments exits 2" 2 "$TILTSIM" "$cmd"
  expect_stderr "tiltsim $cmd without arguments: its usage" "Usage: tiltsim $cmd [OPTIONS]"
  expect_stderr "tiltsim $cmd without arguments: an example" "$ tiltsim $cmd "
  expect_stderr "tiltsim $cmd without arguments: points to its --help" "Run 'tiltsim $cmd --help'"
done
check "tiltsim run without arguments: nothing on stdout" [ ! -s "$WORK/out" ]
expect_exit "run -q without a scenario exits 2" 2 "$TILTSIM" run -q
expect_stderr "run -q without a scenario names what is missing" "scenario is required"
expect_exit "an unknown subcommand exits 2" 2 "$TILTSIM" fly scenarios/hover.yaml
expect_exit "run without a scenario exits 2" 2 "$TILTSIM" run
expect_exit "validate without files exits 2" 2 "$TILTSIM" validate
expect_exit "--integrator without a value exits 2" 2 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/x.csv" --integrator
expect_exit "an unknown option exits 2" 2 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/x.csv" --frobnicate
expect_no_file "no output after a usage error" "$WORK/x.csv"

# ---- a normal run --------------------------------------------------------------------------
expect_exit "run scenarios/hover.yaml -o FILE exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/hover.csv"
check "the CSV's first line is the pinned header" first_line_is "$HEADER" "$WORK/hover.csv"
# 5 s in steps of 1 ms, every 10th: t = 0, 0.01, ..., 5 -> 501 rows plus the header.
check "the CSV has 501 rows" line_count_is 502 "$WORK/hover.csv"
check "the second row is at t = 0" [ "$(sed -n 2p "$WORK/hover.csv" | cut -d, -f1)" = "0" ]
check "the last row is at t = 5" [ "$(tail -n 1 "$WORK/hover.csv" | cut -d, -f1)" = "5" ]
check "every row has 27 fields" \
  [ "$(awk -F, 'NF != 27' "$WORK/hover.csv" | wc -l)" -eq 0 ]
expect_stderr "the summary on stderr gives the final position error" "final position error"
check "no temporary file is left beside the output" no_temporaries_in "$WORK"

expect_exit "run -o - exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o -
check "-o - writes the CSV to stdout, byte for byte as to a file" cmp -s "$WORK/out" "$WORK/hover.csv"
expect_stderr "-o - keeps the summary on stderr" "final position error"

mkdir "$WORK/cwd"
expect_exit "run without -o exits 0" 0 in_dir "$WORK/cwd" "$TILTSIM" run "$ROOT/scenarios/hover.yaml"
check "without -o the CSV is <scenario name>.csv in the current directory" \
  cmp -s "$WORK/cwd/hover.csv" "$WORK/hover.csv"

expect_exit "an open-loop run exits 0" 0 "$TILTSIM" run scenarios/open_loop_climb.yaml -o "$WORK/climb.csv"
check "an open-loop CSV has only the pinned columns" first_line_is "$OPEN_LOOP_HEADER" "$WORK/climb.csv"

# ---- determinism ---------------------------------------------------------------------------
expect_exit "the paper scenario runs" 0 "$TILTSIM" run scenarios/paper_pitch18.yaml -o "$WORK/paper_a.csv"
run_capture "$TILTSIM" run scenarios/paper_pitch18.yaml -o "$WORK/paper_b.csv"
check "the same inputs give byte-identical CSV twice" cmp -s "$WORK/paper_a.csv" "$WORK/paper_b.csv"
check "the paper run has 12001 rows" line_count_is 12002 "$WORK/paper_a.csv"

# ---- overrides -----------------------------------------------------------------------------
expect_exit "--integrator rk4 exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/rk4.csv" --integrator rk4
check "--integrator rk4 writes the same grid" line_count_is 502 "$WORK/rk4.csv"
run_capture "$TILTSIM" run scenarios/paper_pitch18.yaml -o "$WORK/paper_rk4.csv" --integrator rk4
check "--integrator rk4 changes the result" eval '! cmp -s "$WORK/paper_rk4.csv" "$WORK/paper_a.csv"'

expect_exit "--dt 0.002 exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/dt.csv" --dt 0.002
# 2500 steps, every 10th: 251 rows; the step shows in the time column.
check "--dt 0.002 gives 251 rows" line_count_is 252 "$WORK/dt.csv"
check "--dt 0.002: the second row is at t = 0.02" [ "$(sed -n 3p "$WORK/dt.csv" | cut -d, -f1)" = "0.02" ]

expect_exit "--seed 7 exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/seed_opt.csv" --seed 7 --dump-config "$WORK/seed_opt.yaml"
expect_exit "--set seed=7 exits 0" 0 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/seed_set.csv" --set seed=7 --dump-config "$WORK/seed_set.yaml"
check "--seed 7 dumps seed: 7" grep -qx "seed: 7" "$WORK/seed_opt.yaml"
check "--seed 7 and --set seed=7 give the same configuration" cmp -s <(grep -v "^#" "$WORK/seed_opt.yaml") <(grep -v "^#" "$WORK/seed_set.yaml")
check "--seed 7 and --set seed=7 give the same CSV" cmp -s "$WORK/seed_opt.csv" "$WORK/seed_set.csv"

expect_exit "--dt 0.0007 (duration not a whole number of steps) exits 2" 2 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/dt_bad.csv" --dt 0.0007
expect_stderr "--dt 0.0007 names the option" "--dt"
expect_no_file "--dt 0.0007 writes no output" "$WORK/dt_bad.csv"

expect_exit "--dt -1 exits 2" 2 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/dt_neg.csv" --dt -1

expect_exit "--integrator rk45 exits 2" 2 "$TILTSIM" run scenarios/hover.yaml -o "$WORK/int_bad.csv" --integrator rk45
expect_no_file "--integrator rk45 writes no output" "$WORK/int_bad.csv"

# ---- bad input -----------------------------------------------------------------------------
cat >"$WORK/bad.yaml" <<EOF
vehicle: $ROOT/configs/vehicle.yaml
gains: $ROOT/configs/gains.yaml
sim: {dt: 0.001, duration: 1.0, integratr: rk4}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
EOF
expect_exit "a bad scenario exits 2" 2 "$TILTSIM" run "$WORK/bad.yaml" -o "$WORK/bad_out.csv"
check "the message has the form file:line:col: key.path:" grep -qE -- \
  '^tiltsim: error: [^:]+:[0-9]+:[0-9]+: [A-Za-z_][A-Za-z0-9_.]*(\[[0-9]+\])*[A-Za-z0-9_.]*: ' "$WORK/err"
expect_stderr "the message locates the unknown key exactly" \
  "$WORK/bad.yaml:3:33: sim.integratr: unknown key"
expect_no_file "a bad scenario writes no output file" "$WORK/bad_out.csv"
check "a bad scenario leaves no temporary file" no_temporaries_in "$WORK"

mkdir "$WORK/cwd_bad"
expect_exit "a bad scenario without -o exits 2" 2 in_dir "$WORK/cwd_bad" "$TILTSIM" run "$WORK/bad.yaml"
expect_no_file "a bad scenario without -o writes no <name>.csv" "$WORK/cwd_bad/bad.csv"

expect_exit "a missing scenario file exits 2" 2 "$TILTSIM" run "$WORK/does_not_exist.yaml" -o "$WORK/none.csv"
expect_stderr "a missing scenario file is named" "$WORK/does_not_exist.yaml: cannot read"

# ---- validate ------------------------------------------------------------------------------
expect_exit "validate on every shipped file exits 0" 0 "$TILTSIM" validate configs/vehicle.yaml configs/gains.yaml \
  scenarios/paper_pitch18.yaml scenarios/hover.yaml scenarios/roll_hover.yaml scenarios/open_loop_climb.yaml \
  configs/gains_full_pose.yaml scenarios/fullpose_paper_pitch18.yaml scenarios/fullpose_hover_30_30.yaml
expect_stderr "validate reports each file's kind" "configs/gains.yaml: ok (gains)"
expect_stderr "validate tells full-pose gains apart" "configs/gains_full_pose.yaml: ok (gains_full_pose)"

expect_exit "validate with one bad file exits 2" 2 "$TILTSIM" validate scenarios/hover.yaml "$WORK/bad.yaml"
expect_stderr "validate still reports the good file" "scenarios/hover.yaml: ok (scenario)"
expect_stderr "validate locates the bad file's error" "$WORK/bad.yaml:3:33: sim.integratr: unknown key"

printf 'mass: -0.5\ngravity: 9.81\n' >"$WORK/bad_vehicle.yaml"
expect_exit "validate on a bad vehicle file exits 2" 2 "$TILTSIM" validate "$WORK/bad_vehicle.yaml"
expect_stderr "the bad vehicle value is named with its value" \
  "$WORK/bad_vehicle.yaml:1:7: vehicle.mass: must be > 0 (got -0.5)"

# ---- a failing run -------------------------------------------------------------------------
# Rotor speeds of 1e200 rad/s from t = 0.5 s: the thrust overflows and the state turns
# non-finite in the first step after t = 0.5 s.
cat >"$WORK/blowup.yaml" <<EOF
vehicle: $ROOT/configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
initial: {position: [0, 0, 1]}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
  - {t: 0.5, rotor_speeds: [1e200, 1e200, 1e200, 1e200], tilt_deg: [0, 0, 0, 0]}
EOF
expect_exit "a run that turns non-finite exits 1" 1 "$TILTSIM" run "$WORK/blowup.yaml" -o "$WORK/blowup.csv"
expect_stderr "the failure names t and the variable" "run failed at t = 0.501 s: vx became non-finite"
check "the rows before the failure are kept" line_count_is 502 "$WORK/blowup.csv"
check "the last kept row is at t = 0.5" [ "$(tail -n 1 "$WORK/blowup.csv" | cut -d, -f1)" = "0.5" ]
check "the kept rows are finite" [ "$(grep -c -i -E 'nan|inf' "$WORK/blowup.csv")" -eq 0 ]

finish
