#!/usr/bin/env bash
# Reproducibility check: the same scenario gives the same CSV bytes
#   - on repeated runs of one binary, and
#   - across builds: Release g++ (build/, the Quick start build), Debug g++, Release clang++ and
#     Debug clang++ (build-repro-*/, the tiltsim target only).
# For every shipped scenario, with each integrator (euler, rk4), it compares the CSVs byte for
# byte (cmp) against the Release g++ one and prints a table of their SHA-256 sums.
# Exit 0 when all are identical, 1 at the first difference (showing the first differing line).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)

builds=(build build-repro-gcc-debug build-repro-clang-release build-repro-clang-debug)
declare -A compiler=([build]=g++ [build-repro-gcc-debug]=g++ [build-repro-clang-release]=clang++-14
                     [build-repro-clang-debug]=clang++-14)
declare -A build_type=([build]=Release [build-repro-gcc-debug]=Debug
                       [build-repro-clang-release]=Release [build-repro-clang-debug]=Debug)
for b in "${builds[@]}"; do
  if [[ $b == build && -x build/tiltsim ]]; then
    cmake --build build -j2 --target tiltsim >/dev/null   # the Quick start build, kept as it is
    continue
  fi
  cmake -S . -B "$b" -DCMAKE_BUILD_TYPE="${build_type[$b]}" -DCMAKE_CXX_COMPILER="${compiler[$b]}" \
    -DTILTSIM_BUILD_TESTS=OFF >/dev/null
  cmake --build "$b" -j2 --target tiltsim >/dev/null
done

out=$(mktemp -d "${TMPDIR:-/tmp}/tiltsim_repro.XXXXXX")
trap 'rm -rf "$out"' EXIT
scenarios=(scenarios/*.yaml)
compared=0
printf '%-28s %-6s %s\n' scenario integ "sha256 (first 16 hex) per build: ${builds[*]}"
for s in "${scenarios[@]}"; do
  name=$(basename "$s" .yaml)
  for integrator in euler rk4; do
    sums=()
    for b in "${builds[@]}"; do
      csv=$out/$b.$name.$integrator.csv
      "$root/$b/tiltsim" run "$s" --integrator "$integrator" -o "$csv" 2>/dev/null
      sums+=("$(sha256sum "$csv" | cut -c1-16)")
      ref=$out/build.$name.$integrator.csv
      if ! cmp -s "$ref" "$csv"; then
        echo "check_reproducible: $name ($integrator): $b differs from build (Release g++):" >&2
        cmp "$ref" "$csv" >&2 || true
        diff <(tr ',' '\n' <"$ref") <(tr ',' '\n' <"$csv") | head -6 >&2
        exit 1
      fi
      compared=$((compared + 1))
    done
    # Repeatability: the reference binary again.
    "$root/build/tiltsim" run "$s" --integrator "$integrator" -o "$out/again.csv" 2>/dev/null
    cmp -s "$out/build.$name.$integrator.csv" "$out/again.csv" ||
      { echo "check_reproducible: $name ($integrator): a second run differs" >&2; exit 1; }
    printf '%-28s %-6s %s\n' "$name" "$integrator" "${sums[*]}"
  done
done
echo "check_reproducible: ok: ${#scenarios[@]} scenarios x 2 integrators, identical bytes in ${#builds[@]} builds (${compared} CSVs) and on a repeated run"
