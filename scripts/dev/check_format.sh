#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted with the repository's .clang-format
# (clang-format-14, Debian's package): lists the files that are not and exits 1, or exits 0.
#   scripts/dev/check_format.sh         check (CI runs this)
#   scripts/dev/check_format.sh --fix   format them in place
set -euo pipefail
cd "$(dirname "$0")/../.."
clang_format=${CLANG_FORMAT:-clang-format-14}
command -v "$clang_format" >/dev/null || {
  echo "check_format: $clang_format not found (apt-get install clang-format-14)" >&2
  exit 2
}
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [[ ${1:-} == --fix ]]; then
  "$clang_format" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not formatted (scripts/dev/check_format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: all ${#files[@]} C++ files formatted"
