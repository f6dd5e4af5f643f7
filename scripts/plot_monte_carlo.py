#!/usr/bin/python3
"""Plot the spread of a Monte Carlo sweep: the 5th, 50th and 95th percentiles over the runs of the
position error |p - r| and the attitude error (rotation angle between the attitude and its
reference) against time, as a PNG (matplotlib Agg).

Usage: scripts/plot_monte_carlo.py DIR -o OUT.png [--title TEXT]

DIR is a scripts/sweep_gains.sh output directory (e.g. of `seed=1:200`): every DIR/runs/*.csv is
read (closed-loop runs: the reference columns present). Runs that ended early (diverged) count
only while they have rows; the number of runs per time is in the title. Needs Debian's
python3-matplotlib and python3-numpy (hence /usr/bin/python3).
"""
import argparse
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def quaternion(roll, pitch, yaw):
    """(w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll), angles in rad (docs/model.md convention)."""
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return np.stack([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


def errors(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    c = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    pos = np.sqrt(sum((c[k] - c[k + "_ref"]) ** 2 for k in ("x", "y", "z")))
    q = quaternion(*(np.radians(c[k]) for k in ("roll_deg", "pitch_deg", "yaw_deg")))
    r = quaternion(*(np.radians(c[k]) for k in ("roll_ref_deg", "pitch_ref_deg", "yaw_ref_deg")))
    # 2 asin(|vec(r^-1 q)|): accurate for small angles, unlike 2 acos(|r . q|).
    vec = np.linalg.norm(np.stack([
        r[0] * q[1] - r[1] * q[0] - r[2] * q[3] + r[3] * q[2],
        r[0] * q[2] + r[1] * q[3] - r[2] * q[0] - r[3] * q[1],
        r[0] * q[3] - r[1] * q[2] + r[2] * q[1] - r[3] * q[0]]), axis=0)
    att = np.degrees(2 * np.arcsin(np.clip(vec, 0.0, 1.0)))
    return c["t"], pos, att


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="a scripts/sweep_gains.sh output directory")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--title", default="")
    ap.add_argument("--dpi", type=int, default=90)
    a = ap.parse_args()

    paths = sorted(glob.glob(os.path.join(a.dir, "runs", "*.csv")))
    paths = [p for p in paths if not p.endswith(".summary.csv")]
    if not paths:
        sys.exit(f"plot_monte_carlo: no runs/*.csv under {a.dir}")
    runs = [errors(p) for p in paths]
    n = max(len(t) for t, _, _ in runs)
    t = next(t for t, _, _ in runs if len(t) == n)
    pos = np.full((len(runs), n), np.nan)
    att = np.full((len(runs), n), np.nan)
    for i, (_, p, q) in enumerate(runs):
        pos[i, :len(p)] = p
        att[i, :len(q)] = q

    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for ax, data, label, unit in ((axes[0], pos * 1e3, "position error", "mm"),
                                   (axes[1], att, "attitude error", "deg")):
        lo, mid, hi = np.nanpercentile(data, [5, 50, 95], axis=0)
        ax.fill_between(t, lo, hi, alpha=0.3, label="5-95 %")
        ax.plot(t, mid, lw=1.2, label="median")
        ax.set_ylabel(f"{label} [{unit}]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title(f"{a.title} ({len(runs)} runs)" if a.title else f"{len(runs)} runs")
    fig.tight_layout()
    fig.savefig(a.output, dpi=a.dpi)


if __name__ == "__main__":
    main()
