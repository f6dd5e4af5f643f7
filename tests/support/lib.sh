# Helpers for the shell tests (sourced). Each check prints "ok: NAME" or "FAIL: NAME (why)";
# finish prints "N passed, M failed" and returns non-zero if any failed.
pass=0
fail=0
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1${2:+ ($2)}"; }

# check NAME COMMAND...: passes when COMMAND succeeds.
check() {
  local name="$1"; shift
  if "$@"; then ok "$name"; else bad "$name" "command failed: $*"; fi
}

# check_not NAME COMMAND...: passes when COMMAND fails.
check_not() {
  local name="$1"; shift
  if "$@"; then bad "$name" "command succeeded: $*"; else ok "$name"; fi
}

# run_capture COMMAND...: runs it, stdout in $WORK/out, stderr in $WORK/err, exit code in $code.
run_capture() {
  code=0
  "$@" >"$WORK/out" 2>"$WORK/err" || code=$?
}

# expect_exit NAME CODE COMMAND...: passes when COMMAND exits with CODE (output in $WORK/out, err).
expect_exit() {
  local name="$1" want="$2"; shift 2
  run_capture "$@"
  if [[ $code -eq $want ]]; then ok "$name"; else bad "$name" "exit $code, expected $want; stderr: $(head -c 300 "$WORK/err")"; fi
}

# expect_stderr NAME TEXT: passes when the last captured stderr contains TEXT (fixed string).
expect_stderr() {
  if grep -qF -- "$2" "$WORK/err"; then ok "$1"; else bad "$1" "stderr lacks '$2': $(head -c 300 "$WORK/err")"; fi
}

finish() {
  echo "$pass passed, $fail failed"
  [[ $fail -eq 0 ]]
}
