#!/usr/bin/env bash
# `tiltsim diff`: equal, perturbed (inside and outside the tolerance), NaN/inf, column mismatch,
# different t's, --columns, and unreadable input.
#   tests/cli/diff_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
A="$WORK/a.csv"
"$T" run "$ROOT/scenarios/paper_pitch18.yaml" -q -o "$A" --set output.every=100
# set_field FILE ROW COLUMN VALUE > OUT: replaces one field (ROW counts the header as 1).
set_field() { awk -F, -v OFS=, -v r="$2" -v c="$3" -v v="$4" 'NR == r { $c = v } { print }' "$1"; }
x_at_row5="$(awk -F, 'NR == 5 { print $2 }' "$A")"   # column 2 is x; row 5 is t = 0.3

# equal
expect_exit "a file equals itself" 0 "$T" diff "$A" "$A"
check "report says OK" grep -q '^OK: 26 columns agree over 121 rows matched by t' "$WORK/out"
cp "$A" "$WORK/copy.csv"
expect_exit "equal files" 0 "$T" diff "$A" "$WORK/copy.csv"

# perturbed by 1e-6 relative in one value (x at t = 0.3)
perturbed="$(awk -v x="$x_at_row5" 'BEGIN { printf "%.17g", x * (1 + 1e-6) }')"
set_field "$A" 5 2 "$perturbed" >"$WORK/p.csv"
expect_exit "perturbed: exact comparison fails" 1 "$T" diff "$A" "$WORK/p.csv"
# Fields: column, max |A-B|, at t, A, B, max rel, outside, status (compared as numbers).
check "report names the column, t and both values" \
  awk -v a="$x_at_row5" -v b="$perturbed" '$1 == "x" { found = ($3 == 0.3 && $4 + 0 == a + 0 && $5 + 0 == b + 0 && $7 == 1 && $8 == "FAIL:") } END { exit !found }' "$WORK/out"
check "other columns ok" grep -Eq '^y .* ok$' "$WORK/out"
expect_exit "perturbed: inside rtol 1e-5" 0 "$T" diff "$A" "$WORK/p.csv" --rtol 1e-5
expect_exit "perturbed: outside rtol 1e-7" 1 "$T" diff "$A" "$WORK/p.csv" --rtol 1e-7
expect_exit "perturbed: inside atol 1e-5 (x is about 0.1 m)" 0 "$T" diff "$A" "$WORK/p.csv" --atol 1e-5
expect_exit "perturbed: symmetric (B vs A)" 1 "$T" diff "$WORK/p.csv" "$A" --rtol 1e-7
expect_exit "--columns without the perturbed column" 0 "$T" diff "$A" "$WORK/p.csv" --columns y,z,w1
check "only the selected columns are reported" [ "$(grep -Ec '^(y|z|w1) ' "$WORK/out")" = 3 ]
expect_exit "--columns with it" 1 "$T" diff "$A" "$WORK/p.csv" --columns y,x

# NaN / inf always fail, whatever the tolerance, even against themselves
set_field "$A" 5 2 nan >"$WORK/nan.csv"
expect_exit "NaN vs the original" 1 "$T" diff "$A" "$WORK/nan.csv" --atol 1e9
expect_exit "NaN vs itself" 1 "$T" diff "$WORK/nan.csv" "$WORK/nan.csv" --rtol 1 --atol 1e9
check "report says non-finite" grep -q 'FAIL: non-finite in 1 rows, first at t = 0.3' "$WORK/out"
set_field "$A" 9 14 inf >"$WORK/inf.csv"
expect_exit "inf vs itself" 1 "$T" diff "$WORK/inf.csv" "$WORK/inf.csv" --atol 1e9

# different column sets
cut -d, -f1-20 "$A" >"$WORK/fewer.csv"
expect_exit "column missing in B" 1 "$T" diff "$A" "$WORK/fewer.csv" --atol 1e9
check "report names a missing column" grep -q "FAIL: column 'x_ref' only in A" "$WORK/out"
expect_exit "column missing in A" 1 "$T" diff "$WORK/fewer.csv" "$A"
sed '1s/,w1,/,w_one,/' "$A" >"$WORK/renamed.csv"
expect_exit "renamed column" 1 "$T" diff "$A" "$WORK/renamed.csv"
expect_exit "--columns restricted to common columns" 0 "$T" diff "$A" "$WORK/fewer.csv" --columns x,y,z
expect_exit "--columns naming a column in neither file: usage error" 2 "$T" diff "$A" "$A" --columns nosuch

# different t's
sed '7d' "$A" >"$WORK/row_missing.csv"
expect_exit "a row missing" 1 "$T" diff "$A" "$WORK/row_missing.csv" --atol 1e9
check "report names the t only in A" grep -q 'FAIL: 1 t values only in A (first t = 0.5)' "$WORK/out"
set_field "$A" 7 1 0.5000001 >"$WORK/t_shifted.csv"
expect_exit "a shifted t" 1 "$T" diff "$A" "$WORK/t_shifted.csv" --atol 1e9
"$T" run "$ROOT/scenarios/paper_pitch18.yaml" -q -o "$WORK/every50.csv" --set output.every=50
expect_exit "a different decimation" 1 "$T" diff "$A" "$WORK/every50.csv"
awk 'NR == 5 { held = $0; next } { print } NR == 6 { print held }' "$A" >"$WORK/unordered.csv"
expect_exit "t not increasing" 1 "$T" diff "$A" "$WORK/unordered.csv"

# unreadable input: exit 2
expect_exit "missing file" 2 "$T" diff "$A" "$WORK/nosuch.csv"
expect_stderr "missing file: message" "nosuch.csv: cannot read"
: >"$WORK/empty.csv"
expect_exit "empty file" 2 "$T" diff "$A" "$WORK/empty.csv"
set_field "$A" 5 3 abc >"$WORK/text.csv"
expect_exit "a field that is not a number" 2 "$T" diff "$A" "$WORK/text.csv"
expect_stderr "not a number: message names line and column" "text.csv:5: column 'y': not a number: 'abc'"
awk -F, -v OFS=, 'NR == 4 { NF = NF - 1 } { print }' "$A" >"$WORK/short.csv"
expect_exit "a short row" 2 "$T" diff "$A" "$WORK/short.csv"
cut -d, -f2- "$A" >"$WORK/no_t.csv"
expect_exit "no t column" 2 "$T" diff "$A" "$WORK/no_t.csv"
expect_exit "a directory" 2 "$T" diff "$A" "$WORK"
expect_exit "negative tolerance" 2 "$T" diff "$A" "$A" --rtol -1

finish
