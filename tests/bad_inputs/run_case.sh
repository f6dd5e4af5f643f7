#!/usr/bin/env bash
# Runs one bad-input case and asserts how tiltsim fails on it.
#   run_case.sh TILTSIM SOURCE_DIR CASE.yaml [sanitized]
# The case file carries its expectations as comment lines (read with grep -a, so a case may
# continue with binary bytes):
#   # expect: TEXT       a substring stderr must contain (one or more lines, all must match)
#   # command: validate  the subcommand (default: run)
#   # args: ARGS         extra arguments after the file (word-split)
#   # target: PATH       the file to hand to tiltsim instead of the case itself
#   # position: none     no FILE:LINE:COL is expected (the file itself cannot be read)
#   # setup: unreadable NAME | fifo NAME | readonly-dir NAME | append COUNT TEXT
#                        prepare the scratch directory (append adds TEXT, printf-escaped, COUNT
#                        times to the copied case file)
# Every case is run in a fresh scratch directory holding the case file, symlinks configs/ and
# companions/ into the source tree, and what the setups made; tiltsim runs there without an -o
# (so it would write CASE.csv there) and must:
#   exit with 2; print every expected fragment on stderr, with FILE:LINE:COL unless "position:
#   none", and no control byte other than the newline (no escape sequence); print nothing on
#   stdout; leave the scratch directory exactly as it was (no output
#   file, no .tiltsim-* partial file); finish within the time limit (timeout) and the memory limit
#   (ulimit -v, or ASan's hard_rss_limit_mb in a sanitizer build, whose shadow memory needs
#   terabytes of address space).
# It runs without CAP_DAC_OVERRIDE/CAP_DAC_READ_SEARCH when started as root (setpriv), so that
# file permissions (chmod 000, a read-only directory) mean for it what they mean for a user.
# Each assertion prints "ok" or "FAIL"; the last line is "N passed, M failed" (tests/support/lib.sh).
set -uo pipefail
source "$(dirname "$0")/../support/lib.sh"

tiltsim=$(realpath "$1") source_dir=$(realpath "$2") case_file=$3 sanitized=${4:-}
# [s] per case: most take milliseconds; the largest (1.8 MB of YAML) about 2 s in Release and
# 12 s in the Debug ASan build on a loaded 2-core machine.
time_limit=20
memory_limit_kb=1048576  # [KiB] 1 GiB of address space (or of resident memory under ASan)
[[ -n $sanitized ]] && time_limit=90  # ASan, UBSan and -O0: several times slower
name=$(basename "$case_file" .yaml)

directive() { grep -a "^# $1: " "$case_file" | sed "s/^# $1: //"; }

mapfile -t expects < <(directive expect)
[[ ${#expects[@]} -gt 0 ]] || fatal "no '# expect:' line in $case_file"
command=$(directive command | head -1); command=${command:-run}
args=$(directive args | head -1)
target=$(directive target | head -1); target=${target:-$name.yaml}
position=$(directive position | head -1)

# The scratch directory is $WORK/case; stdout and stderr go to $WORK/out and $WORK/err.
scratch=$WORK/case
mkdir "$scratch" || fatal "mkdir $scratch"

cp "$case_file" "$scratch/$name.yaml"
ln -s "$source_dir/configs" "$scratch/configs"
ln -s "$source_dir/tests/bad_inputs/companions" "$scratch/companions"
while IFS= read -r line; do
  kind=${line%% *} rest=${line#* }
  case $kind in
    unreadable) cp "$source_dir/configs/vehicle.yaml" "$scratch/$rest" && chmod 000 "$scratch/$rest" ;;
    fifo) mkfifo "$scratch/$rest" ;;
    readonly-dir) mkdir "$scratch/$rest" && chmod 555 "$scratch/$rest" ;;
    append)
      # TEXT is everything after COUNT and one space, trailing spaces included; printf escapes.
      count=${rest%% *} text=${rest#* }
      piece=$(printf "$text"; echo x); piece=${piece%x}
      # Doubling: COUNT copies in O(log COUNT) shell steps.
      block=$piece n=$count out=""
      while ((n > 0)); do
        ((n & 1)) && out+=$block
        block+=$block n=$((n >> 1))
      done
      printf '%s' "$out" >>"$scratch/$name.yaml" ;;
    "") ;;
    *) fatal "unknown setup '$kind'" ;;
  esac
done < <(directive setup)
listing() { (cd "$scratch" && find . -printf '%p %y %m %s\n' | sort); }
before=$(listing)

unprivileged=()
if [[ $(id -u) -eq 0 ]]; then
  unprivileged=(setpriv --bounding-set=-dac_override,-dac_read_search --)
  "${unprivileged[@]}" true || fatal "setpriv cannot drop CAP_DAC_OVERRIDE (needed as root)"
fi

start=${EPOCHREALTIME/./}
(
  cd "$scratch" || exit 99
  if [[ -n $sanitized ]]; then
    export ASAN_OPTIONS="hard_rss_limit_mb=$((memory_limit_kb / 1024)):${ASAN_OPTIONS:-}"
  else
    ulimit -v "$memory_limit_kb"
  fi
  # shellcheck disable=SC2086  # args are word-split on purpose
  exec timeout -k 5 "$time_limit" "${unprivileged[@]}" "$tiltsim" "$command" "$target" $args
) >"$WORK/out" 2>"$WORK/err"
rc=$?
elapsed_ms=$(((${EPOCHREALTIME/./} - start) / 1000))
echo "$name: exit $rc in ${elapsed_ms} ms: $(head -c 300 "$WORK/err")"

check_not "$name: finished within ${time_limit} s" test $rc -eq 124 -o $rc -eq 137
check "$name: exit status 2 (got $rc)" test $rc -eq 2
for e in "${expects[@]}"; do
  expect_stderr "$name: stderr has '$e'" "$e"
done
if [[ $position != none ]]; then
  check "$name: stderr has FILE:LINE:COL" grep -aqE '[^ :]+:[0-9]+:[0-9]+: ' "$WORK/err"
fi
check_not "$name: no crash or sanitizer report" \
  grep -aqE 'internal error|runtime error|AddressSanitizer|LeakSanitizer' "$WORK/err"
check_not "$name: nothing on stdout" test -s "$WORK/out"
# Messages escape what they quote (core/printable.hpp): no control byte but the newline reaches
# the terminal, whatever the case holds.
check_not "$name: no raw control byte on stderr" grep -aqP '[\x00-\x09\x0b-\x1f\x7f]' "$WORK/err"
after=$(listing)
if [[ $before == "$after" ]]; then
  ok "$name: the scratch directory unchanged"
else
  bad "$name: the scratch directory unchanged" "$(diff <(echo "$before") <(echo "$after") | grep '^[<>]')"
fi
finish
