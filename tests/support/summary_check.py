#!/usr/bin/python3
"""Cross-checks a --summary record against the run's full-rate CSV (output.every = 1, so every
state the metrics saw is a row). Usage: summary_check.py RUN.csv SUMMARY.json

The CSV holds the exact doubles (shortest round-trip), so figures computed here from the same
formulas agree to rounding: relative 1e-12 covers the different summation order of the RMS
(12001 terms, each rounding at 1.1e-16 relative). Angles go through degrees in the CSV (one
rounding each way), hence 1e-9 deg absolute on the attitude errors. Prints "N passed, M failed"."""
import csv
import json
import math
import sys

rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1], newline=""))]
s = json.load(open(sys.argv[2]))
passed = failed = 0


def check(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print(f"ok: {name}")
    else:
        failed += 1
        print(f"FAIL: {name} {detail}")


def close(name, got, want, rel=1e-12, abs_=0.0):
    check(name, got is not None and abs(got - want) <= abs_ + rel * abs(want), f"(summary {got}, from CSV {want})")


def err(r):
    return math.sqrt((r["x"] - r["x_ref"]) ** 2 + (r["y"] - r["y_ref"]) ** 2 + (r["z"] - r["z_ref"]) ** 2)


def wrap(d):
    while d > 180.0:
        d -= 360.0
    while d <= -180.0:
        d += 360.0
    return d


errors = [err(r) for r in rows]
check("steps = rows - 1", s["steps"] == len(rows) - 1, f"({s['steps']} vs {len(rows) - 1})")
close("t_end_s", s["t_end_s"], rows[-1]["t"])
close("final_position_error_m", s["final_position_error_m"], errors[-1])
close("rms_position_error_m", s["rms_position_error_m"], math.sqrt(sum(e * e for e in errors) / len(errors)))
close("max_position_error_m", s["max_position_error_m"], max(errors))
close("max_position_error_t_s", s["max_position_error_t_s"], rows[errors.index(max(errors))]["t"])
for axis in ("roll", "pitch", "yaw"):
    want = max(abs(wrap(r[f"{axis}_deg"] - r[f"{axis}_ref_deg"])) for r in rows)
    close(f"max_{axis}_error_deg", s[f"max_{axis}_error_deg"], want, rel=0.0, abs_=1e-9)
speeds = [max(r[f"w{i}"] for i in range(1, 5)) for r in rows]
close("max_rotor_speed_rad_s", s["max_rotor_speed_rad_s"], max(speeds))
close("max_rotor_speed_t_s", s["max_rotor_speed_t_s"], rows[speeds.index(max(speeds))]["t"])
# Time at the rotor-speed clamp (min 0): steps whose command was below 0, i.e. rows (all but the
# last, whose actuators act over no step) with an applied speed of 0. The CSV holds applied values
# only; a closed-loop command of exactly 0.0 rad/s, which would not count, does not occur here.
dt = s["dt_s"]
at_limit = sum(1 for r in rows[:-1] if min(r[f"w{i}"] for i in range(1, 5)) <= s["rotor_speed_min_rad_s"])
close("time_at_rotor_limit_s", s["time_at_rotor_limit_s"], at_limit * dt, rel=1e-12, abs_=1e-15)
# Settling: the first t >= start from which the error stays within the band to the end.
start, band = s["settling_start_s"], s["settling_band_m"]
inside_since = None
for r, e in zip(rows, errors):
    if r["t"] >= start:
        if e > band:
            inside_since = None
        elif inside_since is None:
            inside_since = r["t"]
want = None if inside_since is None else inside_since - start
if want is None:
    check("settling_time_s is null (never settled)", s["settling_time_s"] is None, f"(got {s['settling_time_s']})")
else:
    close("settling_time_s", s["settling_time_s"], want, rel=1e-12, abs_=1e-12)
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
