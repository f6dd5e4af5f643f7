# The one helper of the shell tests (sourced by tests/cli/*.sh, tests/bad_inputs/run_case.sh and
# tests/integrity/integrity_test.sh). It gives:
#   ROOT   the source tree;  WORK   a fresh temporary directory (mktemp -d), removed on exit even
#          where a test made parts of it unreadable or read-only
#   check NAME COMMAND...          passes when COMMAND succeeds
#   check_not NAME COMMAND...      passes when COMMAND fails
#   run_capture COMMAND...         runs it: stdout in $WORK/out, stderr in $WORK/err, status in $code
#   expect_exit NAME CODE COMMAND...  run_capture, then passes when the status is CODE
#   expect_stderr NAME TEXT        the last captured stderr contains TEXT (a fixed string)
#   expect_in NAME FILE TEXT       FILE contains TEXT (a fixed string)
#   expect_no_file NAME PATH       nothing exists at PATH
#   ok NAME / bad NAME [WHY]       record a pass or a failure directly
#   fatal WHY                      record a failure and stop the test here (a setup that failed)
#   finish                         prints "N passed, M failed"; its status is non-zero if any failed
# Each check prints "ok: NAME" or "FAIL: NAME (why)". A test ends with `finish` as its last command,
# so that its exit status is the verdict.
pass=0
fail=0
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/tiltsim_test.XXXXXX")" || { echo "FAIL: mktemp -d"; exit 1; }
trap 'chmod -R u+rwX "$WORK" 2>/dev/null; rm -rf "$WORK"' EXIT

ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1${2:+ ($2)}"; }

check() {
  local name="$1"; shift
  if "$@"; then ok "$name"; else bad "$name" "command failed: $*"; fi
}

check_not() {
  local name="$1"; shift
  if "$@"; then bad "$name" "command succeeded: $*"; else ok "$name"; fi
}

run_capture() {
  code=0
  "$@" >"$WORK/out" 2>"$WORK/err" || code=$?
}

expect_exit() {
  local name="$1" want="$2"; shift 2
  run_capture "$@"
  if [[ $code -eq $want ]]; then ok "$name"; else bad "$name" "exit $code, expected $want; stderr: $(head -c 300 "$WORK/err")"; fi
}

expect_stderr() { expect_in "$1" "$WORK/err" "$2"; }

expect_in() {
  if grep -aqF -- "$3" "$2" 2>/dev/null; then ok "$1"; else bad "$1" "$(basename "$2") lacks '$3': $(head -c 300 "$2" 2>/dev/null)"; fi
}

expect_no_file() {
  if [[ -e $2 || -L $2 ]]; then bad "$1" "$2 exists"; else ok "$1"; fi
}

finish() {
  echo "$pass passed, $fail failed"
  [[ $fail -eq 0 ]]
}

fatal() {
  bad "setup" "$1"
  finish
  exit 1
}
