#!/usr/bin/env bash
# Regression test of one shipped scenario against its golden CSV:
#   tests/cli/golden_test.sh TILTSIM SCENARIO_NAME
# Runs scenarios/<name>.yaml with the golden decimation and compares it with tests/golden/<name>.csv
# through `tiltsim diff` at the tolerance of tests/golden/settings.sh. Exit 0 pass, 1 fail.
set -euo pipefail
tiltsim="$1"
name="$2"
root="$(cd "$(dirname "$0")/../.." && pwd)"
source "$root/tests/golden/settings.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$tiltsim" run "$root/scenarios/$name.yaml" "${GOLDEN_SET[@]}" -q -o "$work/$name.csv"
if "$tiltsim" diff "$root/tests/golden/$name.csv" "$work/$name.csv" \
     --rtol "$GOLDEN_RTOL" --atol "$GOLDEN_ATOL" >"$work/report.txt"; then
  tail -n 1 "$work/report.txt"
  if cmp -s "$root/tests/golden/$name.csv" "$work/$name.csv"; then
    echo "golden $name: PASS (byte-identical)"
  else
    echo "golden $name: PASS (within rtol $GOLDEN_RTOL, atol $GOLDEN_ATOL; not byte-identical)"
  fi
  echo "1 passed, 0 failed"
else
  cat "$work/report.txt"
  echo "golden $name: FAIL: the run differs from tests/golden/$name.csv (if intended, regenerate" \
       "with scripts/dev/update_golden.sh and review what it prints)"
  echo "0 passed, 1 failed"
  exit 1
fi
