#!/usr/bin/env bash
# Writes a help2man include file (cmake/install.cmake) with a SUBCOMMANDS section: each
# subcommand `tiltsim --help` lists, with its own `tiltsim SUB --help` verbatim, so the man page
# shows every option.   packaging/man_subcommands.sh TILTSIM OUTPUT
set -euo pipefail
tiltsim=$1
out=$2
roff() { sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\([.']\)/\\\\\&\1/"; }  # text as roff, verbatim
{
  echo "[SUBCOMMANDS]"
  # The names in the Subcommands: section, which ends at a blank or unindented line.
  subs=$("$tiltsim" --help | awk '/^Subcommands:/ { on = 1; next }
    on && ($0 == "" || /^[^ ]/) { on = 0 }
    on && /^  [^ ]/ { print $1 }')
  [[ -n $subs ]] || { echo "$0: no subcommands in $tiltsim --help" >&2; exit 1; }
  for sub in $subs; do
    echo ".SS \"tiltsim $sub\""
    echo ".nf"
    "$tiltsim" "$sub" --help | roff
    echo ".fi"
  done
} >"$out.tmp"
mv "$out.tmp" "$out"
