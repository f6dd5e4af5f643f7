#!/usr/bin/env bash
# Input guards beyond run/validate (diff's CSVs, batch's jobs file), terminal safety of echoed
# strings, --set values that cannot inject a document, the override order, the dump header that
# replays, and tiltsim diff on reordered, repeated and t-only input. Each case asserts the exit
# status, the message and the state of every file involved (no output, inputs unchanged).
#   tests/cli/inputs_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
S="$ROOT/scenarios"
# [s] a refusal is immediate; the limit only turns a hang (a FIFO, /dev/zero) into a failure.
quick() { timeout -k 2 10 "$@"; }
ESC=$'\e'
no_control_bytes() { ! grep -aqP '[\x00-\x09\x0b-\x1f\x7f]' "$1"; }
# listing DIR: every entry with its type, mode and size, and the checksum of those under 10 MB (the
# sparse ones are 10 GB of zeros), to assert "unchanged".
listing() { (cd "$1" && find . -printf '%p %y %m %s\n' | sort && find . -type f -size -10M -exec md5sum {} + | sort); }

A="$WORK/a.csv"
"$T" run "$S/hover.yaml" -q -o "$A" --set output.every=100 || fatal "reference run"
mkdir "$WORK/in"
cp "$A" "$WORK/in/a.csv"
mkfifo "$WORK/in/pipe"
truncate -s 10G "$WORK/in/big.csv"          # sparse: no disk used
printf 't,x\n0,1\n0.5,\0\n' >"$WORK/in/nul.csv"
{ printf 't,x\n0,'; head -c 2000000 /dev/zero | tr '\0' 1; printf '\n'; } >"$WORK/in/longline.csv"
truncate -s 20M "$WORK/in/big_jobs.txt"
before=$(listing "$WORK/in")

# --- class 4: diff's inputs ---------------------------------------------------------------------
expect_exit "diff /dev/zero: exit 2 at once" 2 quick "$T" diff /dev/zero "$WORK/in/a.csv"
expect_stderr "diff /dev/zero: named a device" "/dev/zero: cannot read: not a regular file (a character device)"
expect_exit "diff a FIFO with no writer: exit 2, no hang" 2 quick "$T" diff "$WORK/in/a.csv" "$WORK/in/pipe"
expect_stderr "diff a FIFO: named a pipe" "pipe: cannot read: not a regular file (a named pipe)"
expect_exit "diff a directory: exit 2" 2 quick "$T" diff "$WORK/in/a.csv" "$WORK/in"
expect_stderr "diff a directory: 'is a directory'" "in: cannot read: is a directory"
expect_exit "diff a 10 GB sparse CSV: exit 2 by the size check" 2 quick "$T" diff "$WORK/in/big.csv" "$WORK/in/a.csv"
expect_stderr "diff a 10 GB CSV: the limit named" "big.csv: file is too large (more than 4294967296 bytes; the limit is 4 GiB)"
expect_exit "diff a CSV with a NUL byte: exit 2" 2 quick "$T" diff "$WORK/in/a.csv" "$WORK/in/nul.csv"
expect_stderr "diff NUL: located" "nul.csv:3: NUL byte: this looks like a binary file, not CSV"
expect_exit "diff a 2 MB line: exit 2" 2 quick "$T" diff "$WORK/in/a.csv" "$WORK/in/longline.csv"
expect_stderr "diff a 2 MB line: located" "longline.csv:2: line longer than 1 MiB"

# --- class 4: batch's jobs file -----------------------------------------------------------------
expect_exit "batch /dev/zero: exit 2 at once" 2 quick "$T" batch /dev/zero
expect_stderr "batch /dev/zero: named a device" "/dev/zero: cannot read the jobs file: not a regular file (a character device)"
expect_exit "batch a FIFO with no writer: exit 2, no hang" 2 quick "$T" batch "$WORK/in/pipe"
expect_stderr "batch a FIFO: named a pipe" "pipe: cannot read the jobs file: not a regular file (a named pipe)"
expect_exit "batch a directory: exit 2" 2 quick "$T" batch "$WORK/in"
expect_stderr "batch a directory: 'is a directory', not 'read error'" "in: cannot read the jobs file: is a directory"
expect_exit "batch a 20 MB jobs file: exit 2 by the size check" 2 quick "$T" batch "$WORK/in/big_jobs.txt"
expect_stderr "batch 20 MB: the limit named" "file is too large (more than 16777216 bytes; the limit is 16 MiB)"
after=$(listing "$WORK/in")
check "the inputs are unchanged and nothing was written beside them" [ "$before" = "$after" ]

# --- class 11: tiltsim diff on rows in another order, repeated rows, --columns t ----------------
D="$WORK/diff"
mkdir "$D"
awk 'NR == 5 { held = $0; next } { print } NR == 6 { print held }' "$A" >"$D/swapped.csv"
expect_exit "rows in another order: exit 1 (the files differ in order)" 1 "$T" diff "$A" "$D/swapped.csv"
expect_in "rows in another order: said so" "$WORK/out" "the rows are in another order (compared here matched by t)"
check_not "rows in another order: not 'unusable t column'" grep -q "unusable t column" "$WORK/out"
check "rows in another order: the values agree when matched by t" grep -Eq '^x .* ok$' "$WORK/out"
expect_exit "a file out of t order against itself: OK" 0 "$T" diff "$D/swapped.csv" "$D/swapped.csv"
expect_in "out of order in both: a note" "$WORK/out" "the rows are not in t order, in the same order in both files"
awk '{ print } NR == 5 { print }' "$A" >"$D/repeated.csv"
cp "$D/repeated.csv" "$D/repeated_copy.csv"
expect_exit "two identical files with a repeated row: OK" 0 "$T" diff "$D/repeated.csv" "$D/repeated_copy.csv"
check "repeated row: OK over every row" grep -q '^OK: .* columns agree over 52 rows matched by t' "$WORK/out"
expect_in "repeated row: a note" "$WORK/out" "note: repeated t values: 1 rows in A"
expect_exit "a row repeated in one file only: exit 1" 1 "$T" diff "$A" "$D/repeated.csv"
expect_in "repeated in one only: a t value in only one file" "$WORK/out" "FAIL: 1 t values only in B"
expect_exit "--columns t alone: exit 2" 2 "$T" diff "$A" "$A" --columns t
expect_stderr "--columns t alone: message" "--columns: t is the key column (rows are matched by it); name at least one other column"
check "--columns t alone: no report" [ ! -s "$WORK/out" ]
expect_exit "--columns t,x: t is skipped, x compared" 0 "$T" diff "$A" "$A" --columns t,x

# --- class 6: terminal safety -------------------------------------------------------------------
E="$WORK/esc"
mkdir "$E"
sed "s#\.\./configs#$ROOT/configs#" "$S/hover.yaml" >"$E/hover.yaml"
printf '%s\n' 'sim: {dt: 0.001, duration: 5.0, integrator: "\e[2J\e[31m"}' >"$E/esc.yaml"
grep -v '^sim:' "$E/hover.yaml" >>"$E/esc.yaml"
check "the scenario is printable ASCII" no_control_bytes "$E/esc.yaml"
e_before=$(listing "$E")
expect_exit "validate a string holding ESC[2J: exit 2" 2 "$T" validate "$E/esc.yaml"
check "validate: no ESC byte printed" no_control_bytes "$WORK/err"
expect_stderr "validate: the value shown escaped" "unknown integrator '\x1b[2J\x1b[31m'"
expect_exit "--set value with ESC: exit 2" 2 "$T" run "$E/hover.yaml" -o "$E/out.csv" --set "sim.integrator=${ESC}[2J"
check "--set ESC: no ESC byte printed" no_control_bytes "$WORK/err"
expect_stderr "--set ESC: shown escaped" "--set sim.integrator=\x1b[2J: the value holds a control character"
expect_exit "--set with a non-UTF-8 key: exit 2" 2 "$T" run "$E/hover.yaml" -o "$E/out.csv" --set $'sim.\xff=1'
check "non-UTF-8 key: no lone byte printed" no_control_bytes "$WORK/err"
check "non-UTF-8 key: no 0xFF byte printed" bash -c "! grep -aqP '\xff' '$WORK/err'"
expect_stderr "non-UTF-8 key: shown escaped" "bad key path 'sim.\xff'"
expect_exit "an unknown option holding ESC (CLI11's usage error): exit 2" 2 "$T" run "$E/hover.yaml" -o "$E/out.csv" "--${ESC}[2Jx"
check "usage error: no ESC byte printed" no_control_bytes "$WORK/err"
expect_stderr "usage error: the option shown escaped" "The following argument was not expected: --\x1b[2Jx"
printf '%s\n' "$E/hover.yaml -o $E/out.csv --${ESC}[2J" >"$WORK/esc_jobs.txt"
expect_exit "a batch job line with ESC: exit 2" 2 "$T" batch "$WORK/esc_jobs.txt"
check "batch job line: no ESC byte printed" no_control_bytes "$WORK/err"
expect_stderr "batch job line: located, escaped" "esc_jobs.txt:1:1: The following argument was not expected: --\x1b[2J"
printf 't,x\x1b[2J,\xff\n0,1,2\n' >"$E/cols.csv"
printf 't,y\n0,1\n' >"$E/other.csv"
e_before=$(listing "$E")
expect_exit "diff: CSV column names with ESC and 0xFF" 1 "$T" diff "$E/cols.csv" "$E/other.csv"
check "diff: no ESC byte in the report" no_control_bytes "$WORK/out"
expect_in "diff: column named escaped" "$WORK/out" "FAIL: column 'x\x1b[2J' only in A"
expect_in "diff: invalid UTF-8 escaped" "$WORK/out" "FAIL: column '\xff' only in A"
check "terminal cases: nothing written, inputs unchanged" [ "$e_before" = "$(listing "$E")" ]

# --- class 9: --set cannot inject a document; one override order; a dump that replays ----------
R="$WORK/replay"
mkdir "$R"
cp "$E/hover.yaml" "$R/hover.yaml"
r_before=$(listing "$R")
expect_exit "--set value with a newline and ---: exit 2" 2 "$T" run "$R/hover.yaml" -o "$R/out.csv" --dump-config "$R/dump.yaml" --set $'output.every=1\n---\nsim: {dt: 1}'
expect_stderr "newline: refused, shown escaped" "--set output.every=1\n---\nsim: {dt: 1}: the value holds a control character or invalid UTF-8"
expect_exit "--set vehicle.mass then --set vehicle=FILE: exit 2" 2 "$T" run "$R/hover.yaml" -o "$R/out.csv" --dump-config "$R/dump.yaml" --set vehicle.mass=0.5 --set "vehicle=$ROOT/configs/vehicle.yaml"
expect_stderr "order: the later whole subtree named with the earlier key" "vehicle: would replace all of vehicle, inside which the earlier --set vehicle.mass=0.5 set vehicle.mass"
check "refused overrides: nothing written, inputs unchanged" [ "$r_before" = "$(listing "$R")" ]
expect_exit "--set vehicle=FILE then vehicle.mass: applied in order" 0 "$T" run "$R/hover.yaml" -q -o "$R/order.csv" --set "vehicle=$ROOT/configs/vehicle.yaml" --set vehicle.mass=0.5
"$T" run "$R/hover.yaml" -q -o "$R/mass.csv" --set vehicle.mass=0.5
check "the later key applies to the new file (same CSV as vehicle.mass alone)" cmp -s "$R/order.csv" "$R/mass.csv"

# A scenario whose file name holds a newline, overrides quoted with '#' and quotes: the dump's
# header escapes them, the dump replays byte for byte.
weird="$R/new"$'\n'"line.yaml"
cp "$R/hover.yaml" "$weird"
expect_exit "run with a newline in the file name and --dump-config" 0 "$T" run "$weird" -q -o "$R/first.csv" --dump-config "$R/dump.yaml" --set 'initial.position=[0, 0, 1.5]  # raised' --set "sim.integrator='rk4'"
check "the dump header quotes the name escaped" grep -qF 'Effective configuration of '"$R"'/new\nline.yaml' "$R/dump.yaml"
check "every header line is a comment" bash -c "sed -n '1,/^[^#]/p' '$R/dump.yaml' | head -n -1 | grep -vq '^#' && exit 1 || exit 0"
expect_exit "the dump validates" 0 "$T" validate "$R/dump.yaml"
expect_exit "the dump replays" 0 "$T" run "$R/dump.yaml" -q -o "$R/second.csv"
check "the replay gives the same CSV bytes" cmp "$R/first.csv" "$R/second.csv"
"$T" run "$R/hover.yaml" -q -o "$R/plain.csv"
check_not "and the overrides mattered" cmp -s "$R/first.csv" "$R/plain.csv"

finish
