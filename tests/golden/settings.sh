# Settings shared by the golden regression tests (tests/cli/golden_test.sh) and their regeneration
# (scripts/dev/update_golden.sh). Sourced, not run.

# The shipped scenarios with a golden CSV tests/golden/<name>.csv.
GOLDEN_SCENARIOS=(hover roll_hover paper_pitch18 open_loop_climb)

# Decimation: every 100th step (0.1 s at dt = 1 ms) keeps the files small (~50-120 rows) while
# still sampling every phase of each scenario (take-off, ramps, cruise, settle).
GOLDEN_SET=(--set output.every=100)

# Tolerance of the comparison, |a - b| <= atol + rtol * max(|a|, |b|).
# Measured spread (full-rate CSVs of all four scenarios, every=1):
#   - g++ 12.2 vs clang 14.0, both -O2 -ffp-contract=off: bit-identical (no difference at all);
#   - the same source built with -march=native (Eigen switches to AVX-512/FMA kernels, which
#     changes rounding): largest |a - b| 6.8e-13 (w1, a value of 666 rad/s), relative at most
#     1e-15 on values above 1e-3; 2.5e-16 absolute on values near zero.
# rtol = atol = 1e-9 sits more than three orders of magnitude above that spread, so the goldens
# survive compilers, flags and libm versions that round differently, and about five orders below
# a real change: raising gains.kp_x by 0.17 % (6 -> 6.01) moves x by 1.25e-4 m and the diff fails.
# On one build the comparison is exact in practice (the files are expected to be byte-identical).
GOLDEN_RTOL=1e-9
GOLDEN_ATOL=1e-9
