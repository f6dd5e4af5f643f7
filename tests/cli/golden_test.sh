#!/usr/bin/env bash
# Regression test of one shipped scenario against its golden CSV:
#   tests/cli/golden_test.sh TILTSIM SCENARIO_NAME
# Runs scenarios/<name>.yaml with the golden decimation and compares it with tests/golden/<name>.csv
# through `tiltsim diff` at the tolerance of tests/golden/settings.sh. Exit 0 pass, 1 fail.
set -uo pipefail
tiltsim="$1"
name="$2"
source "$(dirname "$0")/../support/lib.sh"
source "$ROOT/tests/golden/settings.sh"

expect_exit "golden $name: the run exits 0" 0 "$tiltsim" run "$ROOT/scenarios/$name.yaml" "${GOLDEN_SET[@]}" -q -o "$WORK/$name.csv"
if "$tiltsim" diff "$ROOT/tests/golden/$name.csv" "$WORK/$name.csv" \
     --rtol "$GOLDEN_RTOL" --atol "$GOLDEN_ATOL" >"$WORK/report.txt"; then
  tail -n 1 "$WORK/report.txt"
  if cmp -s "$ROOT/tests/golden/$name.csv" "$WORK/$name.csv"; then
    ok "golden $name: PASS (byte-identical)"
  else
    ok "golden $name: PASS (within rtol $GOLDEN_RTOL, atol $GOLDEN_ATOL; not byte-identical)"
  fi
else
  cat "$WORK/report.txt"
  bad "golden $name" "the run differs from tests/golden/$name.csv (if intended, regenerate with
    scripts/dev/update_golden.sh and review what it prints)"
fi

finish
