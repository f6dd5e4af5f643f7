#!/usr/bin/env bash
# Fuzzes the configuration loaders for SECONDS (default 60) with libFuzzer: builds
# build-fuzz/ (clang++, -DTILTSIM_FUZZ=ON: ASan + UBSan + coverage) and runs
# fuzz/fuzz_config.cpp seeded from fuzz/corpus, configs/, scenarios/ and tests/bad_inputs/.
# New coverage goes to build-fuzz/corpus (not committed); a crash, leak, timeout or sanitizer
# report leaves its input in build-fuzz/artifacts/ and fails the script. Add such an input to
# fuzz/corpus/ once fixed: tiltsim_fuzz_replay then checks it in every build.
# Prints the executions and time (libFuzzer's final stats) at the end.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTILTSIM_FUZZ=ON -DTILTSIM_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j2 --target tiltsim_fuzz_config
mkdir -p build-fuzz/corpus build-fuzz/artifacts

log=build-fuzz/fuzz.log
set +e
# One worker (the machine's cores are shared); 10 s per input is a hang; 2 GB is a memory blow-up.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  build-fuzz/fuzz/tiltsim_fuzz_config -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=16384 -dict=fuzz/tiltsim.dict -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ \
  build-fuzz/corpus fuzz/corpus configs scenarios tests/bad_inputs tests/bad_inputs/companions \
  >"$log" 2>&1
status=$?
set -e
grep -E '^(stat::|#[0-9]+ +DONE|INFO: seed corpus)' "$log" || true
if [[ $status -ne 0 ]]; then
  tail -60 "$log" >&2
  echo "fuzz: FAILED (status $status); inputs in build-fuzz/artifacts/:" >&2
  ls -l build-fuzz/artifacts/ >&2
  exit 1
fi
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
echo "fuzz: ok: ${runs} executions in ${seconds} s, corpus $(ls build-fuzz/corpus | wc -l) new inputs"
