# Sourced by the scripts: find_tiltsim prints the tiltsim binary to use, as an absolute path:
# $TILTSIM if set, else `tiltsim` on PATH (an installed one: docs/install.md), else the one the
# Quick start builds (build/tiltsim).
find_tiltsim() {
  local root candidate
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  if [[ -n "${TILTSIM:-}" ]]; then
    candidate="$TILTSIM"
    [[ "$candidate" == */* ]] || candidate="$(command -v "$candidate" || true)"
  elif command -v tiltsim >/dev/null 2>&1; then
    candidate="$(command -v tiltsim)"
  else
    candidate="$root/build/tiltsim"
  fi
  if [[ -z "$candidate" || ! -x "$candidate" ]]; then
    echo "error: no tiltsim binary (tried \$TILTSIM='${TILTSIM:-}', PATH, $root/build/tiltsim);" \
         "build it with scripts/quickstart.sh or set TILTSIM" >&2
    return 2
  fi
  (cd "$(dirname "$candidate")" && printf '%s/%s\n' "$(pwd)" "$(basename "$candidate")")
}
