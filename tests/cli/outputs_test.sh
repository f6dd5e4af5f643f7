#!/usr/bin/env bash
# Output files (docs/reliability.md, "Output files"): outputs checked against each other and the
# run's inputs before anything runs; symbolic links written through; unpredictable, exclusive
# temporaries beside the real target; modes kept; the process's own descriptors, devices and pipes
# written directly; read-only files and directories refused with the right words; `ulimit -f` and
# every catchable signal leaving no temporary. Each case asserts the exit status, the message and
# the state of every file involved afterwards.
#   tests/cli/outputs_test.sh TILTSIM
set -uo pipefail
set -m  # job control: background runs get their own process group and default SIGINT handling
T=$(realpath "$1")
source "$(dirname "$0")/../support/lib.sh"

cd "$WORK" || fatal "no scratch directory"
mkdir -p in/configs && cp "$ROOT/configs/vehicle.yaml" "$ROOT/configs/gains.yaml" in/configs/
sed -e 's|\.\./configs/|configs/|' "$ROOT/scenarios/hover.yaml" >in/hover.yaml
cp -r in pristine  # the inputs as they must stay
S=in/hover.yaml
"$T" run "$S" -q -o reference.csv 2>err || fatal "the reference run failed: $(cat err)"

# No temporary (.tiltsim-*, or the older NAME.tmp.*) in any DIR given.
no_temps() {
  local d
  for d in "$@"; do
    [[ -z $(find "$d" -maxdepth 1 \( -name '.tiltsim-*' -o -name '*.tmp.*' \) -print -quit) ]] || return 1
  done
}
inputs_unchanged() { diff -r in pristine >/dev/null; }
mode() { stat -c %a "$1"; }
# Runs as a user would where file permissions matter (root without CAP_DAC_OVERRIDE).
unprivileged=()
if [[ $(id -u) -eq 0 ]]; then
  unprivileged=(setpriv --bounding-set=-dac_override,-dac_read_search --)
  "${unprivileged[@]}" true || fatal "setpriv cannot drop CAP_DAC_OVERRIDE (needed as root)"
fi

# ---- outputs against each other and against the inputs (exit 2, nothing written) ----------
expect_exit "-o a.csv --summary a.csv: exit 2" 2 "$T" run "$S" -o a.csv --summary a.csv
expect_stderr "the clash names both" "error: -o a.csv and --summary a.csv are the same file ($WORK/a.csv): each output needs its own"
expect_no_file "no a.csv" a.csv
check "no temporary" no_temps .

expect_exit "-o a.csv --summary ./sub/../a.csv: exit 2" 2 "$T" run "$S" -o a.csv --summary ./in/../a.csv
expect_stderr "another spelling is the same file" "-o a.csv and --summary ./in/../a.csv are the same file"
expect_no_file "still no a.csv" a.csv

echo "previous" >old.csv && ln old.csv hard.csv
expect_exit "an output and a hard link of it: exit 2" 2 "$T" run "$S" -o old.csv --dump-config hard.csv
expect_stderr "the hard link is the same file" "-o old.csv and --dump-config hard.csv are the same file"
check "old.csv unchanged" test "$(cat old.csv)" = previous
rm -f hard.csv

expect_exit "-o the scenario itself: exit 2" 2 "$T" run "$S" -o in/hover.yaml
expect_stderr "names the scenario" "error: -o in/hover.yaml would overwrite the scenario in/hover.yaml ($WORK/in/hover.yaml)"
check "the scenario unchanged" cmp in/hover.yaml pristine/hover.yaml

ln -s in/configs/vehicle.yaml vlink.yaml
expect_exit "-o a link to the vehicle file: exit 2" 2 "$T" run "$S" -o vlink.yaml
expect_stderr "names the vehicle file" "-o vlink.yaml would overwrite the input file in/configs/vehicle.yaml"
check "the vehicle file unchanged, the link a link" test -L vlink.yaml -a "$(cmp in/configs/vehicle.yaml pristine/configs/vehicle.yaml && echo same)" = same

expect_exit "--dump-config the gains file: exit 2" 2 "$T" run "$S" -o d.csv --dump-config in/configs/gains.yaml
expect_stderr "names the gains file" "--dump-config in/configs/gains.yaml would overwrite the input file in/configs/gains.yaml"
expect_no_file "no CSV written either" d.csv

expect_exit "--summary a vehicle set by --set: exit 2" 2 "$T" run "$S" -o s.csv --set vehicle=configs/vehicle.yaml --summary in/configs/vehicle.yaml
expect_stderr "an overridden input is an input too" "--summary in/configs/vehicle.yaml would overwrite the input file"
check "inputs unchanged" inputs_unchanged

expect_exit "stdout appended to the scenario: exit 2" 2 bash -c "'$T' run '$S' -o - >>'$S'"
check "the scenario unchanged (nothing appended)" cmp in/hover.yaml pristine/hover.yaml

expect_exit "envelope -o the vehicle file: exit 2" 2 "$T" envelope in/configs/vehicle.yaml --step-deg 30 -o in/configs/vehicle.yaml
expect_stderr "envelope names its input" "-o in/configs/vehicle.yaml would overwrite the input in/configs/vehicle.yaml"
check "inputs unchanged after all clashes" inputs_unchanged

# ---- symbolic links -------------------------------------------------------------------------
mkdir -p elsewhere && echo "old" >elsewhere/target.csv && chmod 640 elsewhere/target.csv
ln -s elsewhere/target.csv link.csv
expect_exit "-o a symbolic link: exit 0" 0 "$T" run "$S" -q -o link.csv
check "the link is still a link to the target" test -L link.csv -a "$(readlink link.csv)" = elsewhere/target.csv
check "the target holds the new CSV" cmp elsewhere/target.csv reference.csv
check "the target's mode kept (640)" test "$(mode elsewhere/target.csv)" = 640
check "no temporary beside the link or the target" no_temps . elsewhere

ln -s nowhere.csv dangling.csv
expect_exit "-o a dangling link: exit 2" 2 "$T" run "$S" -o dangling.csv
expect_stderr "dangling link refused" "dangling.csv: cannot open for writing: a symbolic link to nowhere.csv, which does not exist"
check "the link left dangling" test -L dangling.csv -a ! -e dangling.csv
expect_no_file "its target not created" nowhere.csv

ln -s /dev/null null_link
expect_exit "-o a link to /dev/null: exit 0" 0 "$T" run "$S" -q -o null_link
check "the link still points at the null device" test -L null_link -a -c null_link

# A link another user planted in a sticky world-writable directory (as in /tmp) is not followed,
# whatever fs.protected_symlinks says (making a link of another user's needs root: chown -h).
mkdir -m 1777 shared && echo "victim" >shared_victim.txt
ln -s ../shared_victim.txt shared/out.csv
if [[ $(id -u) -eq 0 ]] && chown -h 65534:65534 shared/out.csv; then
  expect_exit "-o another user's link in a sticky directory: exit 2" 2 "$T" run "$S" -o shared/out.csv
  expect_stderr "the planted link refused" "shared/out.csv: cannot open for writing: a symbolic link owned by another user in a shared (sticky, world-writable) directory"
  check "the planted link's target untouched" test "$(cat shared_victim.txt)" = victim
  check "the link still a link, no temporary" test -L shared/out.csv
  check "no temporary in the shared directory" no_temps shared .
else
  # Not root: the caller's own link in the sticky directory is followed (the other half of the rule).
  expect_exit "-o one's own link in a sticky directory: exit 0" 0 "$T" run "$S" -q -o shared/out.csv
  check "one's own link written through" cmp shared_victim.txt reference.csv
fi

# A link planted at the names a temporary used to have (OUT.tmp.PID, PID known because exec keeps
# it) cannot redirect the output; the temporary's name is not predictable.
echo "victim" >victim.txt
expect_exit "-o beside planted links: exit 0" 0 bash -c "ln -s victim.txt planted.csv.tmp.\$\$; ln -s victim.txt .tiltsim-\$\$; exec '$T' run '$S' -q -o planted.csv"
check "the victim untouched" test "$(cat victim.txt)" = victim
check "planted.csv holds the CSV" cmp planted.csv reference.csv
check "the planted links are still links" bash -c 'for l in planted.csv.tmp.* .tiltsim-*; do [[ -L $l ]] || exit 1; done'
rm -f planted.csv.tmp.* .tiltsim-*

# ---- names and modes ------------------------------------------------------------------------
name254=$(printf 'n%.0s' $(seq 250)).csv
name255=$(printf 'm%.0s' $(seq 251)).csv
expect_exit "a 254-byte name: exit 0" 0 "$T" run "$S" -q -o "$name254"
check "the 254-byte name holds the CSV" cmp "$name254" reference.csv
expect_exit "a 255-byte name: exit 0" 0 "$T" run "$S" -q -o "$name255"
check "the 255-byte name holds the CSV" cmp "$name255" reference.csv
check "no temporary after long names" no_temps .

echo "old" >kept.csv && chmod 644 kept.csv
expect_exit "umask 077, existing 644: exit 0" 0 bash -c "umask 077; exec '$T' run '$S' -q -o kept.csv"
check "644 stays 644 (got $(mode kept.csv))" test "$(mode kept.csv)" = 644
check "kept.csv replaced by the CSV" cmp kept.csv reference.csv
expect_exit "umask 077, a new file: exit 0" 0 bash -c "umask 077; exec '$T' run '$S' -q -o new077.csv"
check "a new file under umask 077 is 600 (got $(mode new077.csv))" test "$(mode new077.csv)" = 600
expect_exit "umask 022, a new file: exit 0" 0 bash -c "umask 022; exec '$T' run '$S' -q -o new022.csv"
check "a new file under umask 022 is 644 (got $(mode new022.csv))" test "$(mode new022.csv)" = 644

echo "read-only" >ro.csv && chmod 444 ro.csv
expect_exit "a read-only file: exit 2" 2 "${unprivileged[@]}" "$T" run "$S" -o ro.csv
expect_stderr "says the file is read-only" "ro.csv: cannot open for writing: Permission denied: the file is read-only"
check "ro.csv unchanged, still 444" test "$(cat ro.csv)" = read-only -a "$(mode ro.csv)" = 444

mkdir rodir && echo "inside" >rodir/out.csv && chmod 555 rodir
expect_exit "a read-only directory: exit 2" 2 "${unprivileged[@]}" "$T" run "$S" -o rodir/out.csv
expect_stderr "says the directory is not writable" "rodir/out.csv: cannot open for writing: Permission denied: the directory $WORK/rodir is not writable"
check "rodir/out.csv unchanged, no temporary" test "$(cat rodir/out.csv)" = inside
check "no temporary in rodir" no_temps rodir
expect_exit "a new file in a read-only directory: exit 2" 2 "${unprivileged[@]}" "$T" run "$S" -o rodir/new.csv
expect_stderr "the same words for a new file" "rodir/new.csv: cannot open for writing: Permission denied: the directory $WORK/rodir is not writable"
expect_no_file "rodir/new.csv not created" rodir/new.csv
chmod 755 rodir

# ---- the process's own descriptors, devices, pipes ------------------------------------------
mkdir std && before=$(ls -A std)
expect_exit "-o /dev/stdout > FILE: exit 0" 0 bash -c "cd std && exec '$T' run '../$S' -q -o /dev/stdout >got.csv"
check "FILE holds the CSV" cmp std/got.csv reference.csv
check "nothing else created beside FILE" test "$(ls -A std)" = "got.csv"
check "/dev/stdout is still a link (read, never written)" test -L /dev/stdout
echo "first line" >std/app.csv
expect_exit "-o /dev/stdout >> FILE: exit 0" 0 bash -c "exec '$T' run '$S' -q -o /dev/stdout >>std/app.csv"
check ">> appends (the descriptor is duplicated, not reopened)" cmp <(echo "first line"; cat reference.csv) std/app.csv
expect_exit "-o /dev/fd/3 3>FILE: exit 0" 0 bash -c "exec '$T' run '$S' -q -o /dev/fd/3 3>std/fd3.csv"
check "descriptor 3's file holds the CSV" cmp std/fd3.csv reference.csv
check "no temporary beside the redirected files" no_temps std

expect_exit "-o /dev/null --dump-config /dev/null: exit 0 (a device may be shared)" 0 "$T" run "$S" -q -o /dev/null --dump-config /dev/null
check "/dev/null still a character device" test -c /dev/null

mkfifo pipe.csv
cat pipe.csv >from_pipe.csv &
reader=$!
expect_exit "-o a named pipe: exit 0" 0 timeout 30 "$T" run "$S" -q -o pipe.csv
wait "$reader"
check "the reader got the CSV" cmp from_pipe.csv reference.csv
check "the pipe is still a pipe" test -p pipe.csv

# ---- a file size limit ------------------------------------------------------------------------
echo "previous" >big.csv
expect_exit "ulimit -f 10: exit 1" 1 bash -c "ulimit -f 10; exec '$T' run '$S' -o big.csv"
expect_stderr "the write error, located" "tiltsim: error: big.csv: write failed: File too large"
check "big.csv keeps its previous contents" test "$(cat big.csv)" = previous
check "no temporary after EFBIG" no_temps .
# With no room at all, stderr goes through a pipe (a file could not hold the message either).
expect_exit "ulimit -f 0 on the dump: exit 1" 1 bash -c "set -o pipefail; (ulimit -f 0; exec '$T' run '$S' -o /dev/null --dump-config dump0.yaml) 2>&1 | cat >&2"
expect_stderr "the dump's write error, located" "dump0.yaml: write failed: File too large"
expect_no_file "no dump0.yaml" dump0.yaml
check "no temporary after the dump's EFBIG" no_temps .

# ---- signals --------------------------------------------------------------------------------
# 10^8 steps (minutes), 10^5 rows: still running whenever a signal is sent.
sed -e "s|duration: [0-9.]*|duration: 100000.0|" -e "s|every: [0-9]*|every: 1000|" in/hover.yaml >in/long.yaml &&
  cp in/long.yaml pristine/
# Waits (up to 120 s: a sanitizer build on a loaded machine starts slowly) until run $pid has
# created its temporary, then 0.2 s more, by which the run has armed its signal cleanup (it does so
# right after creating the temporary, before the first step); sets temp. The temporary may still
# be empty: the CSV is written in large blocks.
wait_for_temporary() {
  temp=""
  for ((i = 0; i < 2400; ++i)); do
    temp=$(compgen -G ".tiltsim-$pid-*" | head -1)
    [[ -n $temp ]] && { sleep 0.2; return 0; }
    sleep 0.05
  done
  return 1
}
# Starts a long run into sig.csv and waits for its temporary; sets pid and temp.
start_long_run() {
  "$T" run in/long.yaml -q -o sig.csv 2>err &
  pid=$!
  wait_for_temporary && return 0
  kill -KILL "$pid"
  fatal "the run never created its temporary"
}
echo "previous" >sig.csv
ulimit -c 0  # SIGQUIT, SIGABRT, SIGSEGV would dump core
for signal in QUIT PIPE USR1 USR2 ALRM XCPU VTALRM ABRT SEGV RTMIN+3; do
  start_long_run
  kill -"$signal" "$pid"
  wait "$pid"
  rc=$?
  expected=$((128 + $(kill -l "$signal")))
  check "SIG$signal: the signal's status $expected (got $rc)" test "$rc" -eq "$expected"
  check "SIG$signal: no temporary left" no_temps .
  check "SIG$signal: sig.csv keeps its previous contents" test "$(cat sig.csv)" = previous
done

# A signal ignored at the start (nohup) stays ignored: SIGHUP does not stop the run.
( trap '' HUP; exec "$T" run in/long.yaml -q -o sig.csv ) 2>err &
pid=$!
wait_for_temporary || { kill -KILL "$pid"; fatal "the run never created its temporary"; }
kill -HUP "$pid"
sleep 0.3
check "an ignored SIGHUP leaves the run running" kill -0 "$pid"
kill -TERM "$pid"
wait "$pid"
rc=$?
check "then SIGTERM ends it (143, got $rc)" test "$rc" -eq 143
check "no temporary after the ignored SIGHUP and SIGTERM" no_temps .
check "inputs unchanged after everything" inputs_unchanged
finish
