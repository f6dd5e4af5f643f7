#!/usr/bin/env bash
# Regenerates the golden CSVs of the regression tests (tests/golden/<scenario>.csv) on purpose,
# after a change that is meant to alter the results, and prints what changed.
#   scripts/dev/update_golden.sh [--dry-run] [SCENARIO_NAME ...]   (default: all of them)
# --dry-run: print what would change, write nothing. Binary: $TILTSIM, else build/tiltsim (the
# goldens must come from this source tree, so a tiltsim on PATH is not used).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
source "$root/tests/golden/settings.sh"
dry_run=0
names=()
for arg in "$@"; do
  case "$arg" in
    --dry-run) dry_run=1 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    -*) echo "update_golden: unknown option $arg" >&2; exit 2 ;;
    *) names+=("$arg") ;;
  esac
done
[[ ${#names[@]} -gt 0 ]] || names=("${GOLDEN_SCENARIOS[@]}")
tiltsim="${TILTSIM:-$root/build/tiltsim}"
[[ -x "$tiltsim" ]] || { echo "update_golden: no binary $tiltsim (build first, or set TILTSIM)" >&2; exit 2; }
echo "update_golden: $("$tiltsim" --version) ($tiltsim), ${GOLDEN_SET[*]}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

changed=0
for name in "${names[@]}"; do
  golden="$root/tests/golden/$name.csv"
  fresh="$work/$name.csv"
  "$tiltsim" run "$root/scenarios/$name.yaml" "${GOLDEN_SET[@]}" -q -o "$fresh"
  if [[ ! -f "$golden" ]]; then
    echo "$name: NEW ($(($(wc -l <"$fresh") - 1)) rows)"
    changed=$((changed + 1))
  elif cmp -s "$golden" "$fresh"; then
    echo "$name: unchanged"
    continue
  else
    changed=$((changed + 1))
    if "$tiltsim" diff "$golden" "$fresh" --rtol "$GOLDEN_RTOL" --atol "$GOLDEN_ATOL" >"$work/report.txt"; then
      echo "$name: bytes differ, but within rtol $GOLDEN_RTOL, atol $GOLDEN_ATOL"
    else
      echo "$name: CHANGED (A = old golden, B = new run):"
      grep -v ' ok$' "$work/report.txt" | sed 's/^/  /'
    fi
  fi
  [[ $dry_run -eq 1 ]] || cp "$fresh" "$golden"
done
if [[ $dry_run -eq 1 ]]; then
  echo "update_golden: $changed of ${#names[@]} would change (dry run: nothing written)"
else
  echo "update_golden: $changed of ${#names[@]} written under tests/golden/; review with git diff --stat"
fi
