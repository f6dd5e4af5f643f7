#!/usr/bin/env bash
# The bash completion (packaging/bash_completion/tiltsim) offers exactly the subcommands of
# `tiltsim --help` and, for each, exactly the options of `tiltsim SUB --help`, so the two cannot
# drift apart. Run by CTest as tests/install/completion_test.sh <path-to-tiltsim>.
set -u
if [[ $# -ne 1 ]]; then
  echo "usage: $0 <path-to-tiltsim>" >&2
  exit 2
fi
TILTSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source "$(dirname "$0")/../support/lib.sh"
COMPLETION="$ROOT/packaging/bash_completion/tiltsim"

# The names in one section ("Options:" or "Subcommands:") of `tiltsim ARGS... --help`, sorted, one
# a line; "-j,--jobs INT" gives -j and --jobs. A section ends at a blank line.
help_section() {  # SECTION ARGS...
  local section=$1
  shift
  "$TILTSIM" "$@" --help | awk -v s="$section:" '
    $0 == s { on = 1; next }
    on && ($0 == "" || /^[^ ]/) { on = 0 }
    on && /^  [^ ]/ { n = split($1, a, ","); for (i = 1; i <= n; i++) print a[i] }' | sort
}
# What the completion offers for the command line WORDS... (the last word is being completed).
completions() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _tiltsim
           printf "%s\n" "${COMPREPLY[@]}"' _ "$COMPLETION" "$@" | sed '/^$/d' | sort
}
same() {  # NAME EXPECTED ACTUAL
  if [[ "$2" == "$3" ]]; then
    ok "$1"
  else
    bad "$1" "help: $(echo $2) / completion: $(echo $3)"
  fi
}

check "the completion registers _tiltsim for tiltsim" \
  bash -c 'source "$1" && complete -p tiltsim | grep -q -- "-F _tiltsim"' _ "$COMPLETION"
subcommands=$(help_section Subcommands)
[[ -n $subcommands ]] || fatal "no subcommands in tiltsim --help"
same "the completion offers the subcommands of tiltsim --help" "$subcommands" "$(completions tiltsim "")"
same "the completion offers the options of tiltsim --help" "$(help_section Options)" \
  "$(completions tiltsim -)"
for sub in $subcommands; do
  options=$(help_section Options "$sub")
  [[ -n $options ]] || bad "tiltsim $sub --help lists options"
  same "the completion offers the options of tiltsim $sub --help" "$options" \
    "$(completions tiltsim "$sub" -)"
done
same "an option after the scenario is still completed" "$(help_section Options run)" \
  "$(completions tiltsim run scenarios/hover.yaml -)"
same "--integrator completes its values" "$(printf 'euler\nrk4')" \
  "$(completions tiltsim run --integrator "")"
finish
